# stplan::fields — seeded random obstacle fields, shared by `stplan generate`,
# the stress runner, the tests, the benchmarks and the fuzzers.
stplan_library(fields SOURCES src/generator.cpp PUBLIC stplan_geometry)
