#include "search/piece_boxes.h"

#include <algorithm>

#include "lp/lp.h"

namespace stplan::planner::internal {

namespace {

constexpr double kPad = 1e-6;   // m
constexpr double kWide = 1e7;   // m: column bounds, far beyond any workspace

}  // namespace

std::vector<PieceBox> pieceBoxes(const Problem& p) {
  const int d = p.dim;
  std::vector<PieceBox> out;
  out.reserve(p.pieces.size());
  std::vector<int> cols(d);
  std::vector<double> vals(d);
  for (int k = 0; k < d; ++k) cols[k] = k;
  for (const SpaceTimeObstacle& piece : p.pieces) {
    PieceBox box{VecX(d), VecX(d)};
    for (int c = 0; c < d; ++c) {
      for (int side = 0; side < 2; ++side) {
        LinearProgram lp;
        for (int k = 0; k < d; ++k) lp.addColumn(-kWide, kWide, k == c ? (side == 0 ? 1.0 : -1.0) : 0.0);
        for (std::size_t f = 0; f < piece.spatial_faces; ++f) {
          const SpaceTimeFace& face = piece.faces[f];  // inside: a_x . x + a_t t0 + b <= 0
          for (int k = 0; k < d; ++k) vals[k] = face.a[k];
          lp.addRow(cols, vals, -LinearProgram::kInf, -(face.a[d] * piece.t0 + face.b));
        }
        // A failed solve leaves the box as wide as the columns.
        const bool ok = lp.solve() == LinearProgram::Status::kOptimal;
        if (side == 0) box.lo[c] = (ok ? lp.solution()[c] : -kWide) - kPad;
        else box.hi[c] = (ok ? lp.solution()[c] : kWide) + kPad;
      }
    }
    out.push_back(std::move(box));
  }
  return out;
}

PieceBox sweptBox(const SpaceTimeObstacle& piece, const PieceBox& box, double ta, double tb) {
  PieceBox out{box.lo, box.hi};
  for (int c = 0; c < static_cast<int>(box.lo.size()); ++c) {
    const double va = piece.velocity[c] * (ta - piece.t0), vb = piece.velocity[c] * (tb - piece.t0);
    out.lo[c] += std::min(va, vb);
    out.hi[c] += std::max(va, vb);
  }
  return out;
}

}  // namespace stplan::planner::internal
