cmake_minimum_required(VERSION 3.25)
project(stplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STPLAN_BUILD_TESTS "Build the test suite" ON)
option(STPLAN_BUILD_BENCH "Build the benchmarks" ON)
option(STPLAN_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see scripts/fuzz.sh)" OFF)
# The Python package (python/, pybind11): on by default, off in sanitizer
# builds (a sanitized extension module cannot be loaded by a plain python3).
if(STPLAN_SANITIZE OR STPLAN_FUZZ)
  set(STPLAN_PYTHON_DEFAULT OFF)
else()
  set(STPLAN_PYTHON_DEFAULT ON)
endif()
option(STPLAN_PYTHON "Build the stplan Python package (python/, needs pybind11-dev and python3-dev)" ${STPLAN_PYTHON_DEFAULT})

option(STPLAN_WERROR "Treat compiler warnings as errors (CI)" OFF)

if(STPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(STPLAN_CHECK_INVARIANTS)  # STPLAN_ASSERT (stplan/planner/assert.h)
endif()
add_compile_options(-Wall -Wextra)
if(STPLAN_WERROR)
  # Left as warnings: GCC 12's false positives inside std::string
  # (-Wrestrict, GCC bug 105329) and in Eigen's fixed-capacity vectors
  # (-Wmaybe-uninitialized on the unused tail of their storage).
  add_compile_options(-Werror -Wno-error=restrict -Wno-error=maybe-uninitialized)
endif()
# The same bytes on every machine: no fused multiply-adds, whose rounding
# differs from a multiply and an add (compilers contract them where the CPU
# has them, e.g. with -march=native or on aarch64).
add_compile_options(-ffp-contract=off)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(box2d REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)

include(cmake/StplanLibrary.cmake)
add_subdirectory(planner)
add_subdirectory(io)
add_subdirectory(fields)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(stress)
add_subdirectory(figure4)
add_subdirectory(cli)
if(STPLAN_PYTHON)
  add_subdirectory(python)
endif()

if(STPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(STPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()

# Installation: the executable, the libraries, their public headers and a
# CMake package with one component per library, so that another project
# finds only what it links: find_package(stplan COMPONENTS planner io) needs
# Eigen, Clp, Cbc and nlohmann-json, not Box2D, FreeType or OSMesa.
include(CMakePackageConfigHelpers)
set(STPLAN_COMPONENTS geometry planner io fields sim render stress)
set(stplan_geometry_targets stplan_geometry)
set(stplan_planner_targets stplan_lp stplan_planner)
foreach(c io fields sim render stress)
  set(stplan_${c}_targets stplan_${c})
endforeach()
foreach(c ${STPLAN_COMPONENTS})
  install(TARGETS ${stplan_${c}_targets}
          EXPORT stplan-${c}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT stplan-${c} NAMESPACE stplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stplan)
endforeach()
install(TARGETS stplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir planner/include io/include fields/include sim/include render/include stress/include)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
configure_package_config_file(cmake/stplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/stplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/stplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/stplanConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/stplanConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stplan)
