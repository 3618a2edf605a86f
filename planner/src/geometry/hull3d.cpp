// Convex hull of a 3D point set (up to the reader's 256 vertices) and
// point-to-face distances. Quickhull (conflict lists, farthest point first)
// finds the hull facets; the face planes, their order and their vertex loops
// then follow the rules of the former O(n^4) brute force over point triples
// (kept as the reference in tests/planner/hull3d_test.cpp), so the output is
// the same wherever that one's faces were well defined.
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

#include "geometry/geometry_internal.h"

namespace stplan::planner::internal {

namespace {

using Vec3 = Eigen::Vector3d;

Vec3 v3(const VecX& p) { return Vec3(p[0], p[1], p[2]); }

struct Plane {
  Vec3 normal;
  double offset;
};

// A hull triangle: v counter-clockwise seen from outside; nb[e] is the facet
// across the edge v[e] -> v[(e + 1) % 3].
struct Facet {
  std::array<int, 3> v;
  std::array<int, 3> nb{-1, -1, -1};
  Vec3 normal;
  double offset = 0.0;
  std::vector<int> outside;  // conflict list: points more than tol above
  bool alive = true;
  int mark = 0;
};

class Quickhull {
 public:
  // flat: all points within it of a line or a plane are refused; tol: a
  // point is outside a facet when more than tol above its plane.
  Quickhull(const std::vector<Vec3>& pts, double flat, double tol) : pts_(pts), flat_(flat), tol_(tol) {}

  // Triangles of the hull; empty for a flat set.
  std::vector<Facet> run() {
    if (!initialSimplex()) return {};
    for (std::size_t f = 0; f < facets_.size(); ++f) {
      while (facets_[f].alive && !facets_[f].outside.empty()) addPoint(static_cast<int>(f));
    }
    std::vector<Facet> out;
    for (Facet& f : facets_) {
      if (f.alive) out.push_back(std::move(f));
    }
    return out;
  }

 private:
  double dist(const Facet& f, int p) const { return f.normal.dot(pts_[p]) + f.offset; }

  int newFacet(int a, int b, int c) {
    Facet f;
    f.v = {a, b, c};
    const Vec3 n = (pts_[b] - pts_[a]).cross(pts_[c] - pts_[a]);
    f.normal = n.normalized();
    f.offset = -f.normal.dot((pts_[a] + pts_[b] + pts_[c]) / 3.0);
    facets_.push_back(std::move(f));
    return static_cast<int>(facets_.size()) - 1;
  }

  // Moves each point to the conflict list of the facet it is farthest above
  // (by more than tol); points above none are inside (or on) the hull.
  void assign(const std::vector<int>& points, const std::vector<int>& facets) {
    for (int p : points) {
      int best = -1;
      double best_d = tol_;
      for (int f : facets) {
        const double d = dist(facets_[f], p);
        if (d > best_d) {
          best_d = d;
          best = f;
        }
      }
      if (best >= 0) facets_[best].outside.push_back(p);
    }
  }

  bool initialSimplex() {
    const int n = static_cast<int>(pts_.size());
    // The farthest pair among the axis extremes, the point farthest from
    // their line, the point farthest from the plane of the three.
    std::array<int, 6> ext{};
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        if (pts_[i][k] < pts_[ext[2 * k]][k]) ext[2 * k] = i;
        if (pts_[i][k] > pts_[ext[2 * k + 1]][k]) ext[2 * k + 1] = i;
      }
    }
    int a = 0, b = 0;
    double best = -1.0;
    for (int i : ext) {
      for (int j : ext) {
        const double d = (pts_[i] - pts_[j]).squaredNorm();
        if (d > best) best = d, a = i, b = j;
      }
    }
    const Vec3 dir = (pts_[b] - pts_[a]).normalized();
    int c = -1;
    best = flat_;
    for (int i = 0; i < n; ++i) {
      const Vec3 r = pts_[i] - pts_[a];
      const double d = (r - r.dot(dir) * dir).norm();
      if (d > best) best = d, c = i;
    }
    if (c < 0) return false;
    const Vec3 nrm = (pts_[b] - pts_[a]).cross(pts_[c] - pts_[a]).normalized();
    int d = -1;
    best = flat_;
    for (int i = 0; i < n; ++i) {
      const double h = std::abs(nrm.dot(pts_[i] - pts_[a]));
      if (h > best) best = h, d = i;
    }
    if (d < 0) return false;
    if (nrm.dot(pts_[d] - pts_[a]) > 0.0) std::swap(b, c);  // d below (a, b, c)
    const int f0 = newFacet(a, b, c), f1 = newFacet(a, d, b), f2 = newFacet(b, d, c),
              f3 = newFacet(c, d, a);
    // Edges: f0 a->b|f1, b->c|f2, c->a|f3; f1 a->d|f3, d->b|f2, b->a|f0;
    // f2 b->d|f1, d->c|f3, c->b|f0; f3 c->d|f2, d->a|f1, a->c|f0.
    facets_[f0].nb = {f1, f2, f3};
    facets_[f1].nb = {f3, f2, f0};
    facets_[f2].nb = {f1, f3, f0};
    facets_[f3].nb = {f2, f1, f0};
    std::vector<int> rest;
    for (int i = 0; i < n; ++i) {
      if (i != a && i != b && i != c && i != d) rest.push_back(i);
    }
    assign(rest, {f0, f1, f2, f3});
    return true;
  }

  // Facets seen from p (p more than `tol` above), grown from `start` across
  // edges; the boundary edges of that region, in order, when they form one
  // simple cycle.
  bool visibleRegion(int start, int p, double tol, std::vector<int>& visible,
                     std::vector<std::array<int, 3>>& horizon) {
    ++stamp_;
    visible.assign(1, start);
    facets_[start].mark = stamp_;
    for (std::size_t i = 0; i < visible.size(); ++i) {
      for (int g : facets_[visible[i]].nb) {
        if (facets_[g].mark != stamp_ && dist(facets_[g], p) > tol) {
          facets_[g].mark = stamp_;
          visible.push_back(g);
        }
      }
    }
    // Horizon edges (from, to, facet beyond), chained by their end vertex.
    std::vector<std::array<int, 3>> edges;
    for (int f : visible) {
      for (int e = 0; e < 3; ++e) {
        const int g = facets_[f].nb[e];
        if (facets_[g].mark != stamp_) edges.push_back({facets_[f].v[e], facets_[f].v[(e + 1) % 3], g});
      }
    }
    horizon.clear();
    if (edges.size() < 3) return false;
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 1; i < edges.size(); ++i) {
      if (edges[i][0] == edges[i - 1][0]) return false;  // pinched at a vertex
    }
    auto from = [&](int v) {
      auto it = std::lower_bound(edges.begin(), edges.end(), std::array<int, 3>{v, -1, -1});
      return it != edges.end() && (*it)[0] == v ? &*it : nullptr;
    };
    const std::array<int, 3>* e = &edges.front();
    do {
      horizon.push_back(*e);
      e = from((*e)[1]);
    } while (e != nullptr && e != &edges.front() && horizon.size() <= edges.size());
    return e == &edges.front() && horizon.size() == edges.size();
  }

  void addPoint(int start) {
    Facet& sf = facets_[start];
    int p = sf.outside.front();
    for (int q : sf.outside) {
      if (dist(sf, q) > dist(sf, p)) p = q;
    }
    std::vector<int> visible;
    std::vector<std::array<int, 3>> horizon;
    // Near-coplanar facets can make the region seen within tolerance
    // non-disk-like; taking the facets p is on as well repairs that.
    if (!visibleRegion(start, p, tol_, visible, horizon) &&
        !visibleRegion(start, p, -tol_, visible, horizon)) {
      std::erase(facets_[start].outside, p);  // unrepairable: leave p out
      return;
    }
    std::vector<int> orphans;
    for (int f : visible) {
      facets_[f].alive = false;
      for (int q : facets_[f].outside) {
        if (q != p) orphans.push_back(q);
      }
      facets_[f].outside.clear();
    }
    const std::size_t m = horizon.size();
    std::vector<int> created(m);
    for (std::size_t k = 0; k < m; ++k) created[k] = newFacet(horizon[k][0], horizon[k][1], p);
    for (std::size_t k = 0; k < m; ++k) {
      Facet& f = facets_[created[k]];
      const int beyond = horizon[k][2];
      f.nb = {beyond, created[(k + 1) % m], created[(k + m - 1) % m]};
      Facet& g = facets_[beyond];
      for (int e = 0; e < 3; ++e) {
        if (g.v[e] == horizon[k][1] && g.v[(e + 1) % 3] == horizon[k][0]) g.nb[e] = created[k];
      }
    }
    assign(orphans, created);
  }

  const std::vector<Vec3>& pts_;
  double flat_, tol_;
  std::vector<Facet> facets_;
  int stamp_ = 0;
};

}  // namespace

double pointSegmentDistance(const VecX& q, const VecX& a, const VecX& b) {
  const VecX ab = b - a;
  const double len2 = ab.squaredNorm();
  double s = len2 > 0.0 ? (q - a).dot(ab) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return (q - (a + s * ab)).norm();
}

double pointFaceDistance(const VecX& q, const Face& face, const std::vector<VecX>& vertices,
                         double s) {
  // The foot of q on the plane is inside the face when it is on the inner
  // side of every edge; then the plane distance is the answer.
  const Vec3 n = v3(face.normal);
  const Vec3 foot = v3(q) - s * n;
  bool inside = true;
  const std::size_t m = face.loop.size();
  for (std::size_t i = 0; i < m && inside; ++i) {
    const Vec3 a = v3(vertices[face.loop[i]]);
    const Vec3 b = v3(vertices[face.loop[(i + 1) % m]]);
    if ((b - a).cross(foot - a).dot(n) < 0.0) inside = false;
  }
  if (inside) return s;
  double best = kInfinity;
  for (std::size_t i = 0; i < m; ++i) {
    best = std::min(best, pointSegmentDistance(q, vertices[face.loop[i]],
                                               vertices[face.loop[(i + 1) % m]]));
  }
  return best;
}

namespace {

// A face plane found from a point triple, the key of the brute force's order.
struct Found {
  std::array<std::size_t, 3> triple;
  Plane plane;
};

// The rules of the brute force, on the distinct points and their eps: which
// triples give face planes, which planes hold or cover a Quickhull facet,
// and a face's vertex loop.
class FaceRules {
 public:
  FaceRules(const std::vector<Vec3>& pts, double eps) : pts_(pts), eps_(eps), n_(pts.size()) {}

  // |cross| is the longest side times the least height: the triple is
  // collinear when that height is within eps. (The former code compared
  // |cross| with eps * scale, which at 1e6 m refused bodies under ~30 m.)
  bool collinear(std::size_t i, std::size_t j, std::size_t k, double len) const {
    const double side =
        std::max({(pts_[j] - pts_[i]).norm(), (pts_[k] - pts_[i]).norm(), (pts_[k] - pts_[j]).norm()});
    return len <= eps_ * side;
  }

  // The plane of a triple (not collinear) with every point within eps on its
  // inner side, oriented outwards; false when there is none.
  bool triplePlane(std::size_t i, std::size_t j, std::size_t k, Plane& pl) const {
    Vec3 normal = (pts_[j] - pts_[i]).cross(pts_[k] - pts_[i]);
    const double len = normal.norm();
    if (collinear(i, j, k, len)) return false;
    normal /= len;
    double offset = -normal.dot(pts_[i]);
    bool below = true, above = true;
    for (const Vec3& p : pts_) {
      const double s = normal.dot(p) + offset;
      below = below && s <= eps_;
      above = above && s >= -eps_;
      if (!below && !above) return false;
    }
    if (!below) {
      normal = -normal;
      offset = -offset;
    }
    pl = {normal, offset};
    return true;
  }

  // The plane faces the way of facet f and has its corners within eps.
  bool holds(const Plane& pl, const Facet& f) const {
    if (pl.normal.dot(f.normal) <= 0.0) return false;
    for (int v : f.v) {
      if (std::abs(pl.normal.dot(pts_[v]) + pl.offset) > eps_) return false;
    }
    return true;
  }

  // The triple's plane passes within 2 eps of f's corners (a cheap test
  // before triplePlane's O(n) one).
  bool fitsFacet(std::size_t i, std::size_t j, std::size_t k, const Facet& f) const {
    Vec3 normal = (pts_[j] - pts_[i]).cross(pts_[k] - pts_[i]);
    const double len = normal.norm();
    if (collinear(i, j, k, len)) return false;
    normal /= len;
    for (int v : f.v) {
      if (std::abs(normal.dot(pts_[v] - pts_[i])) > 2.0 * eps_) return false;
    }
    return true;
  }

  bool same(const Plane& p, const Plane& q) const {
    return (p.normal - q.normal).norm() <= 1e-9 && std::abs(p.offset - q.offset) <= eps_;
  }

  // The first triple (in index order) among the points near t whose plane
  // holds t and repeats no kept plane of an earlier triple, onto `out`.
  void search(const Facet& t, const std::vector<Found>& kept, std::vector<Found>& out) {
    // A plane through other points of the face may tilt by up to ~2 eps.
    cand_.clear();
    for (std::size_t i = 0; i < n_; ++i) {
      if (std::abs(t.normal.dot(pts_[i]) + t.offset) <= 4.0 * eps_) cand_.push_back(i);
    }
    // Cheap tests before the O(n) one; the budget only bites on inputs so
    // degenerate that no triple fits.
    int budget = 2000;
    for (std::size_t a = 0; a < cand_.size() && budget > 0; ++a) {
      for (std::size_t b = a + 1; b < cand_.size() && budget > 0; ++b) {
        for (std::size_t c = b + 1; c < cand_.size() && budget > 0; ++c) {
          if (!fitsFacet(cand_[a], cand_[b], cand_[c], t)) continue;
          --budget;
          const std::array<std::size_t, 3> triple{cand_[a], cand_[b], cand_[c]};
          Plane pl;
          if (!triplePlane(cand_[a], cand_[b], cand_[c], pl) || !holds(pl, t)) continue;
          if (std::any_of(kept.begin(), kept.end(),
                          [&](const Found& k) { return k.triple < triple && same(k.plane, pl); })) {
            continue;
          }
          out.push_back({triple, pl});
          return;
        }
      }
    }
  }

  // A face's corners: the points within eps of its plane, counter-clockwise
  // about the outward normal (2D hull by angle, then pruning).
  std::vector<std::size_t> cornersOf(const Plane& pl) const {
    std::vector<std::size_t> on;
    for (std::size_t i = 0; i < n_; ++i) {
      if (std::abs(pl.normal.dot(pts_[i]) + pl.offset) <= eps_) on.push_back(i);
    }
    Vec3 c = Vec3::Zero();
    for (std::size_t i : on) c += pts_[i];
    c /= static_cast<double>(on.size());
    // The angle origin is the first point off the centroid: the former code
    // took on[0] even when it was the centroid, and then sorted by noise.
    std::size_t first = 0;
    while (first + 1 < on.size() && (pts_[on[first]] - c).norm() <= eps_) ++first;
    const Vec3 u = (pts_[on[first]] - c).normalized();
    const Vec3 w = pl.normal.cross(u);
    auto angle = [&](std::size_t i) {
      const Vec3 d = pts_[i] - c;
      return std::atan2(d.dot(w), d.dot(u));
    };
    std::sort(on.begin(), on.end(), [&](std::size_t a, std::size_t b) { return angle(a) < angle(b); });
    bool pruned = true;
    while (pruned && on.size() > 3) {
      pruned = false;
      for (std::size_t i = 0; i < on.size(); ++i) {
        const Vec3& a = pts_[on[(i + on.size() - 1) % on.size()]];
        const Vec3& b = pts_[on[i]];
        const Vec3& d = pts_[on[(i + 1) % on.size()]];
        // b within eps of the chord a-d (or inside it) is no corner.
        if ((b - a).cross(d - b).dot(pl.normal) <= eps_ * (d - a).norm()) {
          on.erase(on.begin() + static_cast<long>(i));
          pruned = true;
          break;
        }
      }
    }
    return on;
  }

  // The face of plane pl with corners `loop` covers facet t (within eps).
  bool covers(const Plane& pl, const std::vector<std::size_t>& loop, const Facet& t) const {
    if (pl.normal.dot(t.normal) <= 0.0) return false;
    for (int v : t.v) {
      if (std::abs(pl.normal.dot(pts_[v]) + pl.offset) > 2.0 * eps_) return false;
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const Vec3& a = pts_[loop[i]];
        const Vec3& b = pts_[loop[(i + 1) % loop.size()]];
        if ((b - a).cross(pts_[v] - a).dot(pl.normal) < -eps_ * (b - a).norm()) return false;
      }
    }
    return true;
  }

 private:
  const std::vector<Vec3>& pts_;
  const double eps_;
  const std::size_t n_;
  std::vector<std::size_t> cand_;  // search()'s buffer
};

// The input without repeated points (within eps); throws on a bad input.
std::vector<Vec3> distinctPoints(const std::vector<VecX>& input, double eps) {
  std::vector<Vec3> pts;
  for (const VecX& p : input) {
    const Vec3 q = v3(p);
    bool seen = false;
    for (const Vec3& o : pts) seen = seen || (o - q).norm() <= eps;
    if (!seen) pts.push_back(q);
  }
  if (pts.size() < 4) throw GeometryError("polytope: needs at least 4 distinct vertices");
  return pts;
}

// Large facets first: their planes are well conditioned, and the small
// ones then mostly lie on a face already found.
std::vector<std::size_t> largestFirst(const std::vector<Vec3>& pts, const std::vector<Facet>& facets) {
  std::vector<double> area(facets.size());
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto& v = facets[f].v;
    area[f] = (pts[v[1]] - pts[v[0]]).cross(pts[v[2]] - pts[v[0]]).norm();
  }
  std::vector<std::size_t> order(facets.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });
  return order;
}

// Each facet gets a plane that holds it; then the planes are deduplicated
// in triple order as the brute force did. A facet whose plane was dropped
// for repeating an earlier one that does not hold it searches again, as
// the brute force would have gone on to a later triple. The kept planes.
std::vector<Found> facePlanes(FaceRules& rules, const std::vector<Facet>& facets,
                              const std::vector<std::size_t>& order) {
  std::vector<Found> found, kept;
  for (int round = 0; round < 8; ++round) {
    std::vector<Found> fresh;
    for (std::size_t f : order) {
      const Facet& t = facets[f];
      auto holdsT = [&](const Found& x) { return rules.holds(x.plane, t); };
      if (std::any_of(kept.begin(), kept.end(), holdsT) || std::any_of(fresh.begin(), fresh.end(), holdsT)) {
        continue;
      }
      rules.search(t, kept, fresh);
    }
    if (fresh.empty()) break;
    found.insert(found.end(), fresh.begin(), fresh.end());
    std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) { return x.triple < y.triple; });
    found.erase(std::unique(found.begin(), found.end(),
                            [](const Found& x, const Found& y) { return x.triple == y.triple; }),
                found.end());
    kept.clear();
    for (const Found& x : found) {
      if (std::none_of(kept.begin(), kept.end(), [&](const Found& k) { return rules.same(k.plane, x.plane); })) {
        kept.push_back(x);
      }
    }
  }
  return kept;
}

// Where points are coplanar only in parts (within eps), no face plane may
// hold a facet; it is enough that a face's loop covers it (within eps).
// Else the brute force would have left a hole in the surface: the facet's
// own plane is added as a face (to `kept` and its loop to `loops`), even if
// it repeats another.
void coverEveryFacet(const FaceRules& rules, const std::vector<Facet>& facets, const std::vector<std::size_t>& order,
                     std::vector<Found>& kept, std::vector<std::vector<std::size_t>>& loops) {
  for (std::size_t f : order) {
    const Facet& t = facets[f];
    bool covered = false;
    for (std::size_t k = 0; k < kept.size() && !covered; ++k) covered = rules.holds(kept[k].plane, t);
    for (std::size_t k = 0; k < kept.size() && !covered; ++k) covered = rules.covers(kept[k].plane, loops[k], t);
    if (covered) continue;
    std::array<std::size_t, 3> triple{static_cast<std::size_t>(t.v[0]), static_cast<std::size_t>(t.v[1]),
                                      static_cast<std::size_t>(t.v[2])};
    std::sort(triple.begin(), triple.end());
    Plane pl;
    if (rules.triplePlane(triple[0], triple[1], triple[2], pl) && rules.holds(pl, t)) {
      kept.push_back({triple, pl});
      loops.push_back(rules.cornersOf(pl));
    }
  }
}

// The faces in triple order, each vertex numbered where it first appears.
HullResult hullOf(const std::vector<Vec3>& pts, const std::vector<Found>& kept,
                  const std::vector<std::vector<std::size_t>>& loops) {
  std::vector<std::size_t> rank(kept.size());
  std::iota(rank.begin(), rank.end(), 0);
  std::stable_sort(rank.begin(), rank.end(), [&](std::size_t x, std::size_t y) { return kept[x].triple < kept[y].triple; });
  HullResult out;
  std::vector<int> index_of(pts.size(), -1);
  for (std::size_t k : rank) {
    const Plane& pl = kept[k].plane;
    Face face;
    face.normal = VecX(3);
    face.normal << pl.normal[0], pl.normal[1], pl.normal[2];
    face.offset = pl.offset;
    for (std::size_t i : loops[k]) {
      if (index_of[i] < 0) {
        index_of[i] = static_cast<int>(out.vertices.size());
        VecX v(3);
        v << pts[i][0], pts[i][1], pts[i][2];
        out.vertices.push_back(v);
      }
      face.loop.push_back(index_of[i]);
    }
    out.faces.push_back(face);
  }
  return out;
}

}  // namespace

HullResult convexHull3d(const std::vector<VecX>& input) {
  for (const VecX& p : input) {
    if (p.size() != 3) throw GeometryError("polytope: vertices must have 3 coordinates");
  }
  double scale = 1.0;
  for (const VecX& p : input) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double eps = 1e-9 * scale;
  const std::vector<Vec3> pts = distinctPoints(input, eps);

  // As in the brute force, a face plane is the plane of a point triple (not
  // collinear) with every point within eps on its inner side; the earliest
  // triple (in index order) of the points on a face gives its plane, and the
  // faces come in the order of those triples.
  //
  // Near-exact facets (tol far below eps, far above rounding): every point is
  // then within eps below each facet's plane, so that plane holds it and is
  // a face plane of the brute force; the faces within eps are merged below.
  const std::vector<Facet> facets = Quickhull(pts, eps, 1e-3 * eps).run();
  const std::vector<std::size_t> order = largestFirst(pts, facets);
  FaceRules rules(pts, eps);
  std::vector<Found> kept = facePlanes(rules, facets, order);
  std::vector<std::vector<std::size_t>> loops;
  for (const Found& k : kept) loops.push_back(rules.cornersOf(k.plane));
  coverEveryFacet(rules, facets, order, kept, loops);
  if (kept.size() < 4) throw GeometryError("polytope: vertices are flat (zero volume)");
  return hullOf(pts, kept, loops);
}

}  // namespace stplan::planner::internal
