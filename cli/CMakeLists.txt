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
  stop_signals.cpp  # SIGINT/SIGTERM as an orderly stop (figure4, run, render, stress)
  option_checks.cpp  # one message style for every option value
  plan_inputs.cpp
  frame_progress.cpp
)
target_link_libraries(stplan PRIVATE stplan_planner stplan_io CLI11::CLI11)
target_compile_definitions(stplan PRIVATE STPLAN_VERSION="${PROJECT_VERSION}")
# validate and run: the Box2D replay.
target_link_libraries(stplan PRIVATE stplan_sim)
# render and figure4: OSMesa pictures; figure4 also replays in Box2D.
target_link_libraries(stplan PRIVATE stplan_render stplan_sim)
set_source_files_properties(cmd_figure4.cpp PROPERTIES
  COMPILE_DEFINITIONS STPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# stress and stress-merge: random-field batch runs and their report.
target_sources(stplan PRIVATE cmd_stress.cpp cmd_stress_merge.cpp)
target_link_libraries(stplan PRIVATE stplan_stress)
