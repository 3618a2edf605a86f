#include "interrupt.h"

#include <pybind11/pybind11.h>

namespace stplan::python {

namespace {
constexpr std::chrono::milliseconds kCheckInterval{20};
}

bool Interrupt::shouldStop() {
  if (raised_) return true;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_check_) return false;
  next_check_ = now + kCheckInterval;
  pybind11::gil_scoped_acquire gil;
  // -1: a handler raised; its exception stays set on this thread for rethrow().
  if (PyErr_CheckSignals() != 0) raised_ = true;
  return raised_;
}

std::function<bool()> Interrupt::poller() {
  return [this] { return shouldStop(); };
}

void Interrupt::rethrow() const {
  if (raised_) throw pybind11::error_already_set();
}

}  // namespace stplan::python
