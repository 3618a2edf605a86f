#include "stop_signals.h"

#include <iostream>

namespace stplan::cli {
namespace {

// Written by the signal handler, which may only touch lock-free atomics
// (or a volatile sig_atomic_t, which other threads could not read safely).
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void onStopSignal(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
}

}  // namespace

StopSignals::StopSignals() {
  g_stop = false;
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  // SA_RESTART: the stop is polled, so an interrupted write (a file, the
  // pipe to ffmpeg) must resume instead of failing with EINTR.
  sa.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

bool stopRequested() { return g_stop.load(std::memory_order_relaxed); }

int stopSignal() { return g_signal.load(); }

const std::atomic<bool>* stopFlag() { return &g_stop; }

int reportStop(const std::string& command, const std::string& what) {
  const int sig = stopSignal();
  std::cerr << "stplan " << command << ": stopped by signal " << sig << "; " << what << "\n";
  return 128 + sig;
}

}  // namespace stplan::cli
