# stplan::stress — random-field stress runs through the whole pipeline
# (plan, exact check, Box2D replay) with the report; the one place that
# joins planner, io, sim and render.
stplan_library(stress
  SOURCES
  src/options.cpp
  src/flat_object.cpp
  src/result.cpp
  src/pipeline.cpp
  src/failure_files.cpp
  src/summary.cpp
  src/runner.cpp
  src/completion.cpp
  src/atomic_file.cpp
  src/results_reader.cpp
  src/merge_inputs.cpp
  src/merge.cpp
  src/progress.cpp
  src/chart_page.cpp
  src/charts.cpp
  src/summary_image.cpp
  src/report_html.cpp
  PUBLIC stplan_fields stplan_render
  PRIVATE stplan_planner stplan_io stplan_sim nlohmann_json::nlohmann_json)
# std::thread needs no extra library: glibc >= 2.34 (Debian 12) has pthreads in libc,
# and no Threads dependency in the exported package keeps stplanConfig.cmake as it is.
