# stplan::sim — the Box2D replay; the only Box2D user. Never depends on render/.
stplan_library(sim
  SOURCES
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
  PUBLIC stplan_geometry
  PRIVATE stplan_io box2d::box2d nlohmann_json::nlohmann_json)
