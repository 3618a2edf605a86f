// The scenario model: workspace, robot, objective and moving obstacles
// (stplan-scenario/1, docs/formats.md). Units: m and s.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "stplan/planner/polytope.h"
#include "stplan/planner/vec.h"

namespace stplan::planner {

inline constexpr double kForever = std::numeric_limits<double>::infinity();

/// Axis-aligned workspace box; its dimension (2 or 3) is the scenario's.
struct Workspace {
  VecX min;
  VecX max;
  int dim() const { return static_cast<int>(min.size()); }
  bool contains(const VecX& p, double tol = 0.0) const;
};

enum class SpeedNorm { kInf, kTwo };

struct Robot {
  VecX start;
  VecX goal;
  double vmax = 1.0;            ///< speed limit, m/s
  SpeedNorm speed_norm = SpeedNorm::kInf;
  double radius = 0.0;          ///< disc/ball radius, m (0: a point)
  double safety_margin = 0.0;   ///< clearance the planner keeps beyond radius, m
  double start_time = 0.0;      ///< s, >= 0
};

enum class ObjectiveType { kMinTime, kFixedTime, kMinDistance };

struct Objective {
  ObjectiveType type = ObjectiveType::kMinTime;
  std::optional<double> final_time;  ///< s; required for kFixedTime
};

/// One piece of piecewise-constant velocity.
struct MotionPiece {
  double duration = kForever;  ///< s, > 0; kForever only for the last piece
  VecX velocity;               ///< m/s
};

/// What the scenario file said the shape was (kept for drawing and output).
enum class ShapeKind { kBox, kPolygon, kPolytope };

/// A stretch of constant velocity: during [t0, t1] the body is translated by
/// offset_t0 + velocity * (t - t0). The spans of an obstacle cover [0, inf).
struct MotionSpan {
  double t0 = 0.0;
  double t1 = kForever;
  VecX offset_t0;
  VecX velocity;
  int piece = 0;  ///< index into Obstacle::motion; motion.size() for the rest after it
};

struct Obstacle {
  std::string id;
  ShapeKind kind = ShapeKind::kBox;
  ConvexPolytope body;               ///< at its position at time 0
  std::vector<MotionPiece> motion;   ///< empty: never moves

  /// Translation of the body at time t (>= 0) relative to time 0. Exact:
  /// sums whole pieces, then the partial one. After a finite last piece the
  /// obstacle rests.
  VecX offsetAt(double t) const;
  /// Velocity at time t; at a switching time, the velocity of the piece that
  /// starts there.
  VecX velocityAt(double t) const;
  /// The motion as spans covering [0, inf): one per piece, plus a resting
  /// span after a finite last piece (one static span without motion).
  std::vector<MotionSpan> spans() const;
  /// Time after which the obstacle no longer moves (kForever if it moves for ever).
  double restTime() const;
};

struct Scenario {
  std::string name;
  std::string description;
  Workspace workspace;
  std::optional<double> horizon;  ///< s; latest time a trajectory may use
  Robot robot;
  Objective objective;
  std::vector<Obstacle> obstacles;

  int dim() const { return workspace.dim(); }
};

}  // namespace stplan::planner
