#include "transition.h"

#include <utility>
#include <vector>

#include "lp.h"

namespace stplan::planner::internal {

namespace {

// Is some point in the workspace and time window, reachable from the start,
// outside every (piece, face) of `faces`? A solver failure counts as yes:
// only a proved infeasibility may prune a move.
bool regionFeasible(const Problem& p, const std::vector<std::pair<int, int>>& faces) {
  const int d = p.dim;
  LinearProgram lp;
  for (int c = 0; c < d; ++c) lp.addColumn(p.ws_min[c], p.ws_max[c], 0.0);
  lp.addColumn(p.t_start, p.horizon, 0.0);
  std::vector<int> cols(d + 1);
  for (int c = 0; c <= d; ++c) cols[c] = c;
  std::vector<double> vals(d + 1);
  for (const auto& [piece, f] : faces) {  // a . z + b >= 0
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
  return lp.solve() != LinearProgram::Status::kInfeasible;
}

}  // namespace

bool transitionPossible(const Problem& p, int piece, int from, int to) {
  return regionFeasible(p, {{piece, from}, {piece, to}});
}

bool transitionPossible(const Problem& p, const Cell& cell, int piece, std::uint16_t to) {
  std::vector<std::pair<int, int>> faces;
  faces.reserve(cell.size() + 1);
  for (int j = 0; j < static_cast<int>(cell.size()); ++j) faces.emplace_back(j, cell[j]);
  faces.emplace_back(piece, to);
  return regionFeasible(p, faces);
}

}  // namespace stplan::planner::internal
