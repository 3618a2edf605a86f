#include "search/budget.h"

namespace stplan::planner::internal {

const char* describe(StopReason why) {
  switch (why) {
    case StopReason::kNone: return "not stopped";
    case StopReason::kNodeLimit: return "node limit reached";
    case StopReason::kTimeLimit: return "time limit reached";
    case StopReason::kInterrupted: return "interrupted";
    case StopReason::kLpBudget: return "LP budget of the round spent";
  }
  return "unknown";
}

Budget::Clock::time_point Budget::after(Clock::time_point start, double seconds) {
  // Beyond a century the nanosecond count would overflow: no deadline then.
  if (!(seconds < 3e9)) return Clock::time_point::max();
  return start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

StopReason Budget::exceeded(long nodes) const {
  if (node_limit > 0 && nodes >= node_limit) return StopReason::kNodeLimit;
  if (timeUp()) return StopReason::kTimeLimit;
  if (interrupted()) return StopReason::kInterrupted;
  return StopReason::kNone;
}

}  // namespace stplan::planner::internal
