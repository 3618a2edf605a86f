#include <gtest/gtest.h>

#include "stplan/planner/polytope.h"
#include "test_util.h"

namespace stplan::planner {
namespace {

using test::vec;

TEST(Polytope, BoxSignedDistance2d) {
  const ConvexPolytope b = ConvexPolytope::box(vec({0, 0}), vec({1, 2}));
  EXPECT_EQ(b.faces().size(), 4u);
  EXPECT_DOUBLE_EQ(b.signedDistance(vec({0, 0})), -1.0);
  EXPECT_DOUBLE_EQ(b.signedDistance(vec({3, 0})), 2.0);
  EXPECT_DOUBLE_EQ(b.signedDistance(vec({1, 2})), 0.0);
  EXPECT_NEAR(b.signedDistance(vec({4, 6})), 5.0, 1e-12);  // corner: 3-4-5
}

TEST(Polytope, PolygonEitherWinding) {
  const auto cw = ConvexPolytope::polygon({vec({0, 0}), vec({0, 1}), vec({1, 0})});
  const auto ccw = ConvexPolytope::polygon({vec({0, 0}), vec({1, 0}), vec({0, 1})});
  EXPECT_DOUBLE_EQ(cw.signedDistance(vec({0.25, 0.25})), ccw.signedDistance(vec({0.25, 0.25})));
  EXPECT_LT(cw.signedDistance(vec({0.25, 0.25})), 0.0);
}

TEST(Polytope, PolygonRefusesBadShapes) {
  EXPECT_THROW(ConvexPolytope::polygon({vec({0, 0}), vec({1, 0})}), GeometryError);
  EXPECT_THROW(ConvexPolytope::polygon({vec({0, 0}), vec({1, 0}), vec({2, 0})}), GeometryError);
  // Non-convex (a dart).
  EXPECT_THROW(ConvexPolytope::polygon({vec({0, 0}), vec({2, 1}), vec({0, 2}), vec({1, 1})}),
               GeometryError);
  // Same-sign turns that wind twice (pentagram).
  std::vector<VecX> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * M_PI * (2 * k) / 5.0;
    star.push_back(vec({std::cos(a), std::sin(a)}));
  }
  EXPECT_THROW(ConvexPolytope::polygon(star), GeometryError);
  // Repeated vertex.
  EXPECT_THROW(ConvexPolytope::polygon({vec({0, 0}), vec({1, 0}), vec({1, 0}), vec({0, 1})}),
               GeometryError);
}

TEST(Polytope, HullOfCubeMergesCoplanarFaces) {
  const ConvexPolytope b = ConvexPolytope::box(vec({0, 0, 0}), vec({1, 1, 1}));
  EXPECT_EQ(b.faces().size(), 6u);
  EXPECT_EQ(b.vertices().size(), 8u);
  EXPECT_DOUBLE_EQ(b.signedDistance(vec({0, 0, 0})), -1.0);
  EXPECT_NEAR(b.signedDistance(vec({2, 2, 2})), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(b.signedDistance(vec({2, 2, 0})), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(b.signedDistance(vec({0, 0, 3})), 2.0, 1e-12);
}

TEST(Polytope, HullDropsInteriorPointsAndRefusesFlatSets) {
  const auto t = ConvexPolytope::hull({vec({0, 0, 0}), vec({1, 0, 0}), vec({0, 1, 0}), vec({0, 0, 1}),
                                       vec({0.1, 0.1, 0.1})});
  EXPECT_EQ(t.vertices().size(), 4u);
  EXPECT_EQ(t.faces().size(), 4u);
  EXPECT_THROW(ConvexPolytope::hull({vec({0, 0, 0}), vec({1, 0, 0}), vec({0, 1, 0}), vec({1, 1, 0})}),
               GeometryError);
}

TEST(Polytope, Translated) {
  const auto b = ConvexPolytope::box(vec({0, 0}), vec({1, 1})).translated(vec({5, 0}));
  EXPECT_DOUBLE_EQ(b.signedDistance(vec({5, 0})), -1.0);
  EXPECT_DOUBLE_EQ(b.lower()[0], 4.0);
}

}  // namespace
}  // namespace stplan::planner
