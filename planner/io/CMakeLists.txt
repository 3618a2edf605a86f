# stplan::io — the JSON files of docs/formats.md; the only JSON user.
add_library(stplan_io
  src/json_reader.cpp
  src/scenario_reader.cpp
  src/plan_io.cpp
  src/report_io.cpp
  src/files.cpp
)
add_library(stplan::io ALIAS stplan_io)
set_target_properties(stplan_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
target_include_directories(stplan_io
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
target_link_libraries(stplan_io PUBLIC stplan_planner PRIVATE nlohmann_json::nlohmann_json)
