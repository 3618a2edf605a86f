// What may stop a search before it ends by itself: the wall clock, a count of
// node expansions and the caller. One object for the cell search, the
// lattice, the reachable-set bound and the exact MILP.
#pragma once

#include <chrono>
#include <functional>

namespace stplan::planner::internal {

/// Why a search stopped without a result of its own.
enum class StopReason {
  kNone,
  kNodeLimit,    ///< Budget::node_limit expansions
  kTimeLimit,    ///< Budget::deadline passed
  kInterrupted,  ///< Budget::should_stop said so
  kLpBudget,     ///< a round's LPs before a first plan (the next round gets more)
};

/// Plan::reason for a plan that `why` stopped, e.g. "time limit reached".
const char* describe(StopReason why);

struct Budget {
  using Clock = std::chrono::steady_clock;
  Clock::time_point deadline = Clock::time_point::max();
  long node_limit = 0;               ///< expansions; 0: no limit
  std::function<bool()> should_stop;  ///< polled; true stops with kInterrupted

  /// The deadline `seconds` from `start`.
  static Clock::time_point after(Clock::time_point start, double seconds);

  /// Why a search that has expanded `nodes` must stop now; kNone to go on.
  /// The node limit first (it is the same on every machine), then the clock.
  StopReason exceeded(long nodes) const;
  bool timeUp() const { return Clock::now() > deadline; }
  bool interrupted() const { return should_stop && should_stop(); }
};

}  // namespace stplan::planner::internal
