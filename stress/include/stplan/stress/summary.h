// summary.json of a stress run: counts, rates and percentiles over the
// finished scenarios, computed from their results alone (so a merge of
// shard outputs recomputes exactly what a single run writes). Wall-clock
// figures are only under keys ending in "_seconds".
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "stplan/stress/options.h"
#include "stplan/stress/result.h"

namespace stplan::stress {

/// Order statistics of a sample (nearest rank: the value at rank
/// ceil(q * n)); all 0 for an empty sample.
struct Percentiles {
  long count = 0;
  double min = 0, p50 = 0, p90 = 0, p95 = 0, p99 = 0, max = 0;
  double mean = 0;  ///< summed in scenario order, so it is the same for every merge
};

/// `values` need not be sorted.
Percentiles percentiles(std::vector<double> values);

/// Counts of a sample in equal bins, for summary.png's histograms.
struct Histogram {
  double lo = 0, bin_width = 1;
  std::vector<long> counts;
  long above = 0;  ///< values beyond the last bin (a long tail cut off)
};

/// `bins` equal bins from min to max of `values` (one bin when they are
/// equal); with `cap`, from min to cap, the rest counted in `above`.
Histogram histogram(const std::vector<double>& values, int bins,
                    double cap = std::numeric_limits<double>::infinity());

/// The figures of the scenarios with one obstacle count.
struct ObstacleGroup {
  int obstacles = 0;
  long count = 0, solved = 0, infeasible = 0, failed = 0, fatal = 0;
  double success_rate = 0;    ///< solved / count
  Percentiles plan_seconds;   ///< wall-clock
};

struct Summary {
  long done = 0;  ///< scenarios finished (and in results.jsonl)
  long solved = 0, infeasible = 0, failed = 0;
  double success_rate = 0;        ///< solved / done
  long collisions = 0;            ///< plans either checker found touching an obstacle
  long exact_collisions = 0;
  long replay_collisions = 0;
  long disagreements = 0;         ///< exact and replay verdicts differ
  long disagreements_in_band = 0; ///< ... with the clearance in the band where docs/replay.md allows it
  long invalid = 0;               ///< a kinematic check failed
  long errors = 0;                ///< a checker could not run
  long fatal = 0;                 ///< scenarios that fail the run (all but no_plan failures)
  long listed = 0;                ///< scenarios saved under failures/ (fatal + planner limits)
  Percentiles gap;                ///< optimality gap of solved min-time plans
  Percentiles exact_min_clearance;   ///< m, solved plans
  Percentiles replay_min_clearance;  ///< m
  Percentiles nodes_expanded;
  Percentiles plan_seconds;       ///< wall-clock, every finished scenario
  Percentiles scenario_seconds;   ///< wall-clock, plan + check + replay
  std::vector<ObstacleGroup> by_obstacles;  ///< ascending obstacle count
  // summary.png's histograms (not in summary.json): the picture needs the
  // summary alone, whatever the number of results.
  Histogram gap_histogram;        ///< optimality gap (fraction, < 0 as 0), 20 bins
  Histogram clearance_histogram;  ///< exact min clearance, m, 24 bins up to the 90th percentile or further

  /// No plan collides and the checkers agree (exit 0).
  bool passed() const { return fatal == 0; }
};

/// The summary of results added one at a time, in scenario order: means
/// are summed in that order, so a merge of shards gives a single run's bits.
/// Percentiles are exact: it keeps seven doubles per result (56 bytes), not
/// the results.
class SummaryBuilder {
 public:
  /// `clearance_reach_m`: the clearance histogram reaches at least this far
  /// (summary.png marks the safety margin and Box2D's skin in it).
  explicit SummaryBuilder(double clearance_reach_m = 0);
  void add(const ScenarioResult& result);
  Summary finish();

 private:
  struct Group {
    ObstacleGroup figures;
    std::vector<double> plan_seconds;
  };
  double clearance_reach_m_;
  Summary s_;
  std::vector<double> gap_, exact_clearance_, replay_clearance_, nodes_, plan_s_, scenario_s_;
  std::map<int, Group> groups_;
};

/// SummaryBuilder over `results` in any order.
Summary summarize(const std::vector<ScenarioResult>& results, double clearance_reach_m = 0);

/// What the run was, beside its results.
struct RunInfo {
  StressOptions options;
  /// "i/n" for one shard, "0/1" for a whole run (or a complete merge),
  /// "0,2/4" for a merge of some shards.
  std::string shard = "0/1";
  long expected = 0;         ///< scenarios this run (or merge) covers
  bool interrupted = false;  ///< stopped by a signal before it finished
  double wall_seconds = 0;   ///< wall-clock of the whole run
};

/// A few lines for the terminal: counts, verdict figures, time percentiles.
std::string summaryText(const RunInfo& info, const Summary& summary);

/// The summary.json text (ends with a newline).
std::string summaryToJson(const RunInfo& info, const Summary& summary);
/// The options, shard, expected count and interruption of a summary.json
/// (for stress-merge); io::InputError naming `where` and the field.
RunInfo parseRunInfo(const std::string& json_text, const std::string& where);

}  // namespace stplan::stress
