// ConvexPolytope::hull (quickhull in planner/src/geometry/hull3d.cpp) against the
// former brute force over point triples, kept here as the reference, and
// against the hull properties themselves for sets too large for it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "stplan/planner/polytope.h"

namespace stplan::planner {
namespace {

using Vec3 = Eigen::Vector3d;

VecX vx(const Vec3& p) {
  VecX v(3);
  v << p[0], p[1], p[2];
  return v;
}
Vec3 v3(const VecX& p) { return Vec3(p[0], p[1], p[2]); }

struct Hull {
  std::vector<VecX> vertices;
  std::vector<Face> faces;
};

// The O(n^4) hull that hull3d.cpp used before quickhull, verbatim but for the
// return type and three fixes made with quickhull (see hull3d.cpp): the
// collinearity and corner tests measure heights against eps instead of
// comparing areas with eps * scale, and a face loop's angle origin is never
// the centroid.
Hull bruteForceHull(const std::vector<VecX>& input) {
  for (const VecX& p : input) {
    if (p.size() != 3) throw GeometryError("polytope: vertices must have 3 coordinates");
  }
  double scale = 1.0;
  for (const VecX& p : input) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double eps = 1e-9 * scale;
  std::vector<Vec3> pts;
  for (const VecX& p : input) {
    const Vec3 q = v3(p);
    bool seen = false;
    for (const Vec3& o : pts) seen = seen || (o - q).norm() <= eps;
    if (!seen) pts.push_back(q);
  }
  const std::size_t n = pts.size();
  if (n < 4) throw GeometryError("polytope: needs at least 4 distinct vertices");

  struct Plane {
    Vec3 normal;
    double offset;
  };
  std::vector<Plane> planes;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        Vec3 normal = (pts[j] - pts[i]).cross(pts[k] - pts[i]);
        const double len = normal.norm();
        const double side = std::max({(pts[j] - pts[i]).norm(), (pts[k] - pts[i]).norm(),
                                      (pts[k] - pts[j]).norm()});
        if (len <= eps * side) continue;  // was eps * scale
        normal /= len;
        double offset = -normal.dot(pts[i]);
        bool below = true, above = true;
        for (const Vec3& p : pts) {
          const double s = normal.dot(p) + offset;
          below = below && s <= eps;
          above = above && s >= -eps;
        }
        if (!below && !above) continue;
        if (!below) {
          normal = -normal;
          offset = -offset;
        }
        bool dup = false;
        for (const Plane& pl : planes) {
          dup = dup || ((pl.normal - normal).norm() <= 1e-9 && std::abs(pl.offset - offset) <= eps);
        }
        if (!dup) planes.push_back({normal, offset});
      }
    }
  }
  if (planes.size() < 4) throw GeometryError("polytope: vertices are flat (zero volume)");

  Hull out;
  std::vector<int> index_of(n, -1);
  for (const Plane& pl : planes) {
    std::vector<std::size_t> on;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(pl.normal.dot(pts[i]) + pl.offset) <= eps) on.push_back(i);
    }
    Vec3 c = Vec3::Zero();
    for (std::size_t i : on) c += pts[i];
    c /= static_cast<double>(on.size());
    // The angle origin is the first point off the centroid: the former code
    // took on[0] even when it was the centroid, and then sorted by noise.
    std::size_t first = 0;
    while (first + 1 < on.size() && (pts[on[first]] - c).norm() <= eps) ++first;
    const Vec3 u = (pts[on[first]] - c).normalized();
    const Vec3 w = pl.normal.cross(u);
    auto angle = [&](std::size_t i) {
      const Vec3 d = pts[i] - c;
      return std::atan2(d.dot(w), d.dot(u));
    };
    std::sort(on.begin(), on.end(), [&](std::size_t a, std::size_t b) { return angle(a) < angle(b); });
    bool pruned = true;
    while (pruned && on.size() > 3) {
      pruned = false;
      for (std::size_t i = 0; i < on.size(); ++i) {
        const Vec3& a = pts[on[(i + on.size() - 1) % on.size()]];
        const Vec3& b = pts[on[i]];
        const Vec3& d = pts[on[(i + 1) % on.size()]];
        if ((b - a).cross(d - b).dot(pl.normal) <= eps * (d - a).norm()) {  // was eps * scale
          on.erase(on.begin() + static_cast<long>(i));
          pruned = true;
          break;
        }
      }
    }
    Face face;
    face.normal = vx(pl.normal);
    face.offset = pl.offset;
    for (std::size_t i : on) {
      if (index_of[i] < 0) {
        index_of[i] = static_cast<int>(out.vertices.size());
        out.vertices.push_back(vx(pts[i]));
      }
      face.loop.push_back(index_of[i]);
    }
    out.faces.push_back(face);
  }
  return out;
}

struct Outcome {
  std::optional<Hull> hull;
  std::string error;
  std::optional<ConvexPolytope> body;
};

Outcome quick(const std::vector<VecX>& pts) {
  try {
    const ConvexPolytope p = ConvexPolytope::hull(pts);
    return {Hull{p.vertices(), p.faces()}, "", p};
  } catch (const GeometryError& e) {
    return {std::nullopt, e.what(), std::nullopt};
  }
}

Outcome brute(const std::vector<VecX>& pts) {
  try {
    return {bruteForceHull(pts), "", std::nullopt};
  } catch (const GeometryError& e) {
    return {std::nullopt, e.what(), std::nullopt};
  }
}

double scaleOf(const std::vector<VecX>& pts) {
  double s = 1.0;
  for (const VecX& p : pts) s = std::max(s, p.cwiseAbs().maxCoeff());
  return s;
}

using Key = std::array<double, 3>;
Key key(const VecX& p) { return {p[0], p[1], p[2]}; }

// The former code can emit one face more than once: planes through
// different triples of the same near-coplanar points, within eps of them but
// with normals more than 1e-9 apart (points jittered by ~eps, or eps large
// against the body far from the origin; for a flat set, every copy). A repeat
// has three corners within eps of an earlier face's plane and faces the same
// way; quickhull emits the face once, so the reference drops its repeats
// before comparing. Returns whether it dropped any.
bool dropRepeatedFaces(Outcome& want, double eps) {
  if (!want.hull) return false;
  const Hull& w = *want.hull;
  Hull out;
  std::map<int, int> index;
  for (const Face& f : w.faces) {
    bool repeat = false;
    for (const Face& k : out.faces) {
      if (k.normal.dot(f.normal) <= 0.0) continue;
      int on = 0;
      for (int v : f.loop) on += std::abs(k.normal.dot(w.vertices[v]) + k.offset) <= eps ? 1 : 0;
      repeat = repeat || on >= 3;
    }
    if (repeat) continue;
    Face g = f;
    for (int& v : g.loop) {
      auto [it, fresh] = index.try_emplace(v, static_cast<int>(out.vertices.size()));
      if (fresh) out.vertices.push_back(w.vertices[v]);
      v = it->second;
    }
    out.faces.push_back(g);
  }
  if (out.faces.size() == w.faces.size()) return false;
  if (out.faces.size() < 4) {
    want = {std::nullopt, "polytope: vertices are flat (zero volume)", std::nullopt};
  } else {
    want.hull = out;
  }
  return true;
}

// Empty when `got` matches `want`: the same error, or the same faces in the
// same order (downstream code refers to faces by index), planes within 1e-9
// (offsets relative to the coordinate scale) and the same vertex loops.
std::string compare(const Outcome& got, const Outcome& want, double scale) {
  if (!want.hull || !got.hull) {
    if (got.error == want.error) return "";
    return "error \"" + got.error + "\", reference error \"" + want.error + "\"";
  }
  const Hull& g = *got.hull;
  const Hull& w = *want.hull;
  if (g.faces.size() != w.faces.size()) {
    return std::to_string(g.faces.size()) + " faces, reference " + std::to_string(w.faces.size());
  }
  if (g.vertices.size() != w.vertices.size()) {
    return std::to_string(g.vertices.size()) + " vertices, reference " + std::to_string(w.vertices.size());
  }
  for (std::size_t f = 0; f < w.faces.size(); ++f) {
    const Face& a = g.faces[f];
    const Face& b = w.faces[f];
    if ((a.normal - b.normal).norm() > 1e-9 || std::abs(a.offset - b.offset) > 1e-9 * scale) {
      return "face " + std::to_string(f) + ": plane differs";
    }
    std::vector<Key> la, lb;
    for (int i : a.loop) la.push_back(key(g.vertices[i]));
    for (int i : b.loop) lb.push_back(key(w.vertices[i]));
    if (std::set<Key>(la.begin(), la.end()) != std::set<Key>(lb.begin(), lb.end())) {
      return "face " + std::to_string(f) + ": vertex set differs";
    }
    if (la != lb) return "face " + std::to_string(f) + ": loop order differs";
  }
  return "";
}

// Points a little above every face of the reference, over its interior
// (halfway from the face's centre to each corner), must be that far from
// `body`: a face missing or a loop too small would make them farther.
std::string checkDistances(const ConvexPolytope& body, const Hull& ref, double scale) {
  const double eps = 1e-9 * scale;
  const double lift = 1e-3 * (body.upper() - body.lower()).norm();
  for (std::size_t f = 0; f < ref.faces.size(); ++f) {
    const Face& face = ref.faces[f];
    VecX c = VecX::Zero(3);
    for (int v : face.loop) c += ref.vertices[v];
    c /= static_cast<double>(face.loop.size());
    for (int v : face.loop) {
      const VecX q = 0.5 * (c + ref.vertices[v]) + lift * face.normal;
      const double d = body.signedDistance(q);
      if (std::abs(d - lift) > 4.0 * eps) {
        return "reference face " + std::to_string(f) + ": distance " + std::to_string(d) + " for " +
               std::to_string(lift);
      }
    }
  }
  return "";
}

// For points jittered by about the tolerance, where the former code's faces
// are not well defined (which of several planes through near-coplanar points
// it emits depends on which triple comes first; it often emits several, and
// sometimes none holding a corner, leaving a hole): the same refusals, and
// the distance above every reference face is right.
std::string compareLoose(const Outcome& got, const Outcome& raw, double scale) {
  Outcome want = raw;
  dropRepeatedFaces(want, 1e-9 * scale);
  if (!want.hull || !got.hull) return compare(got, want, scale);
  return checkDistances(*got.body, *raw.hull, scale);
}

// What any hull must satisfy, without a reference: unit normals, every point
// on the inner side of every face (within the tolerance), each loop on its
// plane, strictly convex and counter-clockwise about the outward normal, and
// (when `closed`) the loops closing into a surface of genus 0 (each edge used
// once each way, V - E + F = 2).
std::string checkProperties(const std::vector<VecX>& pts, const Hull& h, bool closed = true) {
  const double eps = 1e-9 * scaleOf(pts);
  std::map<std::pair<int, int>, int> edges;
  for (std::size_t f = 0; f < h.faces.size(); ++f) {
    const Face& face = h.faces[f];
    const std::string at = "face " + std::to_string(f) + ": ";
    const Vec3 n = v3(face.normal);
    if (std::abs(n.norm() - 1.0) > 1e-12) return at + "normal not unit";
    for (const VecX& p : pts) {
      // 2 eps: a point dropped as a repeat may be eps beyond the one kept.
      if (n.dot(v3(p)) + face.offset > 2.0 * eps) return at + "a point is outside";
    }
    const std::size_t m = face.loop.size();
    if (m < 3) return at + "loop has fewer than 3 vertices";
    for (std::size_t i = 0; i < m; ++i) {
      const Vec3 a = v3(h.vertices[face.loop[i]]);
      const Vec3 b = v3(h.vertices[face.loop[(i + 1) % m]]);
      const Vec3 c = v3(h.vertices[face.loop[(i + 2) % m]]);
      if (std::abs(n.dot(a) + face.offset) > eps) return at + "loop vertex off the plane";
      if ((b - a).cross(c - b).dot(n) <= 0.0) return at + "loop not convex counter-clockwise";
      if (++edges[{face.loop[i], face.loop[(i + 1) % m]}] != 1 && closed) return at + "edge used twice";
    }
  }
  if (!closed) return "";
  for (const auto& [e, count] : edges) {
    if (!edges.contains({e.second, e.first})) return "edge without its reverse";
  }
  const long v = static_cast<long>(h.vertices.size()), e = static_cast<long>(edges.size() / 2),
             f = static_cast<long>(h.faces.size());
  if (v - e + f != 2) return "V - E + F = " + std::to_string(v - e + f);
  return "";
}

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  Vec3 inBox(double h) { return Vec3(uniform(-h, h), uniform(-h, h), uniform(-h, h)); }
  Vec3 onSphere(double r) {
    std::normal_distribution<double> g;
    Vec3 d(g(rng_), g(rng_), g(rng_));
    return r * d.normalized();
  }
  template <class T>
  void shuffle(std::vector<T>& v) {
    std::shuffle(v.begin(), v.end(), rng_);
  }

 private:
  std::mt19937_64 rng_;
};

std::vector<Vec3> cube() {
  std::vector<Vec3> v;
  for (int m = 0; m < 8; ++m) v.emplace_back(m & 1 ? 1 : -1, m & 2 ? 1 : -1, m & 4 ? 1 : -1);
  return v;
}

std::vector<Vec3> octahedron() {
  return {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
}

std::vector<Vec3> prism(int sides) {
  std::vector<Vec3> v;
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / sides;
    v.emplace_back(std::cos(a), std::sin(a), -1.0);
    v.emplace_back(std::cos(a), std::sin(a), 1.0);
  }
  return v;
}

// A solid's corners plus points inside it (shrunk copies of random convex
// combinations of the corners) and points on its boundary (midpoints of
// corner pairs that lie on a common face are on that face or edge).
std::vector<Vec3> withExtras(Gen& g, std::vector<Vec3> corners, int inside, int on_boundary) {
  std::vector<Vec3> pts = corners;
  const int m = static_cast<int>(corners.size());
  for (int k = 0; k < inside; ++k) {
    Vec3 p = Vec3::Zero();
    double total = 0.0;
    std::vector<double> w(m);
    for (double& x : w) total += (x = g.uniform(0.0, 1.0));
    for (int i = 0; i < m; ++i) p += w[i] / total * corners[i];
    pts.push_back(0.9 * p);
  }
  for (int k = 0; k < on_boundary; ++k) {
    const Vec3 a = corners[g.integer(0, m - 1)], b = corners[g.integer(0, m - 1)];
    pts.push_back(0.5 * (a + b));  // on the boundary when a, b share a face
  }
  return pts;
}

std::vector<VecX> place(const std::vector<Vec3>& pts, double size, const Vec3& offset) {
  std::vector<VecX> out;
  for (const Vec3& p : pts) out.push_back(vx(size * p + offset));
  return out;
}

// Runs `cases` seeded sets through both hulls; returns how many were solids
// (not refused), so that a family cannot pass by being refused throughout.
int crossCheck(const std::string& family, int cases, std::uint64_t seed,
               const std::function<std::vector<VecX>(Gen&)>& make, bool strict = true) {
  Gen g(seed);
  int solids = 0, repeats = 0;
  std::size_t faces = 0, reference_faces = 0;
  for (int c = 0; c < cases; ++c) {
    const std::vector<VecX> pts = make(g);
    const Outcome got = quick(pts);
    const Outcome raw = brute(pts);
    Outcome want = raw;
    repeats += dropRepeatedFaces(want, 1e-9 * scaleOf(pts)) ? 1 : 0;
    std::string diff = strict ? compare(got, want, scaleOf(pts)) : compareLoose(got, raw, scaleOf(pts));
    if (diff.empty() && strict && got.body) diff = checkDistances(*got.body, *want.hull, scaleOf(pts));
    EXPECT_EQ(diff, "") << family << " case " << c << " (" << pts.size() << " points)";
    if (got.hull && raw.hull) {
      faces += got.hull->faces.size();
      reference_faces += raw.hull->faces.size();
    }
    if (got.hull) {
      ++solids;
      const std::string bad = checkProperties(pts, *got.hull, strict);
      EXPECT_EQ(bad, "") << family << " case " << c;
    }
    if (!diff.empty()) return solids;
  }
  std::printf("%s: %d sets, %d solids, %d with repeated reference faces; %zu faces, reference %zu\n",
              family.c_str(), cases, solids, repeats, faces, reference_faces);
  EXPECT_LE(faces, reference_faces) << family;
  return solids;
}

TEST(PolytopeHull, MatchesBruteForceOnRandomPointsInABox) {
  const int solids = crossCheck("box", 800, 1, [](Gen& g) {
    const int n = g.integer(4, 40);
    const double size = std::pow(10.0, g.uniform(-2.0, 3.0));
    std::vector<VecX> pts;
    for (int i = 0; i < n; ++i) pts.push_back(vx(g.inBox(size)));
    return pts;
  });
  EXPECT_GE(solids, 790);
}

TEST(PolytopeHull, MatchesBruteForceOnPointsOnASphere) {
  const int solids = crossCheck("sphere", 600, 2, [](Gen& g) {
    const int n = g.integer(4, 48);
    const double r = std::pow(10.0, g.uniform(-1.0, 2.0));
    const Vec3 center = g.inBox(10.0);
    std::vector<VecX> pts;
    for (int i = 0; i < n; ++i) pts.push_back(vx(center + g.onSphere(r)));
    return pts;
  });
  EXPECT_GE(solids, 590);
}

std::vector<Vec3> someSolid(Gen& g) {
  switch (g.integer(0, 2)) {
    case 0: return cube();
    case 1: return octahedron();
    default: return prism(g.integer(3, 12));
  }
}

TEST(PolytopeHull, MatchesBruteForceOnSolidsWithInteriorAndBoundaryPoints) {
  // Coplanar points on faces and edges: the faces must merge as before.
  const int solids = crossCheck("solid", 900, 3, [](Gen& g) {
    std::vector<Vec3> pts = withExtras(g, someSolid(g), g.integer(0, 16), g.integer(0, 12));
    g.shuffle(pts);
    return place(pts, std::pow(10.0, g.uniform(-1.0, 2.0)), g.inBox(10.0));
  });
  EXPECT_EQ(solids, 900);
}

TEST(PolytopeHull, MatchesBruteForceWithRepeatedPoints) {
  // Exact copies and copies moved by far less than the tolerance.
  const int solids = crossCheck("repeated", 500, 4, [](Gen& g) {
    std::vector<Vec3> pts = g.integer(0, 1) ? withExtras(g, someSolid(g), g.integer(0, 6), 0)
                                            : std::vector<Vec3>{};
    for (int i = g.integer(4, 12); i > 0; --i) pts.push_back(g.inBox(1.0));
    const int base = static_cast<int>(pts.size());
    for (int i = g.integer(1, 12); i > 0; --i) {
      const Vec3 p = pts[g.integer(0, base - 1)];
      pts.push_back(g.integer(0, 1) ? p : Vec3(p + g.inBox(1e-12)));
    }
    g.shuffle(pts);
    return place(pts, std::pow(10.0, g.uniform(-1.0, 2.0)), g.inBox(10.0));
  });
  EXPECT_GE(solids, 490);
}

TEST(PolytopeHull, MatchesBruteForceWithNearCoplanarJitter) {
  // Every point moved by up to `jitter` of the body's size (which is the
  // coordinate scale here): coplanar points stay within the tolerance of
  // their face. From ~3e-10 on the former code's faces are ill defined
  // (see compareLoose), and the loops need not close up exactly.
  for (const double jitter : {1e-12, 1e-11, 1e-10, 3e-10, 1e-9}) {
    char name[32];
    std::snprintf(name, sizeof name, "jitter %g", jitter);
    const int solids = crossCheck(
        name, 500, 5,
        [&](Gen& g) {
          std::vector<Vec3> pts = withExtras(g, someSolid(g), g.integer(0, 6), g.integer(2, 16));
          for (Vec3& p : pts) p += g.inBox(jitter);
          g.shuffle(pts);
          return place(pts, std::pow(10.0, g.uniform(0.0, 2.0)), Vec3::Zero());
        },
        jitter <= 1e-10);
    EXPECT_EQ(solids, 500);
  }
}

TEST(PolytopeHull, MatchesBruteForceOnAFaceCurvedByAboutTheTolerance) {
  // A pyramid whose top is a dome sagging by 0.5 to 4 eps: points on it are
  // within eps of some of the planes through others but not of all, which
  // also makes the region a new point sees, within eps, not a disk at times.
  const int solids = crossCheck(
      "dome", 400, 9,
      [](Gen& g) {
        const double sag = g.uniform(0.5e-9, 4e-9);
        std::vector<Vec3> pts{Vec3(0, 0, -1)};
        for (int i = g.integer(8, 40); i > 0; --i) {
          const double x = g.uniform(-1, 1), y = g.uniform(-1, 1);
          pts.emplace_back(x, y, -sag * (x * x + y * y) / 2);
        }
        g.shuffle(pts);
        return place(pts, 1.0, Vec3::Zero());
      },
      false);
  EXPECT_EQ(solids, 400);
}

TEST(PolytopeHull, MatchesBruteForceFarFromTheOrigin) {
  // Coordinates near 1e6 m, bodies from 1 m to 1 km across (the former code
  // refused those under ~30 m there as flat and dropped small faces).
  const int solids = crossCheck("far", 600, 6, [&](Gen& g) {
    std::vector<Vec3> pts;
    if (g.integer(0, 1)) {
      pts = withExtras(g, someSolid(g), g.integer(0, 8), g.integer(0, 8));
    } else {
      for (int i = g.integer(4, 32); i > 0; --i) pts.push_back(g.inBox(1.0));
    }
    g.shuffle(pts);
    const Vec3 offset(g.uniform(-1e6, 1e6), g.uniform(-1e6, 1e6), g.uniform(-1e6, 1e6));
    return place(pts, std::pow(10.0, g.uniform(0.0, 3.0)), offset);
  });
  EXPECT_EQ(solids, 600);
}

TEST(PolytopeHull, MatchesBruteForceOnDegenerateSets) {
  // Flat, collinear and fewer than 4 distinct points: the same refusals.
  const int solids = crossCheck("degenerate", 600, 7, [](Gen& g) {
    std::vector<Vec3> pts;
    const int n = g.integer(1, 16);
    const Vec3 o = g.inBox(5.0), a = g.onSphere(1.0), b = g.onSphere(1.0);
    switch (g.integer(0, 3)) {
      case 0:  // in a plane
        for (int i = 0; i < n; ++i) pts.push_back(o + g.uniform(-2, 2) * a + g.uniform(-2, 2) * b);
        break;
      case 1:  // on a line
        for (int i = 0; i < n; ++i) pts.push_back(o + g.uniform(-2, 2) * a);
        break;
      case 2:  // three distinct points, repeated
        for (int i = 0; i < n + 3; ++i) pts.push_back(i % 3 == 0 ? o : i % 3 == 1 ? o + a : o + b);
        break;
      default:  // a plane and one point a hair (below the tolerance) off it
        for (int i = 0; i < n + 3; ++i) pts.push_back(o + g.uniform(-2, 2) * a + g.uniform(-2, 2) * b);
        pts.push_back(o + 1e-10 * a.cross(b).normalized());
    }
    return place(pts, 1.0, Vec3::Zero());
  });
  EXPECT_EQ(solids, 0);
}

TEST(PolytopeHull, RefusesWrongDimension) {
  std::vector<VecX> pts = place(cube(), 1.0, Vec3::Zero());
  pts.push_back(VecX::Zero(2));
  EXPECT_EQ(compare(quick(pts), brute(pts), 1.0), "");
  EXPECT_FALSE(quick(pts).hull.has_value());
}

TEST(PolytopeHull, FixesOfTheFormerCode) {
  // A 10 m box at 1e6 m: refused as flat before (areas against eps * scale).
  const ConvexPolytope far = ConvexPolytope::box(vx(Vec3(1e6, -1e6, 5e5)), vx(Vec3(5, 5, 5)));
  EXPECT_EQ(far.faces().size(), 6u);
  EXPECT_EQ(far.vertices().size(), 8u);
  EXPECT_NEAR(far.signedDistance(vx(Vec3(1e6, -1e6, 5e5 + 6))), 1.0, 1e-6);
  // A face centre listed first was the angle origin of that face's loop,
  // which then lost corners.
  std::vector<Vec3> pts{Vec3(0, 0, -1)};
  for (const Vec3& c : cube()) pts.push_back(c);
  const Outcome got = quick(place(pts, 1.0, Vec3::Zero()));
  ASSERT_TRUE(got.hull.has_value()) << got.error;
  EXPECT_EQ(checkProperties(place(pts, 1.0, Vec3::Zero()), *got.hull), "");
  for (const Face& f : got.hull->faces) { EXPECT_EQ(f.loop.size(), 4u); }
}

TEST(PolytopeHull, LargeSetsAreValidHulls) {
  // Up to the reader's limit of 256 vertices, too many for the reference.
  Gen g(8);
  for (int c = 0; c < 60; ++c) {
    std::vector<VecX> pts;
    const int n = g.integer(100, 256);
    const int kind = c % 3;
    for (int i = 0; i < n; ++i) {
      pts.push_back(vx(kind == 0 ? g.onSphere(3.0) : kind == 1 ? g.inBox(3.0) : Vec3(g.onSphere(3.0).array().round())));
    }
    const Outcome got = quick(pts);
    ASSERT_TRUE(got.hull.has_value()) << got.error;
    EXPECT_EQ(checkProperties(pts, *got.hull), "") << "case " << c;
    if (kind == 0) {
      EXPECT_EQ(got.hull->vertices.size(), static_cast<std::size_t>(n));
    }
  }
}

TEST(PolytopeHull, LargeDomesHaveTheRightDistanceAboveTheTop) {
  // 255 points on a top sagging by about eps (where a new point can see a
  // region that is not a disk, within eps, and quickhull has to repair it):
  // whatever the faces, the distance above the top must be right.
  Gen g(10);
  for (int c = 0; c < 40; ++c) {
    const double sag = g.uniform(0.5e-9, 4e-9);
    std::vector<VecX> pts{vx(Vec3(0, 0, -1))};
    for (int i = 0; i < 255; ++i) {
      // The first four are the corners: the top is the whole square.
      const double x = i < 4 ? (i & 1 ? 1 : -1) : g.uniform(-1, 1), y = i < 4 ? (i & 2 ? 1 : -1) : g.uniform(-1, 1);
      pts.push_back(vx(Vec3(x, y, -sag * (x * x + y * y) / 2)));
    }
    const Outcome got = quick(pts);
    ASSERT_TRUE(got.hull.has_value()) << got.error;
    EXPECT_EQ(checkProperties(pts, *got.hull, false), "") << "case " << c;
    for (int k = 0; k < 50; ++k) {
      const VecX q = vx(Vec3(g.uniform(-0.9, 0.9), g.uniform(-0.9, 0.9), 0.01));
      EXPECT_NEAR(got.body->signedDistance(q), 0.01, 1e-8) << "case " << c;
    }
  }
}

}  // namespace
}  // namespace stplan::planner
