// The checks check() and replay() share before they look at a plan.
#pragma once

#include "native.h"
#include "stplan/io/io.h"

namespace stplan::python {

/// The plan's trajectory, after io::InputError for an unsolved plan (as the
/// CLI: nothing to check) or one of another dimension than the scenario.
inline const planner::Trajectory& solvedTrajectory(const planner::Scenario& scenario, const NativePlan& p) {
  if (p.plan.status != planner::PlanStatus::kSolved) {
    throw io::InputError(std::string("plan: status is ") + planner::toString(p.plan.status) + ": nothing to check");
  }
  if (p.dim != scenario.dim()) {
    throw io::InputError("plan: is " + std::to_string(p.dim) + "D, the scenario " + std::to_string(scenario.dim()) + "D");
  }
  return p.plan.trajectory;
}

}  // namespace stplan::python
