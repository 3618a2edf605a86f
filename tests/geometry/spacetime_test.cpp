#include <gtest/gtest.h>

#include "stplan/io/io.h"
#include "stplan/planner/spacetime.h"
#include "test_util.h"

namespace stplan::planner {
namespace {

using test::vec;

TEST(SpaceTime, MovingBoxFacesMatchAnalyticPosition) {
  const Scenario sc = io::parseScenario(test::scenario2d(R"([{"id": "A",
      "shape": {"type": "box", "center": [0, 0], "half_extents": [1, 1]},
      "motion": [{"duration": 2, "velocity": [1, 0]}, {"duration": 1, "velocity": [0, 2]}]}])"));
  const auto st = buildSpaceTimeObstacles(sc, 0.0, 0.0);
  ASSERT_EQ(st.size(), 3u);  // two pieces and the rest after them
  auto inside = [&](const SpaceTimeObstacle& o, double x, double y, double t) {
    const VecX z = vec({x, y, t});
    for (const auto& f : o.faces) if (f.eval(z) >= 0) return false;
    return true;
  };
  // At t = 1 the box is centred at (1, 0); at t = 2.5 at (2, 1); after 3 at (2, 2).
  EXPECT_TRUE(inside(st[0], 1.9, 0, 1));
  EXPECT_FALSE(inside(st[0], 2.1, 0, 1));
  EXPECT_FALSE(inside(st[0], 1.0, 0, 2.5));  // piece 0 ends at t = 2
  EXPECT_TRUE(inside(st[1], 2, 1.9, 2.5));
  EXPECT_FALSE(inside(st[1], 2, 2.1, 2.5));
  EXPECT_TRUE(inside(st[2], 2, 2.9, 100));
  EXPECT_EQ(sc.obstacles[0].offsetAt(2.5), vec({2, 1}));
}

TEST(SpaceTime, InflationPushesFacesOut) {
  const Scenario sc = io::parseScenario(test::scenario2d(R"([{"shape": {"type": "box", "center": [0, 0], "half_extents": [1, 1]}}])"));
  const auto st = buildSpaceTimeObstacles(sc, 0.5, 0.0);
  ASSERT_EQ(st.size(), 1u);
  // Static for ever: no time faces; four pushed-out edges and four corner cuts.
  EXPECT_EQ(st[0].faces.size(), 8u);
  EXPECT_EQ(st[0].spatial_faces, 8u);
  auto outside = [&](double x, double y) {
    for (const auto& f : st[0].faces) if (f.eval(vec({x, y, 3})) >= 0) return true;
    return false;
  };
  EXPECT_FALSE(outside(1.49, 0));
  EXPECT_TRUE(outside(1.5, 0));
  // The corner cut touches the rounded corner of box + disc at 45 degrees.
  const double r = 0.5 / std::sqrt(2.0);
  EXPECT_FALSE(outside(1 + r - 1e-9, 1 + r - 1e-9));
  EXPECT_TRUE(outside(1 + r + 1e-9, 1 + r + 1e-9));
  // A point the plain pushed-out square would refuse, but the disc clears.
  EXPECT_TRUE(outside(1.45, 1.45));
}

TEST(SpaceTime, CoverIntervalsOfAPassingBox) {
  const Scenario sc = io::parseScenario(test::scenario2d(R"([{"shape": {"type": "box", "center": [-5, 0], "half_extents": [1, 1]},
      "motion": [{"duration": 20, "velocity": [1, 0]}]}])"));
  const auto iv = coverIntervals(sc, vec({0, 0}), 0.0, 0.0);
  ASSERT_EQ(iv.size(), 1u);
  EXPECT_NEAR(iv[0].first, 4.0, 1e-12);
  EXPECT_NEAR(iv[0].second, 6.0, 1e-12);
}

}  // namespace
}  // namespace stplan::planner
