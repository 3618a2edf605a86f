// stplan generate --seed S --obstacles N ... -o FILE: a random field.
#include <iostream>
#include <memory>

#include "commands.h"
#include "option_checks.h"
#include "stplan/io/io.h"
#include "stplan/fields/generator.h"

namespace stplan::cli {

Action addGenerateCommand(CLI::App& app) {
  struct Args {
    fields::FieldOptions field;
    std::string shapes = "box";
    std::vector<double> size;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  fields::FieldOptions& f = args->field;
  // Above Box2D's 1 cm skin, as in stress: a generated field's plans pass
  // the replay as well as the exact check.
  f.safety_margin = 0.02;
  CLI::App* sub = app.add_subcommand("generate", "Write a seeded random stplan-scenario/1 obstacle field");
  sub->add_option("--seed", f.seed, "random seed")->capture_default_str()->check(unsignedInteger());
  sub->add_option("--obstacles", f.obstacles, "number of obstacles")
      ->capture_default_str()->check(integerIn(0, 10000));
  sub->add_option("--pieces", f.max_pieces, "motion pieces per obstacle, 1..P")
      ->capture_default_str()->check(integerIn(1, 1000));
  sub->add_option("--shapes", args->shapes, "box, polygon or box,polygon")
      ->capture_default_str()->check(oneOf({"box", "polygon", "box,polygon", "polygon,box"}));
  sub->add_option("--speed-ratio", f.speed_ratio, "obstacle speed up to R times the robot's")
      ->capture_default_str()->check(nonNegativeNumber());
  sub->add_option("--size", args->size, "obstacle diameter range MIN MAX, m")->expected(2)->check(positiveNumber());
  sub->add_option("--workspace", f.workspace, "side of the square workspace, m")
      ->capture_default_str()->check(positiveNumber());
  sub->add_option("--vmax", f.vmax, "robot speed limit, m/s")->capture_default_str()->check(positiveNumber());
  sub->add_option("--radius", f.radius, "robot radius, m")->capture_default_str()->check(nonNegativeNumber());
  sub->add_option("--safety-margin", f.safety_margin, "planning clearance, m (above Box2D's 0.01 m skin)")
      ->capture_default_str()->check(nonNegativeNumber());
  sub->add_option("-o,--output", args->output, "scenario file to write (default, or -: stdout)");
  return [args] {
    fields::FieldOptions field = args->field;
    field.boxes = args->shapes.find("box") != std::string::npos;
    field.polygons = args->shapes.find("polygon") != std::string::npos;
    if (!args->size.empty()) {
      if (!(args->size[0] > 0.0 && args->size[1] >= args->size[0])) {
        throw io::InputError("--size: must be MIN MAX with 0 < MIN <= MAX, not " + std::to_string(args->size[0]) +
                             " " + std::to_string(args->size[1]));
      }
      field.min_size = args->size[0];
      field.max_size = args->size[1];
    }
    const std::string text = io::scenarioToJson(fields::generateField(field));
    io::writeFileAtomic(args->output.empty() ? "-" : args->output, text);
    return kExitOk;
  };
}

}  // namespace stplan::cli
