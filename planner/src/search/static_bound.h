// A lower bound on the arrival time from the obstacles that never move: the
// shortest path around them (a visibility graph), in the robot's speed norm.
#pragma once

#include <optional>

#include "stplan/planner/scenario.h"

namespace stplan::planner::internal {

/// No motion, or zero velocity in every motion piece: the body stays at its
/// time-0 position for ever.
bool neverMoves(const Obstacle& obstacle);

/// start_time + (shortest path from start to goal around the obstacles that
/// never move, in the robot's speed norm) / vmax, less the exact checker's
/// allowances: no plan that checkTrajectory accepts (with the default
/// CheckOptions) arrives earlier. Each such obstacle is replaced by an INNER
/// approximation of the set the robot's centre may not enter (the body plus
/// a regular polygon, of 32 sides or fewer among more than 75 such
/// obstacles, inscribed in the disc of the radius less the checker's band;
/// the body eroded by the band for a point robot), so the path it
/// finds is never longer than a valid plan's. The workspace box, grown by the
/// checker's endpoint tolerance, keeps the path's corners. The robot's
/// safety_margin is not used: the checker does not enforce it.
/// Nothing in 3D (shortest paths among polyhedra bend on edges, not only at
/// vertices), without static obstacles, or when the graph does not join
/// start and goal (a solved plan is such a path, so that can only be a
/// start or goal inside an obstacle: claim nothing then), and when the
/// graph is too large to search in about 0.1-0.3 s (thousands of static
/// obstacles: it runs after the plan, outside the planner's time limit).
std::optional<double> staticArrivalBound(const Scenario& scenario);

/// The path's length (m, in the speed norm) around the static obstacles,
/// each grown by that regular polygon of circumradius `disc` (inscribed in the
/// disc of radius `disc`), or with `circumscribed` of inradius `disc` (then
/// holding the whole disc: an outer approximation, whose path can be longer
/// than a valid plan's; tests show that). `disc` <= 0 erodes the body by
/// -disc instead. Nothing when not joined, without static obstacles, in 3D.
std::optional<double> staticPathLength(const Scenario& scenario, double disc, bool circumscribed);

}  // namespace stplan::planner::internal
