# stplan::io — the scenario, plan and report JSON files (docs/formats.md); the
# only JSON user.
stplan_library(io
  SOURCES
  src/json_reader.cpp
  src/scenario_reader.cpp
  src/plan_io.cpp
  src/report_io.cpp
  src/files.cpp
  PUBLIC stplan_geometry
  PRIVATE nlohmann_json::nlohmann_json)
