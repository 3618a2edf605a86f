# The stplan executable: one subcommand per file.
add_executable(stplan
  main.cpp
  cmd_check.cpp
  cmd_plan.cpp
)
target_link_libraries(stplan PRIVATE stplan_planner stplan_io CLI11::CLI11)
target_compile_definitions(stplan PRIVATE STPLAN_VERSION="${PROJECT_VERSION}")
