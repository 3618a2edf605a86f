# Benchmarks: programs that print figures (run them from the build folder).
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE stplan_planner stplan_fields stplan_io)
target_compile_definitions(planner_bench PRIVATE STPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The Box2D replay: 14 s among 50 moving obstacles at 1 ms steps.
add_executable(replay_bench replay_bench.cpp)
target_link_libraries(replay_bench PRIVATE stplan_sim)

# Rendering: an 800 x 800 frame of 50 obstacles through OSMesa.
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE stplan_render)

# stress-merge at scale: 1,000 made-up shard folders, 1,000,000 results,
# merged by the stplan executable (wall time, peak RSS).
add_executable(merge_bench merge_bench.cpp ${PROJECT_SOURCE_DIR}/tests/stress/synthetic_shards.cpp)
target_include_directories(merge_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/stress)
target_link_libraries(merge_bench PRIVATE stplan_stress stplan_io)
target_compile_definitions(merge_bench PRIVATE STPLAN_BINARY="$<TARGET_FILE:stplan>")
add_dependencies(merge_bench stplan)

# Plan quality: arrival against proved K-segment optima and the lower bound;
# static mazes and polygon grids with patrolling boxes (docs/quality.md).
add_executable(quality_bench quality_bench.cpp)
target_link_libraries(quality_bench PRIVATE stplan_planner stplan_fields stplan_io)
# The static shortest-path bound is internal to planner/src.
target_include_directories(quality_bench PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)

# Start-up of the executable: `stplan --version` and `stplan plan` on
# figure4, whole processes (wall time, peak RSS).
add_executable(startup_bench startup_bench.cpp)
target_compile_definitions(startup_bench PRIVATE STPLAN_BINARY="$<TARGET_FILE:stplan>"
                                                 STPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(startup_bench stplan)
