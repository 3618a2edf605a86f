// Plans small fuzzed scenarios and holds the planner to its contract
// (planner.h): every kSolved plan passes checkTrajectory() on
// applyOverrides(scenario, options); a plan that is not solved carries a
// reason and no trajectory. The bytes are decoded into a legal 2D scenario
// (at most 3 obstacles of at most 3 pieces) that is written and read back
// through the scenario reader, so only what a user could submit is planned.
// Limits keep each run short: 200 node expansions, 0.5 s.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "byte_reader.h"
#include "fuzz_util.h"
#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/planner/planner.h"

namespace {

using namespace stplan::planner;
using stplan::fuzz::ByteReader;

// Quantised to 1/64 m (or s) so that touching and aligned geometry, the
// degenerate cases, come up often instead of almost never.
double grid(ByteReader& in, double lo, double hi) {
  const int steps = static_cast<int>((hi - lo) * 64.0);
  return lo + in.intIn(0, steps) / 64.0;
}

VecX point(ByteReader& in, double lo, double hi) {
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

// Every value is drawn in its own statement: the operands of `+` are
// unsequenced, and GCC (the regression test) and clang (the fuzzer) must
// decode the same bytes into the same scenario.
std::string shapeJson(ByteReader& in) {
  const VecX c = point(in, -1.0, 11.0);
  if (in.flag()) {
    VecX h(2);
    h << grid(in, 0.25, 4.0), grid(in, 0.25, 4.0);
    return R"({"type": "box", "center": )" + arr(c) + R"(, "half_extents": )" + arr(h) + "}";
  }
  // A regular k-gon, turned by a fuzzed angle: convex by construction.
  const int k = in.intIn(3, 8);
  const double r = grid(in, 0.25, 4.0);
  const double phase = in.intIn(0, 63) * (2.0 * M_PI / 64.0);
  std::string vs;
  for (int i = 0; i < k; ++i) {
    const double a = phase + 2.0 * M_PI * i / k;
    VecX p(2);
    p << c[0] + r * std::cos(a), c[1] + r * std::sin(a);
    vs += (i ? ", " : "") + arr(p);
  }
  return R"({"type": "polygon", "vertices": [)" + vs + "]}";
}

std::string motionJson(ByteReader& in) {
  std::string motion;
  const int pieces = in.intIn(0, 3);
  for (int k = 0; k < pieces; ++k) {
    const VecX v = point(in, -3.0, 3.0);
    const bool forever = k + 1 == pieces && in.flag();
    const double duration = grid(in, 1.0 / 64.0, 10.0);
    motion += std::string(k ? ", " : "") + R"({"velocity": )" + arr(v) +
              (forever ? "" : R"(, "duration": )" + num(duration)) + "}";
  }
  return pieces ? R"(, "motion": [)" + motion + "]" : "";
}

std::string scenarioJson(ByteReader& in) {
  const VecX start = point(in, 0.0, 10.0);
  const VecX goal = point(in, 0.0, 10.0);
  const double vmax = grid(in, 0.25, 3.0);
  const bool inf_norm = in.flag();
  const double radius = grid(in, 0.0, 0.5);
  const double margin = grid(in, 0.0, 0.1);
  const std::string robot = R"("start": )" + arr(start) + R"(, "goal": )" + arr(goal) + R"(, "vmax": )" +
                            num(vmax) + R"(, "speed_norm": ")" + (inf_norm ? "inf" : "2") +
                            R"(", "radius": )" + num(radius) + R"(, "safety_margin": )" + num(margin);
  const int objective = in.intIn(0, 2);
  const double horizon = grid(in, 1.0, 40.0);
  const double final_time = grid(in, 0.25, horizon);
  const std::string obj = objective == 0   ? R"({"type": "min_time"})"
                          : objective == 1 ? R"({"type": "min_distance"})"
                                           : R"({"type": "fixed_time", "final_time": )" + num(final_time) + "}";
  std::string obstacles;
  const int count = in.intIn(0, 3);
  for (int j = 0; j < count; ++j) {
    const std::string shape = shapeJson(in);
    const std::string motion = motionJson(in);
    obstacles += std::string(j ? ", " : "") + R"({"shape": )" + shape + motion + "}";
  }
  return R"({"format": "stplan-scenario/1", "name": "fuzz", "workspace": {"min": [0, 0], "max": [10, 10]},
    "horizon": )" + num(horizon) + R"(, "robot": {)" + robot + R"(}, "objective": )" + obj +
         R"(, "obstacles": [)" + obstacles + "]}";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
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
  if (in.flag()) options.vmax = grid(in, 0.25, 3.0);  // exercises applyOverrides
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
