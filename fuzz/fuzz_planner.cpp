// Plans small fuzzed scenarios and holds the planner to its contract
// (planner.h): every kSolved plan passes checkTrajectory() on
// applyOverrides(scenario, options); a plan that is not solved carries a
// reason and no trajectory. The bytes are decoded into a legal 2D scenario
// (at most 3 obstacles of at most 3 pieces) that is written and read back
// through the scenario reader, so only what a user could submit is planned.
// Limits keep each run short: 200 node expansions, 0.5 s.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_util.h"
#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/planner/planner.h"

namespace {

using namespace stplan::planner;

// Quantised to 1/64 m (or s) so that touching and aligned geometry, the
// degenerate cases, come up often instead of almost never.
double grid(FuzzedDataProvider& in, double lo, double hi) {
  const int steps = static_cast<int>((hi - lo) * 64.0);
  return lo + in.ConsumeIntegralInRange<int>(0, steps) / 64.0;
}

VecX point(FuzzedDataProvider& in, double lo, double hi) {
  VecX p(2);
  p << grid(in, lo, hi), grid(in, lo, hi);
  return p;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string arr(const VecX& v) { return "[" + num(v[0]) + ", " + num(v[1]) + "]"; }

std::string shapeJson(FuzzedDataProvider& in) {
  const VecX c = point(in, -1.0, 11.0);
  if (in.ConsumeBool()) {
    VecX h(2);
    h << grid(in, 0.25, 4.0), grid(in, 0.25, 4.0);
    return R"({"type": "box", "center": )" + arr(c) + R"(, "half_extents": )" + arr(h) + "}";
  }
  // A regular k-gon, turned by a fuzzed angle: convex by construction.
  const int k = in.ConsumeIntegralInRange<int>(3, 8);
  const double r = grid(in, 0.25, 4.0);
  const double phase = in.ConsumeIntegralInRange<int>(0, 63) * (2.0 * M_PI / 64.0);
  std::string vs;
  for (int i = 0; i < k; ++i) {
    const double a = phase + 2.0 * M_PI * i / k;
    VecX p(2);
    p << c[0] + r * std::cos(a), c[1] + r * std::sin(a);
    vs += (i ? ", " : "") + arr(p);
  }
  return R"({"type": "polygon", "vertices": [)" + vs + "]}";
}

std::string scenarioJson(FuzzedDataProvider& in) {
  std::string robot = R"("start": )" + arr(point(in, 0.0, 10.0)) + R"(, "goal": )" +
                      arr(point(in, 0.0, 10.0)) + R"(, "vmax": )" + num(grid(in, 0.25, 3.0)) +
                      R"(, "speed_norm": ")" + (in.ConsumeBool() ? "inf" : "2") + R"(", "radius": )" +
                      num(grid(in, 0.0, 0.5)) + R"(, "safety_margin": )" + num(grid(in, 0.0, 0.1));
  const int objective = in.ConsumeIntegralInRange<int>(0, 2);
  const double horizon = grid(in, 1.0, 40.0);
  std::string obj = objective == 0   ? R"({"type": "min_time"})"
                    : objective == 1 ? R"({"type": "min_distance"})"
                                     : R"({"type": "fixed_time", "final_time": )" +
                                           num(grid(in, 0.25, horizon)) + "}";
  std::string obstacles;
  const int count = in.ConsumeIntegralInRange<int>(0, 3);
  for (int j = 0; j < count; ++j) {
    std::string motion;
    const int pieces = in.ConsumeIntegralInRange<int>(0, 3);
    for (int k = 0; k < pieces; ++k) {
      const bool forever = k + 1 == pieces && in.ConsumeBool();
      motion += std::string(k ? ", " : "") + R"({"velocity": )" + arr(point(in, -3.0, 3.0)) +
                (forever ? "" : R"(, "duration": )" + num(grid(in, 1.0 / 64.0, 10.0))) + "}";
    }
    obstacles += std::string(j ? ", " : "") + R"({"shape": )" + shapeJson(in) +
                 (pieces ? R"(, "motion": [)" + motion + "]" : "") + "}";
  }
  return R"({"format": "stplan-scenario/1", "name": "fuzz", "workspace": {"min": [0, 0], "max": [10, 10]},
    "horizon": )" + num(horizon) + R"(, "robot": {)" + robot + R"(}, "objective": )" + obj +
         R"(, "obstacles": [)" + obstacles + "]}";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const std::string text = scenarioJson(in);
  Scenario sc;
  try {
    sc = stplan::io::parseScenario(text);
  } catch (const stplan::io::InputError&) {
    return 0;  // e.g. a fixed_time beyond what the reader allows
  }
  PlannerOptions options;
  options.node_limit = 200;
  options.time_limit_s = 0.5;
  if (in.ConsumeBool()) options.vmax = grid(in, 0.25, 3.0);  // exercises applyOverrides
  const Plan p = plan(sc, options);
  if (p.status == PlanStatus::kSolved) {
    const CheckReport r = checkTrajectory(applyOverrides(sc, options), p.trajectory);
    if (!r.valid) {
      stplan::fuzz::fail("solved plans pass the exact checker",
                         (r.problems.empty() ? std::string("?") : r.problems[0]) + "\n" + text + "\n" +
                             stplan::io::planToJson(p));
    }
  } else if (p.reason.empty() || !p.trajectory.empty()) {
    stplan::fuzz::fail("unsolved plans have a reason and no trajectory", text + "\n" + stplan::io::planToJson(p));
  }
  return 0;
}
