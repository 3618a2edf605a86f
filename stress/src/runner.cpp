#include "stplan/stress/runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "failure_files.h"
#include "stplan/io/io.h"
#include "stplan/render/png.h"
#include "stplan/render/renderer.h"
#include "stplan/stress/completion.h"
#include "stplan/stress/pipeline.h"
#include "stplan/stress/report.h"

namespace stplan::stress {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

enum class SlotState { kPending, kDone, kInterrupted };

/// What the workers hand to the writer, one slot per scenario of the shard.
struct Board {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<SlotState> state;
  std::vector<ScenarioResult> results;
  int workers_running = 0;
  std::exception_ptr error;  // first unexpected exception of a worker
};

}  // namespace

void prepareOutputDir(const std::string& dir) {
  const fs::path d(dir);
  std::error_code ec;
  if (fs::exists(d, ec) && !fs::is_directory(d, ec)) {
    throw io::InputError("-o: " + dir + " exists and is not a folder");
  }
  // The marker goes first: from here on the folder reads as unfinished.
  fs::remove(d / kCompletionFile, ec);
  if (ec) throw io::InputError("-o: cannot remove " + (d / kCompletionFile).string() + ": " + ec.message());
  for (const char* name : {"results.jsonl", "summary.json", "summary.png", "report.html"}) fs::remove(d / name, ec);
  // Only the previous run's failures/ goes; a stale case would read as a new finding.
  fs::remove_all(d / "failures", ec);
  fs::create_directories(d / "failures", ec);
  if (ec) throw io::InputError("-o: cannot create " + (d / "failures").string() + ": " + ec.message());
}

void writeRunOutputs(const std::string& dir, const RunInfo& info, const Summary& summary,
                     const std::vector<ScenarioResult>& failure_rows, bool render_png) {
  const fs::path d(dir);
  io::writeFileAtomic((d / "summary.json").string(), summaryToJson(info, summary));
  bool png = false;
  if (render_png) {
    // The summary is the result; a machine without a working OSMesa still
    // gets it, and a report without the picture.
    try {
      render::Renderer renderer;
      render::writePng((d / "summary.png").string(), summaryImage(renderer, info, summary));
      png = true;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "stplan stress: warning: summary.png not written: %s\n", e.what());
    }
  }
  io::writeFileAtomic((d / "report.html").string(), reportHtml(info, summary, failure_rows, png, dir));
}

RunOutcome runStress(const StressOptions& options, const std::string& out_dir, const RunnerOptions& runner) {
  validate(options);
  const auto t0 = Clock::now();
  const std::vector<long> indices = shardIndices(options);
  prepareOutputDir(out_dir);
  const fs::path results_path = fs::path(out_dir) / "results.jsonl";
  std::ofstream lines(results_path, std::ios::trunc);
  if (!lines) throw io::InputError("-o: cannot write " + results_path.string());

  // A worker's unexpected exception stops the others too; it is rethrown below.
  std::atomic<bool> worker_failed{false};
  auto stopRequested = [&runner, &worker_failed] {
    return worker_failed.load(std::memory_order_relaxed) || (runner.stop && runner.stop->load(std::memory_order_relaxed));
  };
  const std::size_t n = indices.size();
  Board board;
  board.state.assign(n, SlotState::kPending);
  board.results.resize(n);
  std::atomic<std::size_t> next{0};

  auto work = [&] {
    try {
      for (std::size_t i; (i = next.fetch_add(1)) < n && !stopRequested();) {
        ScenarioOutcome o = runScenario(options, indices[i], stopRequested);
        if (!o.interrupted && o.result.failure() != FailureKind::kNone) {
          internal::writeFailureFiles(out_dir, options, o);
        }
        std::lock_guard lock(board.mutex);
        board.state[i] = o.interrupted ? SlotState::kInterrupted : SlotState::kDone;
        board.results[i] = std::move(o.result);
        board.changed.notify_all();
      }
    } catch (...) {
      std::lock_guard lock(board.mutex);
      if (!board.error) board.error = std::current_exception();
      worker_failed = true;
    }
    std::lock_guard lock(board.mutex);
    --board.workers_running;
    board.changed.notify_all();
  };

  unsigned hw = std::thread::hardware_concurrency();
  std::size_t jobs = runner.jobs > 0 ? static_cast<std::size_t>(runner.jobs) : std::max(1u, hw);
  jobs = std::max<std::size_t>(1, std::min(jobs, n));
  board.workers_running = static_cast<int>(jobs);
  std::vector<std::thread> threads;
  for (std::size_t j = 0; j < jobs; ++j) threads.emplace_back(work);

  // The writer: lines go out in scenario order, each as soon as it and all
  // before it are finished, so results.jsonl is the same for any --jobs and
  // a reader (or an interruption) always sees a clean prefix.
  SummaryBuilder summary(clearanceReach(options));
  FailureRows failure_rows;
  long done = 0, fatal = 0;
  std::size_t written = 0;
  bool workers_done = false;
  while (!workers_done) {
    std::vector<ScenarioResult> ready;
    {
      std::unique_lock lock(board.mutex);
      board.changed.wait_for(lock, std::chrono::milliseconds(100), [&] {
        return board.workers_running == 0 || (written < n && board.state[written] != SlotState::kPending);
      });
      workers_done = board.workers_running == 0;
      // Once the workers are gone (finished, stopped or failed), every
      // finished scenario goes out; stopped ones leave gaps in the order.
      for (; written < n && (workers_done || board.state[written] != SlotState::kPending); ++written) {
        if (board.state[written] == SlotState::kDone) ready.push_back(std::move(board.results[written]));
      }
    }
    for (ScenarioResult& r : ready) {
      lines << resultToJsonLine(r) << '\n';
      lines.flush();
      ++done;
      fatal += r.fatal();
      summary.add(r);
      failure_rows.add(r);
    }
    if (runner.progress) runner.progress(done, static_cast<long>(n), fatal, workers_done);
  }
  for (std::thread& t : threads) t.join();
  if (board.error) std::rethrow_exception(board.error);
  if (!lines) throw io::InputError("-o: writing " + results_path.string() + " failed");
  lines.close();

  RunOutcome out;
  out.info.options = options;
  out.info.shard = shardLabel(options.shard);
  out.info.expected = static_cast<long>(n);
  out.info.interrupted = done < static_cast<long>(n);
  out.summary = summary.finish();
  out.info.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  writeRunOutputs(out_dir, out.info, out.summary, failure_rows.rows(), runner.render_png);
  // An interrupted shard is not complete: a merge must not take it for one.
  if (!out.info.interrupted) markComplete(out_dir, out.info.shard, done);
  return out;
}

}  // namespace stplan::stress
