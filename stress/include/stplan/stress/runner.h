// A stress run: the scenarios of one shard on a pool of threads, results
// written in scenario order as they finish, failures saved, summary and
// report written at the end, or as soon as a stop is requested.
//
// Output folder:
//   results.jsonl   one line per finished scenario (result.h), in index order, flushed per line
//   summary.json    summary.h
//   summary.png     charts (report.h)
//   report.html     the charts, tables and the failure list, readable offline
//   failures/seed-<seed>/  scenario.json, plan.json, check.json, replay.json, command.sh
//   complete.json   written last, when every scenario of the shard finished (completion.h)
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "stplan/stress/options.h"
#include "stplan/stress/result.h"
#include "stplan/stress/summary.h"

namespace stplan::stress {

struct RunnerOptions {
  int jobs = 0;  ///< worker threads; 0: every core (std::thread::hardware_concurrency)
  /// Set (e.g. by a signal handler) to stop: no scenario is started after
  /// it, planning in progress ends, finished scenarios are written and the
  /// summary covers them. May be null.
  const std::atomic<bool>* stop = nullptr;
  /// Called on the calling thread at least every 100 ms and after every
  /// written line: scenarios written so far, of how many, how many of them
  /// fail the run, and whether this is the last call (every worker has
  /// stopped; the summary and report are written next).
  std::function<void(long done, long total, long fatal, bool last)> progress;
  /// Render summary.png (OSMesa); off, report.html goes without the picture.
  bool render_png = true;
};

struct RunOutcome {
  RunInfo info;
  Summary summary;
};

/// Runs the shard of `options` into `out_dir` (created; earlier outputs of a
/// run there are removed first, other files are left alone). Results are
/// identical for any number of jobs, apart from "_seconds" figures.
/// io::InputError for bad options or an output folder that cannot be used.
RunOutcome runStress(const StressOptions& options, const std::string& out_dir, const RunnerOptions& runner = {});

/// Removes a previous run's outputs from `dir` (the files above, the
/// completion marker first) and creates `dir` and `dir`/failures.
void prepareOutputDir(const std::string& dir);
/// Writes summary.json, then summary.png (when `render_png`) and report.html
/// with `failure_rows` (FailureRows) in its table.
void writeRunOutputs(const std::string& dir, const RunInfo& info, const Summary& summary,
                     const std::vector<ScenarioResult>& failure_rows, bool render_png = true);

}  // namespace stplan::stress
