// Agreement of the Box2D replay with the exact checker over 1200 seeded
// trajectories: random plans, plans pushed into obstacles, grazing passes
// at gaps around the skin, and obstacles faster than the robot. Outside the
// documented band the verdicts agree, and the replay misses no collision.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdio>
#include <random>

#include "stplan/planner/checker.h"
#include "stplan/sim/replay.h"
#include "test_util.h"

namespace stplan::test {
namespace {

using planner::VecX;

class CaseMaker {
 public:
  explicit CaseMaker(std::uint64_t seed) : rng_(seed) {}

  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int pick(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }

  /// A random convex obstacle: a box, or a polygon of 3..12 vertices (more
  /// than Box2D's 8 gets split into pieces).
  planner::Obstacle obstacle(int j, double max_speed) {
    const VecX c = vec({u(-7, 7), u(-7, 7)});
    planner::ConvexPolytope body = planner::ConvexPolytope::box(c, vec({u(0.1, 1.2), u(0.1, 1.2)}));
    if (pick(2) == 1) {
      const int n = 3 + pick(10);
      const double radius = u(0.2, 1.3), phase = u(0, 6.3);
      std::vector<VecX> v;
      for (int k = 0; k < n; ++k) {
        const double a = phase + 2.0 * M_PI * k / n;
        v.push_back(c + vec({radius * std::cos(a), 0.7 * radius * std::sin(a)}));
      }
      body = planner::ConvexPolytope::polygon(v);
    }
    planner::Obstacle ob{"O" + std::to_string(j), planner::ShapeKind::kPolygon, body, {}};
    const int pieces = pick(4);  // 0: static
    for (int k = 0; k < pieces; ++k) {
      const double speed = u(0.0, max_speed), a = u(0, 6.3);
      const bool forever = k == pieces - 1 && pick(3) == 0;
      ob.motion.push_back({forever ? planner::kForever : u(0.2, 3.0),
                           vec({speed * std::cos(a), speed * std::sin(a)})});
      // Slow for-ever motion would make the replay's rest phase very long.
      if (forever && speed < 0.5) ob.motion.back().velocity *= 0.5 / std::max(speed, 1e-3);
    }
    return ob;
  }

  planner::Scenario field(int obstacles, double max_speed) {
    planner::Scenario sc;
    sc.name = "agreement";
    sc.workspace = {vec({-10, -10}), vec({10, 10})};
    sc.robot.vmax = 5.0;
    sc.robot.speed_norm = planner::SpeedNorm::kTwo;
    sc.robot.radius = pick(3) == 0 ? 0.0 : u(0.05, 0.5);
    for (int j = 0; j < obstacles; ++j) sc.obstacles.push_back(obstacle(j, max_speed));
    return sc;
  }

  /// Waypoints at most vmax apart per second, inside [-9, 9]^2.
  planner::Trajectory path(const planner::Scenario& sc, int rows) {
    planner::Trajectory tr{{0.0, vec({u(-9, 9), u(-9, 9)})}};
    for (int i = 1; i < rows; ++i) {
      const VecX target = vec({u(-9, 9), u(-9, 9)});
      const double dist = (target - tr.back().x).norm();
      tr.push_back({tr.back().t + std::max(0.1, dist / sc.robot.vmax * u(1.0, 2.0)), target});
    }
    return tr;
  }

  /// A small box shot across the path at 10..50 m/s: it crosses the
  /// robot's position of time t_c within 0.6 m, resting off-field before.
  planner::Obstacle bullet(int j, const planner::Trajectory& tr) {
    const double t_c = u(tr.front().t, tr.back().t);
    const double a = u(0, 6.3), speed = u(10, 50), miss = u(0, 0.6), b = u(0, 6.3);
    const VecX v = vec({speed * std::cos(a), speed * std::sin(a)});
    const VecX p = planner::positionAt(tr, t_c) + vec({miss * std::cos(b), miss * std::sin(b)});
    const double lead = std::min(t_c, 0.3);  // s of flight before the crossing
    const double half = u(0.05, 0.2);
    planner::Obstacle ob{"B" + std::to_string(j), planner::ShapeKind::kBox,
                         planner::ConvexPolytope::box(p - v * lead, vec({half, half})), {}};
    if (t_c - lead > 0.0) ob.motion.push_back({t_c - lead, vec({0, 0})});
    ob.motion.push_back({planner::kForever, v});
    return ob;
  }

  std::mt19937_64 rng_;
};

void finish(planner::Scenario& sc, const planner::Trajectory& tr) {
  sc.robot.start = tr.front().x;
  sc.robot.goal = tr.back().x;
}

/// A pass along one edge of obstacle j at a chosen exact gap, at the time
/// t_pass, with the obstacle possibly moving.
planner::Trajectory grazing(CaseMaker& m, const planner::Scenario& sc, int j, double gap) {
  const planner::Obstacle& ob = sc.obstacles[j];
  const double t_pass = m.u(0.5, 3.0);
  const planner::ConvexPolytope body = ob.body.translated(ob.offsetAt(t_pass));
  const planner::Face& f = body.faces()[m.pick(static_cast<int>(body.faces().size()))];
  const VecX a = body.vertices()[f.loop[0]], b = body.vertices()[f.loop[1]];
  const VecX mid = 0.5 * (a + b) + f.normal * (sc.robot.radius + gap);
  const VecX along = (b - a).normalized() * m.u(0.1, 0.45) * (b - a).norm();
  // Moves with the obstacle's velocity plus a slide along the edge, so the
  // gap to the edge stays `gap` near t_pass.
  const VecX v = ob.velocityAt(t_pass);
  const double h = 0.5;
  planner::Trajectory tr{{t_pass - h, VecX(mid - along - v * h)}, {t_pass, mid},
                         {t_pass + h, VecX(mid + along + v * h)}};
  for (planner::Waypoint& w : tr) w.x = w.x.cwiseMax(-9.5).cwiseMin(9.5);
  return tr;
}

TEST(ReplayAgreement, MatchesTheExactCheckerOutsideTheBand) {
  CaseMaker m(0x5eed5eedULL);
  const int kCases = 1200;
  int exact_collisions = 0, clean_outside = 0, in_band = 0, grazes = 0;
  for (int i = 0; i < kCases; ++i) {
    const int family = i % 4;
    planner::Scenario sc = m.field(family == 3 ? 2 : 4, 2.0);
    planner::Trajectory tr;
    if (family == 2) {
      // Grazing: a gap drawn around the band, some right at its edges.
      const double edges[] = {-3e-6, 1e-6, 0.0099, 0.0101, 0.0102};
      const double gap = m.pick(4) == 0 ? edges[m.pick(5)] : m.u(-0.03, 0.05);
      sc.obstacles.erase(sc.obstacles.begin() + 1, sc.obstacles.end());
      tr = grazing(m, sc, 0, gap);
      ++grazes;
    } else {
      tr = m.path(sc, 3 + m.pick(4));
      if (family == 3) {
        // Fast: bullets much faster than the robot cross its path.
        for (int b = 0; b < 3; ++b) sc.obstacles.push_back(m.bullet(b, tr));
      }
      if (family == 1) {
        // Pushed: one waypoint moved next to (or into) an obstacle.
        const std::size_t w = 1 + static_cast<std::size_t>(m.pick(static_cast<int>(tr.size()) - 1));
        const planner::Obstacle& ob = sc.obstacles[m.pick(static_cast<int>(sc.obstacles.size()))];
        const double a = m.u(0, 6.3);
        const VecX centre = ob.body.centroid() + ob.offsetAt(tr[w].t);
        const VecX target = centre + vec({std::cos(a), std::sin(a)}) * ob.body.boundingRadius() * m.u(0.3, 1.6);
        tr[w].x = target.cwiseMax(-9.5).cwiseMin(9.5);
        for (std::size_t k = 1; k < tr.size(); ++k) {  // keep within vmax
          const double need = (tr[k].x - tr[k - 1].x).norm() / sc.robot.vmax;
          const double shift = std::max(0.0, need - (tr[k].t - tr[k - 1].t));
          for (std::size_t q = k; q < tr.size(); ++q) tr[q].t += shift;
        }
      }
    }
    finish(sc, tr);
    sc.robot.start_time = tr.front().t;
    const planner::CheckReport exact = planner::checkTrajectory(sc, tr);
    sim::ReplayOptions opt;
    opt.dt = std::array<double, 3>{1e-3, 1e-2, 0.05}[i % 3];
    const sim::ReplayReport replay = sim::replayTrajectory(sc, tr, opt);
    ASSERT_TRUE(exact.speed_ok && replay.speed_ok) << "case " << i;
    const sim::ClearanceBand& band = replay.band;
    const double e = exact.min_clearance;
    const std::string where = "case " + std::to_string(i) + " family " + std::to_string(family) +
                              " dt " + std::to_string(opt.dt) + " exact clearance " + std::to_string(e);
    if (!exact.collision_free) {
      ++exact_collisions;
      EXPECT_FALSE(replay.collision_free) << "missed collision, " << where;
      EXPECT_LT(e, band.lower) << where;
    } else if (e > band.upper) {
      ++clean_outside;
      EXPECT_TRUE(replay.collision_free) << "false contact, " << where << " first at t = " << replay.contacts[0].t;
    } else {
      ++in_band;
    }
    // The sharp statement: contact exactly below the threshold, up to the slack.
    if (e < band.threshold - band.slack) { EXPECT_FALSE(replay.collision_free) << where; }
    if (e > band.threshold + band.slack) { EXPECT_TRUE(replay.collision_free) << where; }
    // The replay samples the clearance; it never claims it smaller than it is.
    if (std::isfinite(e)) { EXPECT_GE(replay.min_clearance, e - band.slack) << where; }
  }
  std::printf("agreement: %d cases, %d exact collisions, %d clean outside the band, %d in the band\n", kCases,
              exact_collisions, clean_outside, in_band);
  // Every kind of case is well represented.
  EXPECT_GT(exact_collisions, 200);
  EXPECT_GT(clean_outside, 200);
  EXPECT_GT(in_band, 30);
  EXPECT_EQ(grazes, kCases / 4);
}

}  // namespace
}  // namespace stplan::test
