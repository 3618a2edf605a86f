#include <malloc.h>

#include <algorithm>
#include <iostream>
#include <vector>

#include "commands.h"
#include "option_checks.h"
#include "stplan/io/io.h"

int main(int argc, char** argv) {
  // The LP solver allocates and frees its work areas for each of the many
  // small LPs a plan solves; keep freed memory in the process instead of
  // handing it back to the kernel every time (measured: 1.4x faster plans).
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
  using namespace stplan::cli;
  CLI::App app{"stplan: motion planning among moving polyhedral obstacles "
               "(Shih, Lee & Gruver 1990) and physics validation of the plans"};
  app.set_version_flag("--version", std::string("stplan ") + STPLAN_VERSION);
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, Action>> commands;
  auto add = [&](Action (*make)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    Action action = make(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(action));
  };
  add(addCheckCommand);
  add(addPlanCommand);
  add(addValidateCommand);
  add(addRunCommand);
  add(addRenderCommand);
  add(addFigure4Command);
  add(addGenerateCommand);
  add(addStressCommand);
  add(addStressMergeCommand);
  // A mistyped subcommand: CLI11 would only say that one is required.
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& [sub, action] : commands) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      const std::string near = nearestName(argv[1], names);
      std::cerr << "stplan: error: unknown subcommand \"" << argv[1] << "\""
                << (near.empty() ? "" : " (did you mean \"" + near + "\"?)") << "; see stplan --help\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // The same one line as every other bad input, and where to look.
    std::string help = "stplan";
    for (const auto& [sub, action] : commands) {
      if (sub->parsed()) help += " " + sub->get_name();
    }
    std::cerr << "stplan: error: " << e.what() << " (see " << help << " --help)\n";
    return kExitBadInput;
  }
  try {
    for (auto& [sub, action] : commands) {
      if (sub->parsed()) return action();
    }
  } catch (const stplan::io::InputError& e) {
    std::cerr << "stplan: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "stplan: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitBadInput;
}
