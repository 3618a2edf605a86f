#include "plan_inputs.h"

#include <iostream>

#include "stplan/io/io.h"

namespace stplan::cli {

planner::Plan readPlanFor(const planner::Scenario& scenario, const std::string& scenario_path,
                          const std::string& plan_path, std::ostream& notes) {
  if (scenario_path == "-" && plan_path == "-") {
    throw io::InputError("-: standard input can be the scenario or the plan, not both");
  }
  planner::Plan plan = io::readPlanFile(plan_path, scenario.dim());
  if (!plan.scenario.empty() && plan.scenario != scenario.name) {
    notes << "note: " << plan_path << " is a plan for scenario \"" << plan.scenario << "\", not for \""
          << scenario.name << "\" (" << scenario_path << ")\n";
  }
  return plan;
}

std::ostream& summaryStream(const std::string& output) { return output == "-" ? std::cerr : std::cout; }

}  // namespace stplan::cli
