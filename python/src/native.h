// The C++ objects that the Python Scenario and Plan hold.
#pragma once

#include <optional>

#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"

namespace stplan::python {

/// A plan and the dimension of its scenario (an unsolved plan has no rows
/// to tell it), with the scenario it was planned for when planned here.
struct NativePlan {
  planner::Plan plan;
  int dim = 2;
  std::optional<planner::Scenario> effective;  ///< the scenario with plan()'s overrides
};

}  // namespace stplan::python
