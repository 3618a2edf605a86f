// stplan stress --count C --obstacles N... --seed S [--jobs J] [--shard i/n]
// -o DIR: random fields through plan, exact check and Box2D replay on every
// core; results.jsonl, summary.json, failures/, summary.png, report.html.
// Exit 0 when no plan collides and the checkers agree, 3 otherwise; on
// SIGINT/SIGTERM the finished part is kept and summarised (exit 130/143).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "option_checks.h"
#include "stop_signals.h"
#include "stplan/io/io.h"
#include "stplan/stress/options.h"
#include "stplan/stress/progress.h"
#include "stplan/stress/runner.h"

namespace stplan::cli {

Action addStressCommand(CLI::App& app) {
  struct Args {
    stress::StressOptions options;
    std::string obstacles = "20", shard = "0/1", shapes = "box", output = "out/stress";
    std::vector<double> size;
    int jobs = 0;
    bool no_png = false;
  };
  auto args = std::make_shared<Args>();
  args->options.field = stress::defaultStressField();
  stress::StressOptions& o = args->options;
  fields::FieldOptions& f = o.field;
  CLI::App* sub = app.add_subcommand(
      "stress", "Plan, check exactly and replay in Box2D many random fields; summary, report and failures "
                "(exit 0 none collides and the checkers agree, 3 otherwise)");
  sub->add_option("--count", o.count, "scenarios in the whole run (every shard)")
      ->capture_default_str()
      ->check(integerIn(1, 100000000));
  sub->add_option("--seed", o.seed, "seed of scenario 0; scenario k uses seed + k")
      ->capture_default_str()
      ->check(unsignedInteger());
  sub->add_option("--obstacles", args->obstacles, "obstacle count, list or range cycled per seed: 20, 5,10,20, 3..20")
      ->capture_default_str();
  sub->add_option("--jobs,-j", args->jobs, "worker threads (0: every core)")
      ->capture_default_str()
      ->check(integerIn(0, 4096));
  sub->add_option("--shard", args->shard, "take every n-th scenario, from the i-th: i/n (i = 0..n-1)")
      ->capture_default_str();
  sub->add_option("--pieces", f.max_pieces, "motion pieces per obstacle, 1..P")
      ->capture_default_str()
      ->check(integerIn(1, 1000));
  sub->add_option("--shapes", args->shapes, "box, polygon or box,polygon")
      ->capture_default_str()
      ->check(oneOf({"box", "polygon", "box,polygon", "polygon,box"}));
  sub->add_option("--speed-ratio", f.speed_ratio, "obstacle speed up to R times the robot's")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  sub->add_option("--size", args->size, "obstacle diameter range MIN MAX, m")->expected(2)->check(positiveNumber());
  sub->add_option("--workspace", f.workspace, "side of the square workspace, m")
      ->capture_default_str()
      ->check(positiveNumber());
  sub->add_option("--vmax", f.vmax, "robot speed limit, m/s")->capture_default_str()->check(positiveNumber());
  sub->add_option("--radius", f.radius, "robot radius, m")->capture_default_str()->check(nonNegativeNumber());
  sub->add_option("--safety-margin", f.safety_margin, "planning clearance, m (above Box2D's 0.01 m skin)")
      ->capture_default_str()->check(nonNegativeNumber());
  sub->add_option("--time-limit", o.time_limit_s, "planning budget per scenario, s")
      ->capture_default_str()
      ->check(positiveNumber());
  sub->add_option("--node-limit", o.node_limit, "planner cell expansions per scenario")
      ->capture_default_str()
      ->check(integerIn(1, INT64_MAX));
  sub->add_option("--dt", o.dt, "largest Box2D replay step, s")->capture_default_str()->check(positiveNumber());
  sub->add_flag("--no-png", args->no_png, "skip summary.png (no OSMesa rendering)");
  sub->add_option("-o,--output", args->output, "output folder")->capture_default_str();
  return [args] {
    stress::StressOptions options = args->options;
    options.obstacles = stress::parseObstacleList(args->obstacles);
    options.shard = stress::parseShard(args->shard);
    if (args->shapes != "box" && args->shapes != "polygon" && args->shapes != "box,polygon" &&
        args->shapes != "polygon,box") {
      throw io::InputError("--shapes: expected box, polygon or box,polygon (got \"" + args->shapes + "\")");
    }
    options.field.boxes = args->shapes.find("box") != std::string::npos;
    options.field.polygons = args->shapes.find("polygon") != std::string::npos;
    if (!args->size.empty()) {
      options.field.min_size = args->size[0];
      options.field.max_size = args->size[1];
    }
    if (args->jobs < 0) throw io::InputError("--jobs: must be >= 0 (0: every core)");
    if (args->output.empty()) throw io::InputError("-o: needs an output folder");
    stress::validate(options);

    stress::Progress progress(stderr, ::isatty(::fileno(stderr)) == 1);
    stress::RunnerOptions runner;
    runner.jobs = args->jobs;
    runner.render_png = !args->no_png;
    runner.stop = stopFlag();
    runner.progress = [&progress](long done, long total, long fatal, bool last) {
      if (last) progress.finish(done, total, fatal);
      else progress.update(done, total, fatal);
    };
    stress::RunOutcome out;
    {
      StopSignals signals;
      out = stress::runStress(options, args->output, runner);
    }
    std::cout << stress::summaryText(out.info, out.summary) << "wrote " << args->output
              << "/ (results.jsonl, summary.json, report.html; " << out.summary.listed << " listed under failures/)\n";
    if (stopRequested()) return reportStop("stress", "the summary covers the finished scenarios");
    return out.summary.passed() ? kExitOk : kExitInvalid;
  };
}

}  // namespace stplan::cli
