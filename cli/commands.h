// Subcommands of the stplan executable. Each adds itself to the app and
// returns (through the callback) the process exit status:
// 0 success, 1 bad input or usage, 2 no plan, 3 invalid plan or collision.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace stplan::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitNoPlan = 2;
inline constexpr int kExitInvalid = 3;

/// A subcommand's work; runs after parsing, its return value is the exit status.
using Action = std::function<int()>;

Action addCheckCommand(CLI::App& app);
Action addPlanCommand(CLI::App& app);
Action addValidateCommand(CLI::App& app);
Action addRunCommand(CLI::App& app);
Action addRenderCommand(CLI::App& app);
Action addFigure4Command(CLI::App& app);
Action addGenerateCommand(CLI::App& app);
Action addStressCommand(CLI::App& app);
Action addStressMergeCommand(CLI::App& app);

}  // namespace stplan::cli
