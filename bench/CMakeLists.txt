# Benchmarks: programs that print figures (run them from the build folder).
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE stplan_planner stplan_io)
target_compile_definitions(planner_bench PRIVATE STPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The Box2D replay: 14 s among 50 moving obstacles at 1 ms steps.
add_executable(replay_bench replay_bench.cpp)
target_link_libraries(replay_bench PRIVATE stplan_sim stplan_planner)

# Rendering: an 800 x 800 frame of 50 obstacles through OSMesa.
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE stplan_render stplan_planner)
