# stplan::fields — seeded random obstacle fields, shared by `stplan generate`,
# the stress runner, the tests, the benchmarks and the fuzzers.
add_library(stplan_fields src/generator.cpp)
add_library(stplan::fields ALIAS stplan_fields)
set_target_properties(stplan_fields PROPERTIES EXPORT_NAME fields POSITION_INDEPENDENT_CODE ON)
target_include_directories(stplan_fields
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(stplan_fields PUBLIC stplan_geometry)
