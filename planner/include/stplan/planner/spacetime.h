// Obstacles as polytopes in space-time (Shih, Lee & Gruver 1990, eq. 3-5;
// docs/planner.md).
#pragma once

#include <vector>

#include "stplan/planner/scenario.h"
#include "stplan/planner/vec.h"

namespace stplan::planner {

/// The space-time half-space `a . z + b <= 0`, z = (x, t). The obstacle lies
/// on the side where every face is <= 0; a point is outside when one face
/// is >= 0 ("violated").
struct SpaceTimeFace {
  VecX a;
  double b = 0.0;
  double eval(const VecX& z) const { return a.dot(z) + b; }
};

/// The volume swept by one obstacle during one motion piece [t0, t1].
struct SpaceTimeObstacle {
  int obstacle = 0;  ///< index into Scenario::obstacles
  int piece = 0;     ///< index into its motion (0 for a static obstacle)
  double t0 = 0.0;
  double t1 = kForever;
  VecX velocity;     ///< m/s during the piece
  VecX offset_t0;    ///< body translation at t0
  /// Spatial faces first (the inflated body's), then `t >= t0`
  /// (omitted when t0 <= the first time of interest), then `t <= t1`
  /// (omitted when t1 is infinite).
  std::vector<SpaceTimeFace> faces;
  std::size_t spatial_faces = 0;  ///< how many of `faces` are spatial
};

/// Builds one space-time polytope per motion piece of every obstacle, the
/// body grown by `inflation` (m): each face pushed out, and in 2D each corner
/// cut by a face tangent to the rounded corner of body + disc. Conservative:
/// the grown polytope holds the Minkowski sum of body and disc, and exceeds
/// it only near corners (by at most 8.2 % of the inflation at a right angle).
/// Pieces that end before `t_begin` are dropped, and the `t >= t0` face is
/// left out when t0 <= t_begin.
std::vector<SpaceTimeObstacle> buildSpaceTimeObstacles(const Scenario& scenario,
                                                       double inflation,
                                                       double t_begin);

/// The time intervals during which the inflated obstacles cover point x
/// (interior, by more than `tol`): sorted, merged. The last may end at kForever.
std::vector<std::pair<double, double>> coverIntervals(const Scenario& scenario,
                                                      const VecX& x,
                                                      double inflation,
                                                      double tol);

}  // namespace stplan::planner
