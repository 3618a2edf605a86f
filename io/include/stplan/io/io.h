// Reading and writing the stplan JSON files (docs/formats.md):
// stplan-scenario/1, stplan-plan/1 and stplan-validation/1.
#pragma once

#include <stdexcept>
#include <string>

#include "stplan/planner/checker.h"
#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"

namespace stplan::io {

/// Bad user input. what() is one line: "<json path>: <problem>", e.g.
/// "obstacles[2].motion[1].duration: must be > 0".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Limits on what the readers accept (bigger inputs are refused, not loaded).
/// Memory is bounded by the file size and the number of JSON values, both
/// checked before parsing; obstacles, motion pieces and trajectory rows have
/// no count of their own, so any file within these bounds loads.
struct Limits {
  static constexpr std::size_t kMaxFileBytes = 64u << 20;
  static constexpr int kMaxDepth = 32;                ///< JSON nesting
  static constexpr std::size_t kMaxValues = 6000000;  ///< JSON values in one file
  /// Per polygon or polytope: the convex hull and the planner's face choices
  /// grow with it (a shape is convex, so more vertices only round it off).
  static constexpr std::size_t kMaxVertices = 256;
};

planner::Scenario parseScenario(const std::string& json_text);
planner::Scenario readScenarioFile(const std::string& path);

planner::Plan parsePlan(const std::string& json_text, int dim);
planner::Plan readPlanFile(const std::string& path, int dim);
std::string planToJson(const planner::Plan& plan);
std::string scenarioToJson(const planner::Scenario& scenario);

/// The validation report of the exact checker, as stplan-validation/1.
std::string checkReportToJson(const planner::Scenario& scenario,
                              const planner::CheckReport& report);

/// Reads a whole file ("-": standard input); InputError naming the path
/// when it cannot.
std::string readFile(const std::string& path);
/// Writes via a temporary file in the same folder and a rename, so readers
/// never see a half-written file. Creates missing parent folders. A symbolic
/// link is followed (its target is replaced, the link stays); a folder, a
/// FIFO or a device is refused. "-" writes to standard output.
void writeFileAtomic(const std::string& path, const std::string& contents);

}  // namespace stplan::io
