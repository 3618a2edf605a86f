find_package(GTest REQUIRED)
include(GoogleTest)

# Test data (scenarios/ and tests/data/) is found through these paths.
set(STPLAN_TEST_DEFS
  STPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STPLAN_BINARY="$<TARGET_FILE:stplan>")

# LABELS: CTest labels for every test of the executable (no_sanitizer: left
# out of the sanitizer pass, for tests whose outcome depends on wall-clock
# solver limits).
function(stplan_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${STPLAN_TEST_DEFS})
  if(T_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# One test executable per layer of planner/ (geometry, lp, search, planner).
stplan_test(test_geometry
  SOURCES geometry/polytope_test.cpp geometry/spacetime_test.cpp geometry/hull3d_test.cpp
          geometry/checker_test.cpp
  LIBS stplan_geometry stplan_io)
# The dense LP solver and the small feasibility test against Clp (internal headers).
stplan_test(test_lp
  SOURCES lp/dense_lp_test.cpp lp/small_feasibility_test.cpp
  LIBS stplan_lp)
# The sequence LP's moves and the lattice and reachable-set fallbacks
# (internal headers of planner/src/search).
stplan_test(test_search
  SOURCES search/fallback_test.cpp search/sequence_lp_test.cpp search/speed_rows_test.cpp
  LIBS stplan_planner stplan_lp stplan_fields stplan_io)
stplan_test(test_planner
  SOURCES planner/planner_test.cpp planner/golden_test.cpp
  LIBS stplan_planner stplan_fields stplan_io)
stplan_test(test_io
  SOURCES io/scenario_reader_test.cpp io/plan_io_test.cpp io/files_test.cpp
  LIBS stplan_planner stplan_io)
stplan_test(test_cli
  SOURCES cli/cli_test.cpp
  LIBS stplan_planner stplan_io)
add_dependencies(test_cli stplan)

# Hardening: limits, degenerate geometry, the tolerance band,
# determinism, and the replay of fuzz findings through the fuzz/ harnesses
# (each compiled here with its libFuzzer entry point renamed).
set(STPLAN_FUZZ_HARNESSES fuzz_scenario:stplanFuzzScenario fuzz_plan:stplanFuzzPlan
    fuzz_check:stplanFuzzCheck fuzz_planner:stplanFuzzPlanner)
set(STPLAN_HARNESS_SOURCES)
foreach(pair ${STPLAN_FUZZ_HARNESSES})
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 src)
  list(GET pair 1 entry)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/fuzz/${src}.cpp PROPERTIES
    COMPILE_DEFINITIONS LLVMFuzzerTestOneInput=${entry})
  list(APPEND STPLAN_HARNESS_SOURCES ${PROJECT_SOURCE_DIR}/fuzz/${src}.cpp)
endforeach()
stplan_test(test_hardening
  SOURCES hardening/limits_test.cpp hardening/degenerate_test.cpp hardening/tolerance_test.cpp
          hardening/determinism_test.cpp hardening/crash_regression_test.cpp hardening/open_findings_test.cpp
          ${STPLAN_HARNESS_SOURCES}
  LIBS stplan_planner stplan_fields stplan_io)
stplan_test(test_hardening_cli
  SOURCES hardening/determinism_cli_test.cpp hardening/stress_signal_test.cpp hardening/command_signal_test.cpp
          hardening/limits_cli_test.cpp
  LIBS stplan_planner stplan_io nlohmann_json::nlohmann_json)
add_dependencies(test_hardening_cli stplan)

# sim/: the Box2D replay.
stplan_test(test_sim
  SOURCES sim/replay_contact_test.cpp sim/replay_pose_test.cpp sim/replay_band_test.cpp
          sim/agreement_test.cpp sim/report_test.cpp sim/pinned_output_test.cpp
  LIBS stplan_sim stplan_planner stplan_fields stplan_io nlohmann_json::nlohmann_json)
stplan_test(test_sim_cli
  SOURCES sim/sim_cli_test.cpp
  LIBS stplan_planner stplan_io)
add_dependencies(test_sim_cli stplan)

# render/: OSMesa frames, PNG, video and Figure 4.
stplan_test(test_render
  SOURCES render/render_test.cpp render/png_video_test.cpp render/figure4_test.cpp
  LIBS stplan_render stplan_figure4 stplan_planner stplan_io)
stplan_test(test_render_cli
  SOURCES render/render_cli_test.cpp
  LIBS stplan_render stplan_planner stplan_io)
add_dependencies(test_render_cli stplan)

# The certified optimum: plan --exact K (Cbc MILP) and the lower bound.
stplan_test(test_exact
  SOURCES planner/exact_test.cpp planner/static_bound_exact_test.cpp
  LIBS stplan_planner stplan_fields stplan_io
  LABELS no_sanitizer)
add_dependencies(test_exact stplan)
target_include_directories(test_exact PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)

# The static shortest-path bound in stats.lower_bound (internal header).
stplan_test(test_static_bound
  SOURCES planner/static_bound_test.cpp
  LIBS stplan_planner stplan_fields stplan_io)
target_include_directories(test_static_bound PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)

# stress/: random-field stress runs, shards, merge and report.
stplan_test(test_stress
  SOURCES stress/stress_summary_test.cpp stress/stress_report_test.cpp stress/stress_streaming_merge_test.cpp
          stress/synthetic_shards.cpp
  LIBS stplan_stress stplan_planner stplan_io)
stplan_test(test_stress_cli
  SOURCES stress/stress_cli_test.cpp stress/stress_merge_test.cpp
  LIBS stplan_planner stplan_io nlohmann_json::nlohmann_json)
add_dependencies(test_stress_cli stplan)

# docs/: the JSON Schemas against every scenario and every written file
# (python3-jsonschema), the links of README.md and docs/.
stplan_test(test_docs
  SOURCES docs/docs_test.cpp
  LIBS stplan_planner stplan_io)
add_dependencies(test_docs stplan)

# The Slurm scripts on a real single-node Slurm brought up from Debian's
# slurm-wlm and munge (skipped, saying why, without them or without root).
# It runs in the sanitizer pass too (about 30 s either way): the jobs then
# run the sanitized stplan. Its waits add up to 960 s at most, under the
# timeout, so it always stops its daemons itself.
add_test(NAME stress_slurm
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/slurm/stress_slurm_test.sh $<TARGET_FILE:stplan>)
set_tests_properties(stress_slurm PROPERTIES
  LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 1080 PROCESSORS 2)

# The installed CMake package: a planner-only consumer needs no Box2D,
# FreeType or libpng (components). Builds a program, so not in the sanitizer
# pass.
add_test(NAME Package.PlannerOnlyConsumerNeedsNoSimOrRender
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Package.PlannerOnlyConsumerNeedsNoSimOrRender PROPERTIES LABELS no_sanitizer TIMEOUT 600)
