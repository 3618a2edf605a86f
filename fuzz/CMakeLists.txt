# libFuzzer targets. Built only with -DSTPLAN_FUZZ=ON and clang:
# scripts/fuzz.sh configures build-fuzz that way and runs every target.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STPLAN_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
endif()

# The code under test gets coverage instrumentation and both sanitizers; a
# UBSan report aborts (no recovery) so that libFuzzer records it as a crash.
set(STPLAN_FUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
foreach(lib stplan_planner stplan_io)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${STPLAN_FUZZ_SAN} -g)
endforeach()

set(STPLAN_FUZZ_TARGETS fuzz_scenario fuzz_plan fuzz_check fuzz_planner)
foreach(name ${STPLAN_FUZZ_TARGETS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE stplan_io stplan_planner)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${STPLAN_FUZZ_SAN} -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${STPLAN_FUZZ_SAN})
endforeach()
add_custom_target(fuzz_all DEPENDS ${STPLAN_FUZZ_TARGETS})
