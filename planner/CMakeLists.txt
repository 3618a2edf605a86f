# The planner in three layers, each a target; the include graph only points
# down: geometry <- lp (internal) <- planner (search and orchestration).

# stplan::geometry — polytopes, hulls, scenarios, trajectories, space-time
# obstacles, segment clipping and distance, and the exact checker. Eigen only:
# sim/ and render/ link this alone.
add_library(stplan_geometry
  src/geometry/polytope.cpp
  src/geometry/hull3d.cpp
  src/geometry/scenario.cpp
  src/geometry/trajectory.cpp
  src/geometry/spacetime.cpp
  src/geometry/segment_clip.cpp
  src/geometry/segment_distance.cpp
  src/geometry/checker.cpp
)
add_library(stplan::geometry ALIAS stplan_geometry)
set_target_properties(stplan_geometry PROPERTIES EXPORT_NAME geometry POSITION_INDEPENDENT_CODE ON)
target_include_directories(stplan_geometry
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
target_link_libraries(stplan_geometry PUBLIC Eigen3::Eigen)

# stplan_lp (internal, no public headers) — the LP wrapper, the dense dual
# simplex and the small feasibility test; with Cbc's solver interface in the
# exact MILP, the only Clp user.
add_library(stplan_lp STATIC
  src/lp/lp.cpp
  src/lp/dense_lp.cpp
  src/lp/small_feasibility.cpp
)
set_target_properties(stplan_lp PROPERTIES EXPORT_NAME lp_internal POSITION_INDEPENDENT_CODE ON)
target_include_directories(stplan_lp PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
target_link_libraries(stplan_lp PUBLIC Eigen3::Eigen PRIVATE PkgConfig::CLP)

# stplan::planner — the cell search over space-time cells (search/) and the
# orchestration above it: plan(), the exact K-segment MILP, the lower bound.
add_library(stplan_planner
  src/search/budget.cpp
  src/search/problem.cpp
  src/search/sequence_lp.cpp
  src/search/speed_rows.cpp
  src/search/transition.cpp
  src/search/cell_faces.cpp
  src/search/search_node.cpp
  src/search/windowed_lp.cpp
  src/search/moves.cpp
  src/search/goal_candidates.cpp
  src/search/cell_search.cpp
  src/search/lattice_search.cpp
  src/search/path_cells.cpp
  src/search/piece_boxes.cpp
  src/search/reachable_set.cpp
  src/search/trajectory_of.cpp
  src/planner.cpp
  src/exact_milp.cpp
  src/lower_bound.cpp
  src/search/static_bound.cpp
)
add_library(stplan::planner ALIAS stplan_planner)
set_target_properties(stplan_planner PROPERTIES EXPORT_NAME planner POSITION_INDEPENDENT_CODE ON)
target_include_directories(stplan_planner PRIVATE src)
target_link_libraries(stplan_planner PUBLIC stplan_geometry PRIVATE stplan_lp PkgConfig::CBC)
