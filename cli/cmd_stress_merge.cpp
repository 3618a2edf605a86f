// stplan stress-merge DIR... -o OUT [--allow-partial]: shard outputs of one
// stress run combined; OUT/summary.json equals a single run's apart from
// "_seconds" figures. Exit 0 when no plan collides and the checkers agree,
// 3 otherwise, 1 for missing shards (without --allow-partial) or bad input.
#include <iostream>
#include <memory>

#include "commands.h"
#include "stplan/stress/merge.h"

namespace stplan::cli {

Action addStressMergeCommand(CLI::App& app) {
  struct Args {
    std::vector<std::string> dirs;
    std::string output;
    bool no_png = false, allow_partial = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "stress-merge", "Combine the complete output folders of stress shards (--shard i/n) into one (exit 0 pass, 3 fail, 1 missing shards)");
  sub->add_option("DIR", args->dirs, "output folders of stplan stress")->required();
  sub->add_option("-o,--output", args->output, "merged output folder")->required();
  sub->add_flag("--no-png", args->no_png, "skip summary.png (no OSMesa rendering)");
  sub->add_flag("--allow-partial", args->allow_partial, "merge what is there when shards are missing");
  return [args] {
    stress::MergeOptions options;
    options.render_png = !args->no_png;
    options.allow_partial = args->allow_partial;
    const stress::RunOutcome out = stress::mergeRuns(args->dirs, args->output, options);
    std::cout << stress::summaryText(out.info, out.summary) << "wrote " << args->output << "/ (merged "
              << args->dirs.size() << " folders)\n";
    return out.summary.passed() ? kExitOk : kExitInvalid;
  };
}

}  // namespace stplan::cli
