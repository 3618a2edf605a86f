// stplan stress-merge DIR... -o OUT: shard outputs of one stress run
// combined; OUT/summary.json equals a single run's apart from "_seconds"
// figures. Exit 0 when no plan collides and the checkers agree, 3 otherwise.
#include <iostream>
#include <memory>

#include "commands.h"
#include "stplan/stress/merge.h"

namespace stplan::cli {

Action addStressMergeCommand(CLI::App& app) {
  struct Args {
    std::vector<std::string> dirs;
    std::string output;
    bool no_png = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "stress-merge", "Combine the output folders of stress shards (--shard i/n) into one (exit 0 pass, 3 fail)");
  sub->add_option("DIR", args->dirs, "output folders of stplan stress")->required();
  sub->add_option("-o,--output", args->output, "merged output folder")->required();
  sub->add_flag("--no-png", args->no_png, "skip summary.png (no OSMesa rendering)");
  return [args] {
    const stress::RunOutcome out = stress::mergeRuns(args->dirs, args->output, !args->no_png);
    std::cout << stress::summaryText(out.info, out.summary) << "wrote " << args->output << "/ (merged "
              << args->dirs.size() << " folders)\n";
    return out.summary.passed() ? kExitOk : kExitInvalid;
  };
}

}  // namespace stplan::cli
