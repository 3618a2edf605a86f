// The exact continuous-time collision checker for piecewise-linear plans.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"

namespace stplan::planner {

struct CheckOptions {
  /// A disc that overlaps an obstacle by at most this much (m) is touching,
  /// not colliding: the checker's tolerance band is [-tolerance, 0].
  double tolerance = 1e-6;
  /// Relative slack on the speed limit (absorbs rounding in written plans).
  double speed_tolerance = 1e-7;
  /// Distance (m) within which the start and goal count as met.
  double endpoint_tolerance = 1e-6;
};

/// The robot's disc entering an obstacle's interior by more than the tolerance.
struct Contact {
  double t = 0.0;       ///< s, when the overlap begins (depth 0)
  int obstacle = 0;     ///< index into Scenario::obstacles
  std::string id;       ///< the obstacle's id
  VecX position;        ///< robot position at t
  double depth = 0.0;   ///< deepest overlap during this contact, m
};

struct CheckReport {
  bool valid = false;            ///< all of the checks below passed
  bool collision_free = false;   ///< no contact, including resting at the goal
  std::vector<Contact> contacts; ///< begin events in time order
  double min_clearance = kForever;  ///< min gap between disc and obstacles, m
  double min_clearance_t = 0.0;     ///< when it happens, s
  bool speed_ok = false;
  bool time_ok = false;          ///< t non-decreasing, within horizon
  bool workspace_ok = false;
  bool starts_at_start = false;
  bool reaches_goal = false;
  bool objective_ok = false;     ///< fixed_time: arrives at final_time
  bool safe_at_goal = false;     ///< never hit while resting at the goal
  std::vector<std::string> problems;  ///< one human-readable line per failure
  long intervals = 0;            ///< segment x obstacle-piece intervals tested
};

/// A number in problem lines: 10 significant digits, e.g. "1.234567891".
std::string formatNumber(double value);

/// The checks of a trajectory that need no obstacle: timing, speed,
/// workspace, start, goal and objective. Part of checkTrajectory(); the
/// Box2D replay makes the same ones.
struct KinematicChecks {
  bool speed_ok = true;
  bool time_ok = true;         ///< starts at robot.start_time, t non-decreasing, within horizon
  bool monotone = true;        ///< t non-decreasing (a trajectory that is not cannot be replayed)
  bool workspace_ok = true;
  bool starts_at_start = false;
  bool reaches_goal = false;
  bool objective_ok = true;    ///< fixed_time: arrives at final_time
  std::vector<std::string> problems;  ///< one line per failure
};
/// `trajectory` must not be empty.
KinematicChecks checkKinematics(const Scenario& scenario, const Trajectory& trajectory,
                                const CheckOptions& options = {});

/// Moves the checks into a report that has the same fields (CheckReport,
/// sim::ReplayReport); its problem lines are replaced.
template <typename Report>
void fillKinematics(KinematicChecks&& k, Report& report) {
  report.speed_ok = k.speed_ok;
  report.time_ok = k.time_ok;
  report.workspace_ok = k.workspace_ok;
  report.starts_at_start = k.starts_at_start;
  report.reaches_goal = k.reaches_goal;
  report.objective_ok = k.objective_ok;
  report.problems = std::move(k.problems);
}

/// Decides exactly whether `trajectory` is a valid plan for `scenario`:
/// for every segment and obstacle piece (and the rest at the goal after
/// arrival) the relative motion is linear, and the signed distance along
/// it is convex, so its minimum is found to rounding. 2D and 3D, point and
/// disc robots.
CheckReport checkTrajectory(const Scenario& scenario, const Trajectory& trajectory,
                            const CheckOptions& options = {});

}  // namespace stplan::planner
