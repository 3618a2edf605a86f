# The Python package `stplan`: the compiled core stplan._core (pybind11) and
# the pure-Python layer in stplan/. The build tree gets a complete package in
# ${CMAKE_BINARY_DIR}/python/stplan (PYTHONPATH=build/python), and
# `cmake --install` puts it into Python's site-packages (STPLAN_PYTHON_INSTALL_DIR).
# The target is Debian's system Python (/usr/bin/python3), whatever python3
# comes first on PATH; -DPython3_EXECUTABLE=... builds for another one (setup.py
# passes the interpreter pip runs).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)  # uses the Python3 found above

pybind11_add_module(stplan_python MODULE
  src/module.cpp
  src/errors.cpp
  src/interrupt.cpp
  src/scenario.cpp
  src/plan.cpp
  src/check.cpp
  src/replay.cpp
  src/render.cpp
  src/generate.cpp
  src/stress.cpp)
target_link_libraries(stplan_python PRIVATE stplan::planner stplan::io stplan::fields stplan::sim stplan::render stplan::stress)
set(STPLAN_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/stplan)
set_target_properties(stplan_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${STPLAN_PYTHON_PACKAGE_DIR})

# The pure-Python files beside the core, copied whenever one changes.
file(MAKE_DIRECTORY ${STPLAN_PYTHON_PACKAGE_DIR}/bin ${STPLAN_PYTHON_PACKAGE_DIR}/scenarios)
file(GLOB STPLAN_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stplan/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/stplan/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/stplan/py.typed)
set(STPLAN_PYTHON_COPIES)
foreach(file ${STPLAN_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${STPLAN_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${file} ${STPLAN_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${file})
  list(APPEND STPLAN_PYTHON_COPIES ${STPLAN_PYTHON_PACKAGE_DIR}/${name})
endforeach()

# Where `cmake --install` puts the package: Debian's dist-packages of the
# interpreter below CMAKE_INSTALL_PREFIX (e.g. /usr/local/lib/python3/dist-packages).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import os, sys, sysconfig; print(f'lib/python{sys.version_info[0]}.{sys.version_info[1]}/' + os.path.basename(sysconfig.get_path('purelib')))"
  OUTPUT_VARIABLE STPLAN_PYTHON_DEFAULT_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
set(STPLAN_PYTHON_INSTALL_DIR ${STPLAN_PYTHON_DEFAULT_DIR} CACHE STRING
    "Folder, relative to CMAKE_INSTALL_PREFIX, into which `cmake --install` puts the stplan package")
install(TARGETS stplan_python LIBRARY DESTINATION ${STPLAN_PYTHON_INSTALL_DIR}/stplan)
install(FILES ${STPLAN_PYTHON_FILES} DESTINATION ${STPLAN_PYTHON_INSTALL_DIR}/stplan)

# figure4() runs the stplan executable's figure4 command (application code,
# not a library function): the package carries the executable in bin/ and
# the shipped scenarios in scenarios/.
file(GLOB STPLAN_SCENARIO_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.json)
foreach(file ${STPLAN_SCENARIO_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${STPLAN_PYTHON_PACKAGE_DIR}/scenarios/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${file} ${STPLAN_PYTHON_PACKAGE_DIR}/scenarios/${name}
    DEPENDS ${file})
  list(APPEND STPLAN_PYTHON_COPIES ${STPLAN_PYTHON_PACKAGE_DIR}/scenarios/${name})
endforeach()
add_custom_command(OUTPUT ${STPLAN_PYTHON_PACKAGE_DIR}/bin/stplan
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:stplan> ${STPLAN_PYTHON_PACKAGE_DIR}/bin/stplan
  DEPENDS stplan)
add_custom_target(stplan_python_files ALL DEPENDS ${STPLAN_PYTHON_COPIES} ${STPLAN_PYTHON_PACKAGE_DIR}/bin/stplan)
add_dependencies(stplan_python stplan_python_files)
install(FILES ${STPLAN_SCENARIO_FILES} DESTINATION ${STPLAN_PYTHON_INSTALL_DIR}/stplan/scenarios)
install(PROGRAMS $<TARGET_FILE:stplan> DESTINATION ${STPLAN_PYTHON_INSTALL_DIR}/stplan/bin)

if(STPLAN_BUILD_BENCH)
  # bench/plan_overhead.py: planning through Python against the C++ call.
  add_executable(plan_overhead bench/plan_overhead.cpp)
  target_link_libraries(plan_overhead PRIVATE stplan::planner stplan::io)
  set_target_properties(plan_overhead PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
endif()
