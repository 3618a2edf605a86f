// plan(): the planner with the GIL released (threads plan in parallel) and
// Ctrl-C polled through PlannerOptions::should_stop; the Plan object, its
// trajectory as a NumPy array, and position_at() over an array of times.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "interrupt.h"
#include "native.h"
#include "stplan/io/io.h"
#include "stplan/planner/planner.h"

namespace stplan::python {

namespace py = pybind11;
using planner::ObjectiveType;
using planner::SpeedNorm;

namespace {

/// Rows t, x, y[, z] as a (rows, 1 + dim) float64 array.
py::array_t<double> trajectoryArray(const NativePlan& p) {
  const auto& rows = p.plan.trajectory;
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(p.dim + 1)});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    a(i, 0) = rows[i].t;
    for (int k = 0; k < p.dim; ++k) a(i, k + 1) = rows[i].x[k];
  }
  return out;
}

/// Positions at every time of `times` (any shape): shape times.shape + (dim,).
py::array_t<double> positionsAt(const NativePlan& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& times) {
  if (p.plan.trajectory.empty()) throw std::invalid_argument("plan: has no trajectory (status " + std::string(planner::toString(p.plan.status)) + ")");
  std::vector<py::ssize_t> shape(times.shape(), times.shape() + times.ndim());
  shape.push_back(p.dim);
  py::array_t<double> out(shape);
  const double* t = times.data();
  double* x = out.mutable_data();
  for (py::ssize_t i = 0; i < times.size(); ++i) {
    const planner::VecX pos = planner::positionAt(p.plan.trajectory, t[i]);
    for (int k = 0; k < p.dim; ++k) x[i * p.dim + k] = pos[k];
  }
  return out;
}

NativePlan runPlanner(const planner::Scenario& scenario, std::optional<double> vmax, std::optional<std::string> objective,
                      std::optional<double> final_time, std::optional<std::string> speed_norm, double time_limit,
                      long node_limit, int exact_segments) {
  planner::PlannerOptions options;
  options.vmax = vmax;
  options.final_time = final_time;
  options.time_limit_s = time_limit;
  options.node_limit = node_limit;
  options.exact_segments = exact_segments;
  if (objective) {
    options.objective = *objective == "fixed_time" ? ObjectiveType::kFixedTime
                        : *objective == "min_distance" ? ObjectiveType::kMinDistance : ObjectiveType::kMinTime;
  }
  if (speed_norm) options.speed_norm = *speed_norm == "2" ? SpeedNorm::kTwo : SpeedNorm::kInf;
  NativePlan result;
  result.dim = scenario.dim();
  result.effective = planner::applyOverrides(scenario, options);
  if (result.effective->objective.type == ObjectiveType::kFixedTime && !result.effective->objective.final_time) {
    throw io::InputError("final_time: required by objective fixed_time");
  }
  Interrupt interrupt;
  options.should_stop = interrupt.poller();
  {
    py::gil_scoped_release release;
    result.plan = planner::plan(scenario, options);
  }
  interrupt.rethrow();
  return result;
}

}  // namespace

void bindPlan(py::module_& m) {
  py::class_<NativePlan>(m, "Plan", "A stplan-plan/1 plan (C++)")
      .def_static("parse", [](const std::string& text, int dim) { return NativePlan{io::parsePlan(text, dim), dim, {}}; },
                  py::arg("json_text"), py::arg("dim"))
      .def_static("read", [](const std::string& path, int dim) { return NativePlan{io::readPlanFile(path, dim), dim, {}}; },
                  py::arg("path"), py::arg("dim"))
      .def("to_json", [](const NativePlan& p) { return io::planToJson(p.plan); },
           "The plan as stplan-plan/1 text, byte for byte as `stplan plan -o` writes it")
      .def("save", [](const NativePlan& p, const std::string& path) { io::writeFileAtomic(path, io::planToJson(p.plan)); },
           py::arg("path"))
      .def_property_readonly("status", [](const NativePlan& p) { return std::string(planner::toString(p.plan.status)); })
      .def_property_readonly("reason", [](const NativePlan& p) { return p.plan.reason; })
      .def_property_readonly("scenario_name", [](const NativePlan& p) { return p.plan.scenario; })
      .def_property_readonly("arrival_time", [](const NativePlan& p) { return p.plan.arrivalTime(); })
      .def_property_readonly("length", [](const NativePlan& p) { return p.plan.length(); })
      .def_property_readonly("stats", [](const NativePlan& p) { return p.plan.stats; })
      .def_property_readonly("dim", [](const NativePlan& p) { return p.dim; })
      .def_property_readonly("effective", [](const NativePlan& p) { return p.effective; })
      .def("trajectory", &trajectoryArray)
      .def("positions_at", &positionsAt, py::arg("times"));
  m.def("plan", &runPlanner, py::arg("scenario"), py::arg("vmax"), py::arg("objective"), py::arg("final_time"),
        py::arg("speed_norm"), py::arg("time_limit"), py::arg("node_limit"), py::arg("exact_segments"));
}

}  // namespace stplan::python
