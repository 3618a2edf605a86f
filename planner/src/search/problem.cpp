#include "search/problem.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace stplan::planner::internal {

namespace {

constexpr int kPolygonSides = 32;
constexpr int kSphereDirections = 98;

std::vector<VecX> circleDirections(int n, double phase) {
  std::vector<VecX> dirs;
  for (int m = 0; m < n; ++m) {
    const double a = 2.0 * std::numbers::pi * (m + phase) / n;
    VecX d(2);
    d << std::cos(a), std::sin(a);
    dirs.push_back(d);
  }
  return dirs;
}

// Evenly spread unit vectors (Fibonacci sphere), deterministic.
std::vector<VecX> sphereDirections(int n) {
  std::vector<VecX> dirs;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(1.0 - z * z);
    VecX d(3);
    d << r * std::cos(golden * i), r * std::sin(golden * i), z;
    dirs.push_back(d);
  }
  return dirs;
}

// The largest vertex norm of { v : d . v <= 1 for all d } (3D): every
// vertex is where three planes meet; brute force, run once per process.
double maxVertexNorm3(const std::vector<VecX>& dirs) {
  double worst = 0.0;
  const std::size_t n = dirs.size();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      for (std::size_t c = b + 1; c < n; ++c) {
        Eigen::Matrix3d m;
        m.row(0) = dirs[a].head(3).transpose();
        m.row(1) = dirs[b].head(3).transpose();
        m.row(2) = dirs[c].head(3).transpose();
        if (std::abs(m.determinant()) < 1e-9) continue;
        const Eigen::Vector3d v = m.partialPivLu().solve(Eigen::Vector3d::Ones());
        bool inside = true;
        for (const VecX& d : dirs) {
          if (d[0] * v[0] + d[1] * v[1] + d[2] * v[2] > 1.0 + 1e-9) {
            inside = false;
            break;
          }
        }
        if (inside) worst = std::max(worst, v.norm());
      }
    }
  }
  return worst;
}

}  // namespace

SpeedLimit speedLimit(int dim, SpeedNorm norm, double vmax) {
  SpeedLimit s;
  if (norm == SpeedNorm::kInf) {
    for (int i = 0; i < dim; ++i) {
      for (double sign : {1.0, -1.0}) {
        VecX d = VecX::Zero(dim);
        d[i] = sign;
        s.dirs.push_back(d);
      }
    }
    s.cap = vmax;
    return s;
  }
  if (dim == 2) {
    // Regular polygon with its vertices on the circle of radius vmax.
    s.dirs = circleDirections(kPolygonSides, 0.0);
    s.cap = vmax * std::cos(std::numbers::pi / kPolygonSides);
    return s;
  }
  static const double worst = maxVertexNorm3(sphereDirections(kSphereDirections));
  s.dirs = sphereDirections(kSphereDirections);
  s.cap = vmax / worst;
  return s;
}

std::vector<VecX> lengthDirections(int dim) {
  return dim == 2 ? circleDirections(kPolygonSides, 0.5) : sphereDirections(kSphereDirections);
}

Problem buildProblem(const Scenario& sc, double inflation, std::string& why_not) {
  Problem p;
  const int d = sc.dim();
  p.dim = d;
  p.inflation = inflation;
  const Robot& robot = sc.robot;
  p.t_start = robot.start_time;
  p.start = VecX(d + 1);
  p.start.head(d) = robot.start;
  p.start[d] = robot.start_time;
  p.goal = robot.goal;
  p.ws_min = sc.workspace.min;
  p.ws_max = sc.workspace.max;
  p.speed = speedLimit(d, robot.speed_norm, robot.vmax);
  p.objective = sc.objective.type;
  if (sc.objective.final_time) p.final_time = *sc.objective.final_time;
  p.length_dirs = lengthDirections(d);

  // Arrive only once nothing covers the goal any more.
  p.t_goal_min = robot.start_time;
  for (const auto& [lo, hi] : coverIntervals(sc, robot.goal, inflation, 0.0)) {
    if (hi == kForever) {
      why_not = "the goal lies within radius + safety_margin of an obstacle for ever (from t = " +
                std::to_string(lo) + " s)";
      return p;
    }
    p.t_goal_min = std::max(p.t_goal_min, hi);
  }

  // Horizon: given, or long enough to wait for the last obstacle move and
  // then cross the workspace three times at full speed.
  if (sc.horizon) {
    p.horizon = *sc.horizon;
  } else {
    double last_move = robot.start_time;
    for (const Obstacle& o : sc.obstacles) {
      const double rest = o.restTime();
      if (std::isfinite(rest)) last_move = std::max(last_move, rest);
    }
    const double span = (p.ws_max - p.ws_min).sum();
    p.horizon = std::max(last_move, p.t_goal_min) + 3.0 * span / robot.vmax + 1.0;
  }
  if (p.objective == ObjectiveType::kFixedTime) p.horizon = std::max(p.horizon, p.final_time);

  for (SpaceTimeObstacle& st : buildSpaceTimeObstacles(sc, inflation, robot.start_time)) {
    if (st.t0 > p.horizon) continue;
    // Start inside this piece?
    if (st.t0 <= robot.start_time && robot.start_time <= st.t1) {
      double best = -kForever;
      for (const SpaceTimeFace& f : st.faces) best = std::max(best, f.eval(p.start));
      if (best < 0.0) {
        why_not = "the start lies within radius + safety_margin of obstacle " +
                  sc.obstacles[st.obstacle].id + " at robot.start_time";
        return p;
      }
    }
    // Drop pieces that cannot reach the workspace or the robot: the swept
    // box of the body over the piece against the box the robot can reach.
    const Obstacle& ob = sc.obstacles[st.obstacle];
    const double ta = std::max(st.t0, robot.start_time);
    const double tb = std::min(st.t1, p.horizon);
    const VecX o_a = st.offset_t0 + st.velocity * (ta - st.t0);
    const VecX o_b = st.offset_t0 + st.velocity * (tb - st.t0);
    const VecX lo = ob.body.lower() + o_a.cwiseMin(o_b) - VecX::Constant(d, inflation);
    const VecX hi = ob.body.upper() + o_a.cwiseMax(o_b) + VecX::Constant(d, inflation);
    const double reach = robot.vmax * (tb - robot.start_time);
    bool relevant = true;
    for (int i = 0; i < d; ++i) {
      const double r_lo = std::max(p.ws_min[i], robot.start[i] - reach);
      const double r_hi = std::min(p.ws_max[i], robot.start[i] + reach);
      if (hi[i] < r_lo || lo[i] > r_hi) relevant = false;
    }
    if (relevant) p.pieces.push_back(std::move(st));
  }
  return p;
}

}  // namespace stplan::planner::internal
