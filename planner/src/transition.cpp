#include "transition.h"

#include "lp.h"

namespace stplan::planner::internal {

bool transitionPossible(const Problem& p, int piece, int from, int to) {
  const int d = p.dim;
  LinearProgram lp;
  for (int c = 0; c < d; ++c) lp.addColumn(p.ws_min[c], p.ws_max[c], 0.0);
  lp.addColumn(p.t_start, p.horizon, 0.0);
  std::vector<int> cols(d + 1);
  for (int c = 0; c <= d; ++c) cols[c] = c;
  std::vector<double> vals(d + 1);
  for (int f : {from, to}) {  // a . z + b >= 0
    const SpaceTimeFace& face = p.pieces[piece].faces[f];
    for (int c = 0; c <= d; ++c) vals[c] = face.a[c];
    lp.addRow(cols, vals, -face.b, LinearProgram::kInf);
  }
  // Reachable from the start: dir . (x - x0) <= cap (t - t0).
  for (const VecX& dir : p.speed.dirs) {
    double rhs = -p.speed.cap * p.start[d];
    for (int c = 0; c < d; ++c) {
      vals[c] = dir[c];
      rhs += dir[c] * p.start[c];
    }
    vals[d] = -p.speed.cap;
    lp.addRow(cols, vals, -LinearProgram::kInf, rhs);
  }
  // A solver failure must not prune a move: only a proved infeasibility does.
  return lp.solve() != LinearProgram::Status::kInfeasible;
}

}  // namespace stplan::planner::internal
