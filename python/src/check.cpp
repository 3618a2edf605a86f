// check(): the exact continuous-time checker; the report as the
// stplan-validation/1 text that `stplan check -o` writes.
#include "bindings.h"
#include "solved_plan.h"
#include "stplan/planner/checker.h"

namespace stplan::python {

namespace py = pybind11;

void bindCheck(py::module_& m) {
  m.def(
      "check",
      [](const planner::Scenario& scenario, const NativePlan& p) {
        const planner::Trajectory& trajectory = solvedTrajectory(scenario, p);
        planner::CheckReport report;
        {
          py::gil_scoped_release release;
          report = planner::checkTrajectory(scenario, trajectory);
        }
        return io::checkReportToJson(scenario, report);
      },
      py::arg("scenario"), py::arg("plan"));
}

}  // namespace stplan::python
