// One scenario's outcome in a stress run: what the planner found, what the
// exact checker and the Box2D replay said about the plan, and the times.
// It is one line of results.jsonl; wall-clock figures are only under keys
// ending in "_seconds", so two runs of the same options give the same lines
// once those are removed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "stplan/planner/trajectory.h"

namespace stplan::stress {

/// A checker's verdict on a plan.
enum class Verdict {
  kNotRun,     ///< no plan to check (infeasible, failed) or 3D (no replay)
  kValid,      ///< collision-free and every kinematic check passed
  kCollision,  ///< the robot touches an obstacle
  kInvalid,    ///< collision-free, but speed, time, workspace or endpoints fail
  kError,      ///< the checker could not run (e.g. too many replay steps)
};

const char* toString(Verdict verdict);
/// io::InputError naming `where` for an unknown name.
Verdict parseVerdict(const std::string& name, const std::string& where);

/// Why a scenario is listed under failures/ (kNone: it is not).
enum class FailureKind {
  kNone,
  kCollision,     ///< either checker reports a contact
  kDisagreement,  ///< the exact checker and the replay reach different verdicts
  kInvalid,       ///< a kinematic check failed (both agree)
  kError,         ///< a checker could not run
  kNoPlan,        ///< the planner hit a limit (time or nodes); not a safety failure
};

const char* toString(FailureKind kind);

struct ScenarioResult {
  long index = 0;               ///< k in 0 .. count-1
  std::uint64_t seed = 0;       ///< the field's seed (options.seed + k)
  int obstacles = 0;            ///< obstacles asked of the generator
  planner::PlanStatus status = planner::PlanStatus::kFailed;
  std::string reason;           ///< the planner's reason when not solved
  std::optional<double> arrival_time;  ///< s, solved only
  std::optional<double> lower_bound;   ///< s, the search's root bound (min_time)
  std::optional<double> gap;           ///< (arrival - lower_bound) / arrival
  double nodes_expanded = 0;
  double lps_solved = 0;
  Verdict exact = Verdict::kNotRun;
  Verdict replay = Verdict::kNotRun;
  std::optional<double> exact_min_clearance;   ///< m, exact checker
  std::optional<double> replay_min_clearance;  ///< m, Box2D replay (sampled)
  /// The exact clearance lies in the replay's band where docs/replay.md allows the
  /// verdicts to differ; still counted as a disagreement when they do.
  bool in_band = false;
  long replay_steps = 0;
  std::string problem;          ///< the first problem or contact reported, if any
  double plan_seconds = 0;      ///< wall-clock
  double check_seconds = 0;     ///< wall-clock
  double replay_seconds = 0;    ///< wall-clock

  bool solved() const { return status == planner::PlanStatus::kSolved; }
  /// The checkers disagree (both ran and their verdicts differ).
  bool disagree() const;
  FailureKind failure() const;
  /// A failure that makes the run fail (exit 3): everything but kNoPlan.
  bool fatal() const;
};

/// Where a listed scenario's files go, relative to the output folder:
/// "failures/seed-<seed>" (seeds are unique within a run and across its shards).
std::string failureFolder(const ScenarioResult& result);

/// One line of results.jsonl (no newline), keys in a fixed order.
std::string resultToJsonLine(const ScenarioResult& result);
/// The inverse; io::InputError naming `where` (e.g. "a/results.jsonl:12").
ScenarioResult parseResultLine(const std::string& line, const std::string& where);

}  // namespace stplan::stress
