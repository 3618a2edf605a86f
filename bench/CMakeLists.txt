# Benchmarks (Google Benchmark / bench programs printing figures).

# The Box2D replay: 14 s among 50 moving obstacles at 1 ms steps (issue 4).
add_executable(replay_bench replay_bench.cpp)
target_link_libraries(replay_bench PRIVATE stplan_sim stplan_planner)
