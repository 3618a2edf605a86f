#include "search/static_bound.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <queue>
#include <vector>

#include <Eigen/Core>

#include "stplan/planner/checker.h"

namespace stplan::planner::internal {

namespace {

using Vec2 = Eigen::Vector2d;

// Sides of the polygon that stands in for the robot's disc: 32 (a corner's
// path at most 0.5 % of the radius shorter than round the disc), fewer among
// many obstacles, as the graph's work grows with the square of its nodes.
// A multiple of 4, so that a box's grown faces are exact.
int discSides(std::size_t obstacles) {
  return std::clamp(static_cast<int>(2400 / std::max<std::size_t>(obstacles, 1)) / 4 * 4, 8, 32);
}
// Rounding guard (m): a segment is blocked, and a vertex dropped, only
// where it lies deeper than this inside an obstacle (erring towards a
// shorter path, never a longer one).
constexpr double kDeep = 1e-9;
// The checker allows 1e-12 m beyond vmax * dt per segment: this covers
// plans of up to 1000 segments.
constexpr double kSegmentAllowance = 1e-9;
// Vertex-polygon and node-pair tests before the bound gives up and claims
// nothing (about 0.1-0.3 s): it runs after every solved min-time plan,
// outside the planner's time limit. The mazes and polygon grids of
// quality_bench (up to 354 obstacles) need at most 4e6.
constexpr long kWorkLimit = 60'000'000;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Counter-clockwise convex hull without collinear points (Andrew's chain).
std::vector<Vec2> hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// A convex polygon, counter-clockwise; face i (from v[i] to v[i+1]) holds
// the points x with n[i] . x + o[i] <= 0.
struct Poly {
  std::vector<Vec2> v, n;
  std::vector<double> o;
  Vec2 lo, hi;

  explicit Poly(std::vector<Vec2> vertices) : v(std::move(vertices)) {
    lo = hi = v.front();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2 e = v[(i + 1) % v.size()] - v[i];
      const Vec2 normal = Vec2(e.y(), -e.x()).normalized();
      n.push_back(normal);
      o.push_back(-normal.dot(v[i]));
      lo = lo.cwiseMin(v[i]);
      hi = hi.cwiseMax(v[i]);
    }
  }
  // The largest face value: the depth (negated) inside, at most the distance outside.
  double outside(const Vec2& x) const {
    double s = -kForever;
    for (std::size_t i = 0; i < n.size(); ++i) s = std::max(s, n[i].dot(x) + o[i]);
    return s;
  }
  // Whether the segment a-b runs deeper than kDeep inside: the interval of
  // the parameter where every face is <= -kDeep is not empty.
  bool blocks(const Vec2& a, const Vec2& b) const {
    if (std::max(a.x(), b.x()) <= lo.x() || std::min(a.x(), b.x()) >= hi.x() ||
        std::max(a.y(), b.y()) <= lo.y() || std::min(a.y(), b.y()) >= hi.y()) {
      return false;
    }
    double s0 = 0.0, s1 = 1.0;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const double fa = n[i].dot(a) + o[i] + kDeep, fb = n[i].dot(b) + o[i] + kDeep;
      if (fa > 0.0 && fb > 0.0) return false;
      if (fa > 0.0) s0 = std::max(s0, fa / (fa - fb));
      else if (fb > 0.0) s1 = std::min(s1, fa / (fa - fb));
      if (s0 > s1) return false;
    }
    return true;
  }
};

// The body grown by a regular polygon (disc > 0) or eroded by -disc.
std::optional<Poly> grown(const ConvexPolytope& body, double disc, int sides, bool circumscribed) {
  std::vector<Vec2> pts;
  for (const VecX& x : body.vertices()) pts.emplace_back(x[0], x[1]);
  std::vector<Vec2> base = hull(pts);
  if (disc > 0.0) {
    // Inscribed in the disc: vertices on it, at 0 and 90 degrees among
    // them. Circumscribed: turned by half a side, circumradius
    // disc / cos(pi / n), so that its edges touch the disc there.
    const double r = circumscribed ? disc / std::cos(std::numbers::pi / sides) : disc;
    const double turn = circumscribed ? 0.5 : 0.0;
    std::vector<Vec2> sum;
    for (const Vec2& p : base) {
      for (int k = 0; k < sides; ++k) {
        const double a = 2.0 * std::numbers::pi * (k + turn) / sides;
        sum.push_back(p + r * Vec2(std::cos(a), std::sin(a)));
      }
    }
    base = hull(sum);
  } else if (disc < 0.0) {
    // Clip by every face moved inwards by -disc (Sutherland-Hodgman).
    const Poly body_poly(base);
    for (std::size_t i = 0; i < body_poly.n.size() && base.size() >= 3; ++i) {
      auto f = [&](const Vec2& x) { return body_poly.n[i].dot(x) + body_poly.o[i] - disc; };
      std::vector<Vec2> kept;
      for (std::size_t j = 0; j < base.size(); ++j) {
        const Vec2& a = base[j];
        const Vec2& b = base[(j + 1) % base.size()];
        const double fa = f(a), fb = f(b);
        if (fa <= 0.0) kept.push_back(a);
        if ((fa < 0.0) != (fb < 0.0) && fa != fb) kept.push_back(a + (fa / (fa - fb)) * (b - a));
      }
      base = hull(kept);
    }
  }
  if (base.size() < 3) return std::nullopt;  // eroded away: nothing the robot must avoid
  return Poly(std::move(base));
}

// The polygons' boxes in a uniform grid, so that a segment meets only the
// polygons near it.
class Grid {
 public:
  Grid(const std::vector<Poly>& polys, const Vec2& lo, const Vec2& hi) : polys_(polys), lo_(lo) {
    side_ = std::clamp(static_cast<int>(2.0 * std::sqrt(static_cast<double>(polys.size()))), 1, 128);
    cell_ = (hi - lo).cwiseMax(Vec2(1e-9, 1e-9)) / side_;
    cells_.resize(static_cast<std::size_t>(side_) * side_);
    stamp_.assign(polys.size(), 0);
    for (std::size_t j = 0; j < polys.size(); ++j) {
      const int x0 = index(polys[j].lo.x(), 0), x1 = index(polys[j].hi.x(), 0);
      const int y0 = index(polys[j].lo.y(), 1), y1 = index(polys[j].hi.y(), 1);
      for (int x = x0; x <= x1; ++x)
        for (int y = y0; y <= y1; ++y) cells_[x * side_ + y].push_back(static_cast<int>(j));
    }
  }

  // Whether any polygon blocks a-b; the columns are visited from a's end
  // on, so a blocked segment usually stops early.
  bool blocked(const Vec2& a, const Vec2& b) {
    ++now_;
    const int xa = index(a.x(), 0), xb = index(b.x(), 0);
    const int step = xb >= xa ? 1 : -1;
    for (int x = xa;; x += step) {
      // The segment's y range inside column x (both ends when vertical).
      double ya = a.y(), yb = b.y();
      if (xa != xb) {
        const double c0 = lo_.x() + x * cell_.x(), c1 = c0 + cell_.x();
        auto yAt = [&](double cx) {
          const double s = std::clamp((cx - a.x()) / (b.x() - a.x()), 0.0, 1.0);
          return a.y() + s * (b.y() - a.y());
        };
        ya = yAt(c0);
        yb = yAt(c1);
      }
      const int y0 = index(std::min(ya, yb), 1), y1 = index(std::max(ya, yb), 1);
      for (int y = y0; y <= y1; ++y) {
        for (int j : cells_[x * side_ + y]) {
          if (stamp_[j] == now_) continue;
          stamp_[j] = now_;
          if (polys_[j].blocks(a, b)) return true;
        }
      }
      if (x == xb) return false;
    }
  }

 private:
  int index(double v, int axis) const {
    const double i = std::floor((v - lo_[axis]) / cell_[axis]);
    return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(side_ - 1)));
  }
  const std::vector<Poly>& polys_;
  Vec2 lo_, cell_;
  int side_ = 1;
  std::vector<std::vector<int>> cells_;
  std::vector<long> stamp_;
  long now_ = 0;
};

// A node of the visibility graph: start, goal, or a vertex of a polygon
// (one node per polygon, also where polygons share a vertex).
struct Node {
  Vec2 x;
  int poly = -1;  // -1 for start and goal
  int vertex = 0;
};

// Whether u-w may be an edge of a shortest path at u: a shortest path that
// bends at u wraps some polygon that has u as a vertex and leaves along a
// line with that polygon on one side (else the bend could be cut short; a
// polygon whose inside lies on both sides of the line contains the
// continuation of an edge, and so lies outside the turn). u's node of that
// polygon keeps the edge.
bool tangentAt(const Node& u, const Vec2& w, const std::vector<Poly>& polys) {
  if (u.poly < 0) return true;
  const std::vector<Vec2>& v = polys[u.poly].v;
  const std::size_t m = v.size();
  const Vec2 d = w - u.x;
  const Vec2 prev = v[(u.vertex + m - 1) % m] - u.x, next = v[(u.vertex + 1) % m] - u.x;
  const double c1 = cross(d, prev), c2 = cross(d, next);
  const double tol = 1e-12 * d.norm() * (prev.norm() + next.norm());
  return !((c1 > tol && c2 < -tol) || (c1 < -tol && c2 > tol));
}

}  // namespace

bool neverMoves(const Obstacle& ob) {
  return std::all_of(ob.motion.begin(), ob.motion.end(),
                     [](const MotionPiece& p) { return p.velocity.isZero(0.0); });
}

std::optional<double> staticPathLength(const Scenario& sc, double disc, bool circumscribed) {
  if (sc.dim() != 2) return std::nullopt;
  std::vector<const Obstacle*> fixed;
  for (const Obstacle& ob : sc.obstacles) {
    if (neverMoves(ob)) fixed.push_back(&ob);
  }
  std::vector<Poly> polys;
  for (const Obstacle* ob : fixed) {
    if (std::optional<Poly> p = grown(ob->body, disc, discSides(fixed.size()), circumscribed)) {
      polys.push_back(std::move(*p));
    }
  }
  if (polys.empty()) return std::nullopt;

  const Robot& robot = sc.robot;
  auto length = [&](const Vec2& d) {
    return robot.speed_norm == SpeedNorm::kInf ? d.cwiseAbs().maxCoeff() : d.norm();
  };
  // The checker lets waypoints lie endpoint_tolerance outside the
  // workspace, and the start and goal be missed by as much again.
  const CheckOptions check;
  const Vec2 grow = Vec2::Constant(2.0 * check.endpoint_tolerance + kDeep);
  const Vec2 ws_lo = Vec2(sc.workspace.min[0], sc.workspace.min[1]) - grow;
  const Vec2 ws_hi = Vec2(sc.workspace.max[0], sc.workspace.max[1]) + grow;

  std::vector<Node> nodes{{Vec2(robot.start[0], robot.start[1])}, {Vec2(robot.goal[0], robot.goal[1])}};
  long work = 0;
  for (std::size_t j = 0; j < polys.size(); ++j) {
    work += static_cast<long>(polys[j].v.size() * polys.size());
    if (work > kWorkLimit) return std::nullopt;
    for (std::size_t i = 0; i < polys[j].v.size(); ++i) {
      const Vec2& x = polys[j].v[i];
      // A shortest path bends only at vertices of the free space, so not
      // at a vertex outside the workspace or deep inside another polygon.
      if ((x.array() < ws_lo.array()).any() || (x.array() > ws_hi.array()).any()) continue;
      bool inside = false;
      for (std::size_t k = 0; k < polys.size() && !inside; ++k) {
        const Poly& q = polys[k];
        if (k == j || (x.array() <= q.lo.array()).any() || (x.array() >= q.hi.array()).any()) continue;
        inside = q.outside(x) < -kDeep;
      }
      if (!inside) nodes.push_back({x, static_cast<int>(j), static_cast<int>(i)});
    }
  }

  Vec2 lo = ws_lo, hi = ws_hi;
  for (const Node& n : nodes) {
    lo = lo.cwiseMin(n.x);
    hi = hi.cwiseMax(n.x);
  }
  Grid grid(polys, lo, hi);

  // A* from the start with the straight-line length as the (consistent)
  // heuristic; a node's edges are tested when it is expanded.
  const std::size_t n = nodes.size();
  std::vector<double> g(n, kForever);
  std::vector<char> closed(n, 0);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto h = [&](std::size_t i) { return length(nodes[1].x - nodes[i].x); };
  g[0] = 0.0;
  open.push({h(0), 0});
  while (!open.empty()) {
    const std::size_t u = open.top().second;
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    if (u == 1) return g[1];
    const Node& nu = nodes[u];
    work += static_cast<long>(n);
    if (work > kWorkLimit) return std::nullopt;
    for (std::size_t w = 1; w < n; ++w) {
      if (closed[w]) continue;
      const Node& nw = nodes[w];
      const double cand = g[u] + length(nw.x - nu.x);
      if (cand >= g[w]) continue;
      if (nw.poly >= 0 && nw.poly == nu.poly) {
        // Along the polygon's own boundary only between neighbours (a chord
        // runs through its inside).
        const std::size_t m = polys[nu.poly].v.size();
        const std::size_t diff = (static_cast<std::size_t>(nw.vertex) + m - nu.vertex) % m;
        if (diff != 1 && diff != m - 1) continue;
      }
      if (!tangentAt(nu, nw.x, polys) || !tangentAt(nw, nu.x, polys)) continue;
      if (grid.blocked(nu.x, nw.x)) continue;
      g[w] = cand;
      open.push({cand + h(w), w});
    }
  }
  return std::nullopt;
}

std::optional<double> staticArrivalBound(const Scenario& sc) {
  const CheckOptions check;
  const Robot& robot = sc.robot;
  // The checker counts the disc as touching until it overlaps by more than
  // its tolerance, and it accepts a start and goal missed by
  // endpoint_tolerance (the path from the true start to the true goal is
  // that much longer and runs that much nearer the bodies): shrink the
  // disc by both.
  const double disc = robot.radius - check.tolerance - check.endpoint_tolerance - kDeep;
  const std::optional<double> path = staticPathLength(sc, disc, false);
  if (!path) return std::nullopt;
  const double travel = std::max(0.0, *path - 2.0 * check.endpoint_tolerance - kSegmentAllowance);
  // The checker's time and speed allowances.
  return robot.start_time - 1e-9 + travel / (robot.vmax * (1.0 + check.speed_tolerance));
}

}  // namespace stplan::planner::internal
