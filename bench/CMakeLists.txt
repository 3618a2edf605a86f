# Benchmarks: programs that print figures (run them from the build folder).
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE stplan_planner stplan_io)
target_compile_definitions(planner_bench PRIVATE STPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The Box2D replay: 14 s among 50 moving obstacles at 1 ms steps (issue 4).
add_executable(replay_bench replay_bench.cpp)
target_link_libraries(replay_bench PRIVATE stplan_sim stplan_planner)

# Rendering: an 800 x 800 frame of 50 obstacles through OSMesa (issue 5).
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE stplan_render stplan_planner)

# Plan quality: arrival against proved K-segment optima and the lower bound;
# static mazes and polygon grids with patrolling boxes (docs/quality.md).
add_executable(quality_bench quality_bench.cpp)
target_link_libraries(quality_bench PRIVATE stplan_planner)
# The static shortest-path bound is internal to planner/src.
target_include_directories(quality_bench PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
