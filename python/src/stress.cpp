// stress(): the stress runner (`stplan stress`) on a pool of threads, the
// GIL released; Ctrl-C stops it like SIGINT stops the CLI (the finished part
// is written and summarised), then raises KeyboardInterrupt.
#include <atomic>

#include "bindings.h"
#include "field_options.h"
#include "interrupt.h"
#include "stplan/stress/options.h"
#include "stplan/stress/runner.h"
#include "stplan/stress/summary.h"

namespace stplan::python {

namespace py = pybind11;

namespace {

std::string runStress(const FieldOptions& field, long count, std::uint64_t seed, const std::string& obstacles,
                      const std::string& shard, double time_limit, long node_limit, double dt, int jobs,
                      const std::string& out_dir, bool png) {
  stress::StressOptions options;
  options.field = field;
  options.count = count;
  options.seed = seed;
  options.obstacles = stress::parseObstacleList(obstacles, "obstacles");
  options.shard = stress::parseShard(shard, "shard");
  options.time_limit_s = time_limit;
  options.node_limit = node_limit;
  options.dt = dt;
  stress::validate(options);
  std::atomic<bool> stop{false};
  Interrupt interrupt;
  stress::RunnerOptions runner;
  runner.jobs = jobs;
  runner.render_png = png;
  runner.stop = &stop;
  runner.progress = [&](long, long, long, bool) {
    if (interrupt.shouldStop()) stop = true;
  };
  stress::RunOutcome out;
  {
    py::gil_scoped_release release;
    out = stress::runStress(options, out_dir, runner);
  }
  interrupt.rethrow();
  return stress::summaryToJson(out.info, out.summary);
}

}  // namespace

void bindStress(py::module_& m) {
  m.def("default_stress_field", &stress::defaultStressField,
        "The generator options of a stress run (the generator's, with a 0.02 m safety margin)");
  m.def("stress", &runStress, py::arg("field"), py::arg("count"), py::arg("seed"), py::arg("obstacles"),
        py::arg("shard"), py::arg("time_limit"), py::arg("node_limit"), py::arg("dt"), py::arg("jobs"),
        py::arg("out_dir"), py::arg("png"));
}

}  // namespace stplan::python
