// Ctrl-C during long C++ work that runs without the GIL: the work polls
// should_stop(), which every few milliseconds takes the GIL for a moment and
// lets Python run its signal handlers (only the main thread does). When one
// raised (KeyboardInterrupt), the work is told to stop, and rethrow() raises
// the exception once the work has returned and the GIL is held again.
#pragma once

#include <chrono>
#include <functional>

namespace stplan::python {

class Interrupt {
 public:
  /// The poll for PlannerOptions::should_stop and the like; cheap between checks.
  bool shouldStop();
  /// A std::function calling shouldStop() on this object (which must outlive it).
  std::function<bool()> poller();
  /// Call with the GIL held after the work: raises the pending exception, if any.
  void rethrow() const;

 private:
  std::chrono::steady_clock::time_point next_check_{};
  bool raised_ = false;
};

}  // namespace stplan::python
