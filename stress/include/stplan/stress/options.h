// What a stress run covers: which random fields (seeds, obstacle counts,
// the generator's options), the limits of each pipeline stage, and which
// shard of the seeds this process takes. Scenario k of a run (k = 0 ..
// count-1) is the field of seed `seed + k` with `obstacles[k % size]`
// obstacles, whatever the shard or the number of threads, so a scenario is
// named by its seed alone and every run of the same options is the same.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "stplan/fields/generator.h"

namespace stplan::stress {

/// `index`/`count`: this process takes every scenario k with k % count == index.
struct Shard {
  int index = 0;
  int count = 1;
  friend bool operator==(const Shard&, const Shard&) = default;
};

struct StressOptions {
  std::uint64_t seed = 1;           ///< scenario k uses seed + k
  long count = 100;                 ///< scenarios in the whole (unsharded) run
  std::vector<int> obstacles{20};   ///< cycled: scenario k has obstacles[k % size()]
  /// The generator's options for every scenario; its seed and obstacle
  /// count are replaced per scenario.
  fields::FieldOptions field;
  double time_limit_s = 10.0;       ///< planning budget per scenario, wall-clock s
  long node_limit = 200000;         ///< planner cell expansions per scenario
  double dt = 1e-3;                 ///< Box2D replay step, s
  Shard shard;
};

/// The default generator options of a stress run: the field generator's,
/// with a 0.02 m safety margin. Box2D's polygons carry a 0.01 m skin, so a
/// plan that grazes an obstacle (margin 0) is a contact in the replay and a
/// pass in the exact checker; with a margin above the skin both must pass
/// (docs/replay.md, the band).
fields::FieldOptions defaultStressField();

/// "20", "5,10,20", "3..20" or "3-20" (a range expands to every count in
/// it; parts may mix: "3..5,10"). io::InputError naming `option` for
/// anything else, an empty list, or a count outside 0..10000.
std::vector<int> parseObstacleList(const std::string& text, const std::string& option = "--obstacles");
/// "i/n" with 0 <= i < n; io::InputError naming `option` otherwise.
Shard parseShard(const std::string& text, const std::string& option = "--shard");
/// The shard as "i/n".
std::string shardLabel(const Shard& shard);
/// Compact text of an obstacle list, the inverse of parseObstacleList for
/// what it produced: consecutive runs as "a..b", others joined by ",".
std::string obstacleListLabel(const std::vector<int>& obstacles);

/// Refuses options a run cannot use (io::InputError naming the option).
void validate(const StressOptions& options);

/// The name of the first option (as in summary.json's "options") in which
/// `a` and `b` differ, or "" when they describe the same run; the shard is
/// not compared.
std::string firstDifference(const StressOptions& a, const StressOptions& b);

/// The scenario indices of the run's shard, ascending.
std::vector<long> shardIndices(const StressOptions& options);
/// The generator options of scenario `index`.
fields::FieldOptions fieldFor(const StressOptions& options, long index);

/// The shortest text that reads back as the same double (commands must
/// regenerate a field bit for bit).
std::string formatNumber(double value);

/// `word` as one shell word: as it is when plain, else in single quotes.
std::string shellQuote(const std::string& word);

/// The stress command of the run (with --shard for one shard of several)
/// writing into `out_dir`, e.g. for its report.
std::string runCommand(const StressOptions& options, const std::string& out_dir);

/// Shell commands that reproduce scenario `index`: the whole pipeline as a
/// one-scenario stress run, and the scenario file alone.
std::string reproduceStressCommand(const StressOptions& options, long index, const std::string& out_dir);
std::string generateCommand(const StressOptions& options, long index, const std::string& scenario_file);

}  // namespace stplan::stress
