# stplan::planner — geometry, the exact checker, LP and the cell search.
add_library(stplan_planner
  src/polytope.cpp
  src/hull3d.cpp
  src/scenario.cpp
  src/trajectory.cpp
  src/trajectory_of.cpp
  src/spacetime.cpp
  src/segment_distance.cpp
  src/checker.cpp
  src/lp.cpp
  src/dense_lp.cpp
  src/problem.cpp
  src/sequence_lp.cpp
  src/segment_clip.cpp
  src/small_feasibility.cpp
  src/transition.cpp
  src/cell_search.cpp
  src/lattice_search.cpp
  src/path_cells.cpp
  src/piece_boxes.cpp
  src/reachable_set.cpp
  src/planner.cpp
  src/exact_milp.cpp
  src/lower_bound.cpp
  src/search/static_bound.cpp
  src/field_generator.cpp
)
add_library(stplan::planner ALIAS stplan_planner)
set_target_properties(stplan_planner PROPERTIES EXPORT_NAME planner POSITION_INDEPENDENT_CODE ON)
target_include_directories(stplan_planner
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
target_link_libraries(stplan_planner PUBLIC Eigen3::Eigen PRIVATE PkgConfig::CLP PkgConfig::CBC)

add_subdirectory(io)
