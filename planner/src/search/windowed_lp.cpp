#include "search/windowed_lp.h"

#include <algorithm>

#include "stplan/planner/assert.h"

namespace stplan::planner::internal {

SequenceLp WindowedLp::solveWhole(const std::vector<const Cell*>& cells, const std::vector<FaceRow>& hints,
                                  bool goal_in_last) {
  SequenceLp lp = solveSequenceLp(p_, p_.start, cells, hints, goal_in_last);
  solves_ += lp.solves;
  return lp;
}

SequenceLp WindowedLp::solve(const std::vector<const Cell*>& cells, const std::vector<VecX>& prefix,
                             const std::vector<FaceRow>& hints, bool goal_in_last) {
  const int k = static_cast<int>(cells.size()) - 1;
  const int frozen = full_ ? 0 : std::clamp(k - kWindow, 0, static_cast<int>(prefix.size()));
  if (frozen == 0) return solveWhole(cells, hints, goal_in_last);
  STPLAN_ASSERT(frozen < static_cast<int>(cells.size()));
  const std::vector<const Cell*> window(cells.begin() + frozen, cells.end());
  std::vector<FaceRow> kept, shifted;
  for (const FaceRow& r : hints) {
    if (r.point > frozen) shifted.push_back({r.point - frozen, r.piece, r.face});
    else kept.push_back(r);
  }
  SequenceLp lp = solveSequenceLp(p_, prefix[frozen - 1], window, shifted, goal_in_last);
  solves_ += lp.solves;
  if (!lp.feasible) {
    ++frozen_failures_;
    return lp;
  }
  for (FaceRow& r : lp.rows) r.point += frozen;
  kept.insert(kept.end(), lp.rows.begin(), lp.rows.end());
  lp.rows = std::move(kept);
  lp.points.insert(lp.points.begin(), prefix.begin(), prefix.begin() + frozen);
  if (p_.objective != ObjectiveType::kMinTime) lp.value += pathLength(lp.points, frozen);
  return lp;
}

double WindowedLp::pathLength(const std::vector<VecX>& points, int n) const {
  double length = 0.0;
  const VecX* a = &p_.start;
  for (int i = 0; i < n; ++i) {
    double seg = 0.0;
    for (const VecX& dir : p_.length_dirs) seg = std::max(seg, dir.dot(points[i].head(p_.dim) - a->head(p_.dim)));
    length += seg;
    a = &points[i];
  }
  return length;
}

}  // namespace stplan::planner::internal
