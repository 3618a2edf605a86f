// SIGINT / SIGTERM as an orderly stop for the long commands (figure4, run,
// render, stress): the handler only sets a flag, which the work loops poll
// between units of work, so every file written is complete.
#pragma once

#include <signal.h>

#include <atomic>
#include <string>

namespace stplan::cli {

/// Installs the stop handler for SIGINT and SIGTERM while alive and clears
/// any earlier stop. SA_RESETHAND: a second Ctrl-C falls back to the default
/// action and ends the process at once, for when the orderly stop is not
/// wanted.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

/// True once SIGINT or SIGTERM arrived (stays set after StopSignals ends).
bool stopRequested();
/// The signal that requested the stop, 0 for none.
int stopSignal();
/// The flag itself, for libraries that poll an atomic (stress::RunnerOptions).
const std::atomic<bool>* stopFlag();

/// Prints "stplan <command>: stopped by signal N; <what>" to stderr and
/// returns the shell's exit status for it, 128 + N.
int reportStop(const std::string& command, const std::string& what);

}  // namespace stplan::cli
