# stplan::sim — the Box2D replay; the only Box2D user. Never depends on render/.
add_library(stplan_sim
  src/obstacle_shape.cpp
  src/point_distance.cpp
  src/sweep.cpp
  src/step_clock.cpp
  src/replay_world.cpp
  src/replay.cpp
  src/verification.cpp
  src/replay_range.cpp  # positions Box2D floats can hold
  src/skin_note.cpp
  src/report_json.cpp
  src/junit.cpp
)
add_library(stplan::sim ALIAS stplan_sim)
set_target_properties(stplan_sim PROPERTIES EXPORT_NAME sim POSITION_INDEPENDENT_CODE ON)
target_include_directories(stplan_sim
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
target_link_libraries(stplan_sim
  PUBLIC stplan_geometry
  PRIVATE stplan_io box2d::box2d nlohmann_json::nlohmann_json)
