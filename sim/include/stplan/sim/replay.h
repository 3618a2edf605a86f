// The Box2D replay: a planned trajectory is played back in a zero-gravity
// Box2D 2.4 world, independently of the planner's own geometry, and every
// contact between the robot's sensor circle and an obstacle is reported.
// See docs/replay.md for the guarantee and the band in which
// its verdict may differ from planner::checkTrajectory.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"

namespace stplan::sim {

/// Box2D's polygon skin (b2_polygonRadius): every polygon fixture is this
/// much fatter than the scenario's obstacle, m.
inline constexpr double kPolygonSkin = 0.01;
/// Radius of the sensor circle of a point robot (robot.radius == 0), m.
/// Small against the skin, but a real circle: a zero radius would make the
/// sensor's AABB and the contact test degenerate.
inline constexpr double kPointRobotSensorRadius = 1e-4;
/// Extra distance beyond which an obstacle that moves for ever is out of
/// reach of the goal (see ReplayReport::t_end), m.
inline constexpr double kReachMargin = 0.1;

struct ReplayOptions {
  /// Largest step, s (> 0). Steps are shortened so that every waypoint time
  /// and every obstacle motion switch is a step time.
  double dt = 1e-3;
  /// Replays needing more steps are refused (std::invalid_argument).
  long max_steps = 50'000'000;
  /// Per-step swept test that finds contacts the sensor cannot see because
  /// they begin and end between two steps. Off only to measure what the
  /// sensor alone would miss.
  bool sweep = true;
  /// Take an obstacle out of the Box2D world (b2Body::SetEnabled) while the
  /// distance bound proves it cannot touch the sensor, and put it back, at
  /// its exact pose, before it could. The contact events are the same as
  /// with every obstacle in the world at every step; off for tests of that.
  bool cull = true;
  /// Polled every few hundred steps; returning true ends the replay early
  /// with ReplayReport::stopped (e.g. a Ctrl-C in the CLI).
  std::function<bool()> should_stop;
};

enum class ContactSource {
  kSensor,  ///< Box2D's BeginContact/EndContact at a step
  kSweep,   ///< the swept test, between two steps
};

const char* toString(ContactSource source);

/// A contact beginning or ending.
struct ContactEvent {
  double t = 0.0;               ///< s
  int obstacle = 0;             ///< index into Scenario::obstacles
  std::string id;               ///< the obstacle's id
  planner::VecX position;       ///< robot position at t, m
  bool begin = true;            ///< BeginContact (true) or EndContact
  ContactSource source = ContactSource::kSensor;
};

/// The clearance band: where the exact checker's minimum clearance lies
/// inside [lower, upper] the two verdicts may differ; outside it they agree.
struct ClearanceBand {
  double lower = 0.0;  ///< m; below: both report a collision
  double upper = 0.0;  ///< m; above: both report none
  /// The replay reports a contact exactly when the clearance falls below
  /// `threshold`, up to `slack` (float rounding in Box2D), m.
  double threshold = 0.0;
  double slack = 0.0;
};

struct ReplayReport {
  bool valid = false;           ///< collision free and all kinematic checks passed
  bool collision_free = false;  ///< no contact at all, resting at the goal included
  std::vector<ContactEvent> contacts;  ///< begin events, time order
  std::vector<ContactEvent> events;    ///< begin and end events, time order
  /// Smallest gap between the robot's disc (robot.radius) and an obstacle
  /// of the scenario (without skin) over the step times, m; negative when
  /// overlapping; kForever without obstacles.
  double min_clearance = planner::kForever;
  double min_clearance_t = 0.0;  ///< s
  bool speed_ok = false;
  bool time_ok = false;          ///< t non-decreasing, within the horizon
  bool workspace_ok = false;
  bool starts_at_start = false;
  bool reaches_goal = false;
  bool objective_ok = false;     ///< fixed_time: arrives at objective.final_time
  bool safe_at_goal = false;     ///< no contact while resting at the goal
  std::vector<std::string> problems;  ///< one line per failed check or contact
  double dt = 0.0;               ///< the step option, s
  long steps = 0;                ///< Box2D world steps taken
  double t_begin = 0.0;          ///< first step time, s
  double arrival_t = 0.0;        ///< last waypoint time, s
  /// Last step time, s: the latest of the arrival, the end of every
  /// obstacle's last finite motion piece, and, for each obstacle moving for
  /// ever, the time its bounding disc has passed its closest approach to the
  /// goal and is kReachMargin farther than the sensor circle plus the skin.
  double t_end = 0.0;
  double sensor_radius = 0.0;    ///< m
  ClearanceBand band;
  long obstacle_steps = 0;       ///< obstacle poses Box2D held over all steps (culled ones excluded)
  long distance_queries = 0;     ///< b2Distance calls
  long sweeps = 0;               ///< step intervals given the swept test
  long sweep_contacts = 0;       ///< contacts only the swept test saw
  /// options.should_stop ended the replay before t_end: not a verdict, and
  /// never valid.
  bool stopped = false;
};

/// Exact-to-rounding poses at one step, for observers (tests).
struct StepView {
  double t = 0.0;                        ///< s
  planner::VecX robot;                   ///< robot position, m
  std::vector<planner::VecX> offsets;    ///< obstacle translations set this step (double), m
  std::vector<planner::VecX> box2d_offsets;  ///< the same read back from the Box2D bodies, m
  std::vector<bool> in_world;  ///< false: culled this step (its box2d_offset is stale)
};

/// Replays `trajectory` of the 2D `scenario`. Throws std::invalid_argument
/// for a 3D scenario, an empty trajectory, a bad dt, more than
/// options.max_steps steps, or positions beyond kMaxReplayReach. `on_step`, when set, sees every step.
ReplayReport replayTrajectory(const planner::Scenario& scenario,
                              const planner::Trajectory& trajectory,
                              const ReplayOptions& options = {},
                              const std::function<void(const StepView&)>& on_step = {});

/// Box2D stores positions as floats about the workspace centre; within this
/// distance of it the float slack of ClearanceBand (2 um + 16 * 2^-24 *
/// extent) stays below the 1 cm skin. Farther positions are refused, m.
inline constexpr double kMaxReplayReach = 1e4;

/// Throws std::invalid_argument, naming the field, when a position of the
/// scenario (the workspace, every obstacle at every motion switch) or of the
/// trajectory lies farther than kMaxReplayReach from the workspace centre.
void requireReplayable(const planner::Scenario& scenario, const planner::Trajectory& trajectory = {});
/// The same for the farthest any body gets over a whole replay, m.
void requireReplayReach(double extent);

/// The band of ReplayReport::band for a scenario and a replay whose Box2D
/// coordinates stay within `extent` m of the world origin.
ClearanceBand clearanceBand(double robot_radius, double extent);

}  // namespace stplan::sim
