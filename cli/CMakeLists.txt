# The stplan executable: one subcommand per file.
add_executable(stplan
  main.cpp
  cmd_check.cpp
  cmd_plan.cpp
  cmd_validate.cpp
  cmd_run.cpp
  cmd_generate.cpp
  cmd_render.cpp
  cmd_figure4.cpp
  cmd_stress.cpp
  cmd_stress_merge.cpp
  stop_signals.cpp  # SIGINT/SIGTERM as an orderly stop (figure4, run, render, stress)
  option_checks.cpp  # one message style for every option value
  plan_inputs.cpp
  frame_progress.cpp
)
target_link_libraries(stplan PRIVATE
  stplan_planner stplan_io stplan_fields stplan_sim stplan_render stplan_stress stplan_figure4 CLI11::CLI11)
target_compile_definitions(stplan PRIVATE STPLAN_VERSION="${PROJECT_VERSION}")
set_source_files_properties(cmd_figure4.cpp PROPERTIES
  COMPILE_DEFINITIONS STPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
