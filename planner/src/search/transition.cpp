#include "search/transition.h"

#include <array>
#include <cassert>
#include <utility>
#include <vector>

#include "lp/lp.h"
#include "lp/small_feasibility.h"
#include "search/speed_rows.h"

namespace stplan::planner::internal {

namespace {

// Regions of up to this many half-spaces go to smallFeasible(), faster than
// the dense simplex on a dozen (figure4 plans 5 % faster); on hundreds the
// simplex wins (200-obstacle bench fields 8 % slower with every region in
// smallFeasible()). It gives clear answers only: the simplex decides the
// rest.
constexpr std::size_t kMaxSmallRows = 64;

// Is some point in the workspace and time window, reachable from the start,
// outside every (piece, face) of `faces`? A solver failure counts as yes:
// only a proved infeasibility may prune a move.
bool regionFeasible(const Problem& p, const std::vector<std::pair<int, int>>& faces) {
  const int d = p.dim;  // 2 or 3: (x, t) fits a HalfSpace
  assert(d + 1 <= kMaxSmallDim);
  thread_local std::vector<HalfSpace> hs;
  hs.clear();
  for (const auto& [piece, f] : faces) {  // a . z >= -b
    const SpaceTimeFace& face = p.pieces[piece].faces[f];
    HalfSpace h;
    for (int c = 0; c <= d; ++c) h.a[c] = face.a[c];
    h.b = -face.b;
    hs.push_back(h);
  }
  // Reachable: the speed rows of the segment from the start to z = (x, t),
  // dir . (x - x0) - cap (t - t0) <= rhs, as half-spaces -row >= -rhs.
  thread_local RowMatrix reach;
  reach.clear();
  addSegmentRows(p.speed, SegmentEnd::fixed(p.start), SegmentEnd::columns(0, d), reach);
  for (int r = 0; r < reach.rows(); ++r) {
    HalfSpace h;
    for (int q = reach.start[r]; q < reach.start[r + 1]; ++q) h.a[reach.cols[q]] = -reach.vals[q];
    h.b = 0.0 - reach.hi[r];  // not -hi: a zero bound stays +0
    hs.push_back(h);
  }
  std::array<double, kMaxSmallDim> lo{}, hi{};
  for (int c = 0; c < d; ++c) {
    lo[c] = p.ws_min[c];
    hi[c] = p.ws_max[c];
  }
  lo[d] = p.t_start;
  hi[d] = p.horizon;
  if (hs.size() <= kMaxSmallRows) {
    const Feasibility answer = smallFeasible(d + 1, lo, hi, hs);
    if (answer != Feasibility::kUnsure) return answer == Feasibility::kFeasible;
  }
  LinearProgram lp;
  for (int c = 0; c <= d; ++c) lp.addColumn(lo[c], hi[c], 0.0);
  std::vector<int> cols(d + 1);
  for (int c = 0; c <= d; ++c) cols[c] = c;
  std::vector<double> vals(d + 1);
  for (const HalfSpace& h : hs) {
    for (int c = 0; c <= d; ++c) vals[c] = h.a[c];
    lp.addRow(cols, vals, h.b, LinearProgram::kInf);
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
