// stplan generate --seed S --obstacles N ... -o FILE: a random field.
#include <iostream>
#include <memory>

#include "commands.h"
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
  CLI::App* sub = app.add_subcommand("generate", "Write a seeded random stplan-scenario/1 obstacle field");
  sub->add_option("--seed", f.seed, "random seed")->capture_default_str();
  sub->add_option("--obstacles", f.obstacles, "number of obstacles")
      ->capture_default_str()->check(CLI::Range(0, 10000));
  sub->add_option("--pieces", f.max_pieces, "motion pieces per obstacle, 1..P")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  sub->add_option("--shapes", args->shapes, "box, polygon or box,polygon")
      ->capture_default_str()->check(CLI::IsMember({"box", "polygon", "box,polygon", "polygon,box"}));
  sub->add_option("--speed-ratio", f.speed_ratio, "obstacle speed up to R times the robot's")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--size", args->size, "obstacle diameter range MIN MAX, m")->expected(2);
  sub->add_option("--workspace", f.workspace, "side of the square workspace, m")
      ->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--vmax", f.vmax, "robot speed limit, m/s")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--radius", f.radius, "robot radius, m")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--safety-margin", f.safety_margin, "planning clearance, m")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("-o,--output", args->output, "scenario file to write (default: print)");
  return [args] {
    fields::FieldOptions field = args->field;
    field.boxes = args->shapes.find("box") != std::string::npos;
    field.polygons = args->shapes.find("polygon") != std::string::npos;
    if (!args->size.empty()) {
      if (!(args->size[0] > 0.0 && args->size[1] >= args->size[0])) {
        throw io::InputError("--size: needs 0 < MIN <= MAX");
      }
      field.min_size = args->size[0];
      field.max_size = args->size[1];
    }
    const std::string text = io::scenarioToJson(fields::generateField(field));
    if (args->output.empty()) std::cout << text;
    else io::writeFileAtomic(args->output, text);
    return kExitOk;
  };
}

}  // namespace stplan::cli
