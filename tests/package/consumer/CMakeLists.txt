# A user of the installed package. By default a planner-only one: it finds
# the planner and io components alone, and the test configures it with
# Box2D, FreeType and libpng hidden, so it fails if those components'
# dependencies leak into these. With -DWANT_ALL=ON it loads every component.
cmake_minimum_required(VERSION 3.25)
project(stplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
option(WANT_ALL "find_package(stplan) without components" OFF)
if(WANT_ALL)
  find_package(stplan REQUIRED)
  foreach(t geometry planner io fields sim render stress)
    if(NOT TARGET stplan::${t})
      message(FATAL_ERROR "stplan::${t} is missing")
    endif()
  endforeach()
else()
  find_package(stplan REQUIRED COMPONENTS planner io)
  if(TARGET stplan::sim OR TARGET stplan::render)
    message(FATAL_ERROR "components that were not asked for were loaded")
  endif()
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE stplan::planner stplan::io)
