#include "search/path_cells.h"

#include "geometry/segment_clip.h"

namespace stplan::planner::internal {

namespace {

// Halvings of one segment before giving up (the path then stays unpolished).
constexpr int kMaxSplits = 24;

// The cell of segment a -> b, or false when some piece has no face that keeps it off.
bool cellOf(const Problem& p, const VecX& a, const VecX& b, Cell& cell) {
  cell.resize(p.pieces.size());
  for (std::size_t j = 0; j < p.pieces.size(); ++j) {
    const int f = separatingFace(p.pieces[j], a, b);
    if (f < 0) return false;
    cell[j] = static_cast<std::uint16_t>(f);
  }
  return true;
}

bool split(const Problem& p, const VecX& a, const VecX& b, int depth, std::vector<VecX>& points,
           std::vector<Cell>& cells) {
  Cell cell;
  if (cellOf(p, a, b, cell)) {
    if (!cells.empty() && cells.back() == cell) {
      points.back() = b;  // the same convex cell holds both segments, so the straight one too
    } else {
      cells.push_back(std::move(cell));
      points.push_back(b);
    }
    return true;
  }
  if (depth >= kMaxSplits) return false;
  const VecX mid = 0.5 * (a + b);
  return split(p, a, mid, depth + 1, points, cells) && split(p, mid, b, depth + 1, points, cells);
}

}  // namespace

PathCells cellsAlong(const Problem& problem, std::vector<VecX>& path) {
  PathCells out;
  if (path.size() < 2) return out;
  std::vector<VecX> points{path.front()};
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    if (!split(problem, path[i], path[i + 1], 0, points, out.cells)) {
      out.cells.clear();
      return out;
    }
  }
  path = std::move(points);
  return out;
}

}  // namespace stplan::planner::internal
