// replay(): the Box2D replay (2D only), the GIL released and Ctrl-C polled;
// the report as the stplan-validation/1 text that `stplan validate -o` writes.
#include <cmath>

#include "bindings.h"
#include "interrupt.h"
#include "solved_plan.h"
#include "stplan/sim/replay.h"
#include "stplan/sim/report_json.h"

namespace stplan::python {

namespace py = pybind11;

void bindReplay(py::module_& m) {
  m.def(
      "replay",
      [](const planner::Scenario& scenario, const NativePlan& p, double dt) {
        if (!(dt > 0.0) || !std::isfinite(dt)) throw io::InputError("dt: must be > 0 s and finite");
        if (scenario.dim() != 2) {
          throw io::InputError("workspace.min: the Box2D replay needs a 2D scenario, this one is " +
                               std::to_string(scenario.dim()) + "D");
        }
        const planner::Trajectory& trajectory = solvedTrajectory(scenario, p);
        Interrupt interrupt;
        sim::ReplayOptions options;
        options.dt = dt;
        options.should_stop = interrupt.poller();
        sim::ReplayReport report;
        {
          py::gil_scoped_release release;
          report = sim::replayTrajectory(scenario, trajectory, options);
        }
        interrupt.rethrow();
        return sim::replayReportToJson(scenario, report);
      },
      py::arg("scenario"), py::arg("plan"), py::arg("dt"));
}

}  // namespace stplan::python
