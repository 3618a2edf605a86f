// The readers' documented limits (io::Limits, docs/limits.md): each is
// accepted exactly at the limit and refused one past it, with one line that
// names the field and the limit, before anything big is built from it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "stplan/io/io.h"
#include "test_util.h"

namespace stplan::io {
namespace {

using test::scenario2d;

std::string box(double x) {
  return R"({"shape": {"type": "box", "center": [)" + std::to_string(x) + R"(, 15], "half_extents": [0.001, 0.001]}})";
}

std::string obstacles(std::size_t n) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? "," : "") + box(-19.0 + 38.0 * i / (n + 1));
  return s + "]";
}

std::string pieces(std::size_t n) {
  std::string s = R"([{"shape": {"type": "box", "center": [5, 15], "half_extents": [1, 1]}, "motion": [)";
  for (std::size_t i = 0; i < n; ++i) s += std::string(i ? "," : "") + R"({"duration": 0.5, "velocity": [0, 0]})";
  return s + "]}]";
}

std::string polygon(std::size_t n) {
  std::string vs;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    vs += (i ? "," : "") + std::string("[") + std::to_string(5 + 3 * std::cos(a)) + "," +
          std::to_string(10 + 3 * std::sin(a)) + "]";
  }
  return R"([{"shape": {"type": "polygon", "vertices": [)" + vs + "]}}]";
}

std::string polytope(std::size_t n) {
  // Points on a sphere (a golden-angle spiral): every one is a hull vertex.
  std::string vs;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z), a = 2.399963229728653 * i;
    vs += (i ? "," : "") + std::string("[") + std::to_string(5 + 3 * r * std::cos(a)) + "," +
          std::to_string(5 + 3 * r * std::sin(a)) + "," + std::to_string(5 + 3 * z) + "]";
  }
  return R"({"format": "stplan-scenario/1", "workspace": {"min": [-20, -20, -20], "max": [20, 20, 20]},
    "robot": {"start": [0, 0, 0], "goal": [1, 1, 1], "vmax": 1},
    "obstacles": [{"shape": {"type": "polytope", "vertices": [)" + vs + "]}}]}";
}

std::string planWithRows(std::size_t n) {
  std::string rows;
  rows.reserve(n * 8);
  for (std::size_t i = 0; i < n; ++i) rows += i ? ",[0,0,0]" : "[0,0,0]";
  return R"({"format": "stplan-plan/1", "status": "solved", "trajectory": [)" + rows + "]}";
}

/// A plan nested `depth` levels deep in total (stats are free-form, so the
/// nesting is legal and only the depth limit can refuse it).
std::string planWithDepth(int depth) {
  const int arrays = depth - 2;  // the root and "stats" objects are two levels
  return R"({"format": "stplan-plan/1", "status": "failed", "trajectory": [], "stats": {"deep": )" +
         std::string(arrays, '[') + std::string(arrays, ']') + "}}";
}

void expectRefused(const std::function<void()>& read, const std::string& message) {
  try {
    read();
    ADD_FAILURE() << "accepted; expected: " << message;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
}

TEST(Limits, FileSize) {
  const auto dir = test::tempDir("limits_size");
  const auto at = dir / "at.json", past = dir / "past.json";
  test::writeText(at, "");
  test::writeText(past, "");
  std::filesystem::resize_file(at, Limits::kMaxFileBytes);  // sparse: no 64 MiB written
  std::filesystem::resize_file(past, Limits::kMaxFileBytes + 1);
  EXPECT_EQ(readFile(at.string()).size(), Limits::kMaxFileBytes);
  expectRefused([&] { readFile(past.string()); }, "past.json: larger than 64 MiB");
  // The refusal comes before reading, through the scenario and plan readers too.
  expectRefused([&] { readScenarioFile(past.string()); }, "larger than 64 MiB");
  expectRefused([&] { readPlanFile(past.string(), 2); }, "larger than 64 MiB");
  std::filesystem::remove_all(dir);
}

TEST(Limits, NestingDepth) {
  EXPECT_NO_THROW(parsePlan(planWithDepth(Limits::kMaxDepth), 2));
  expectRefused([] { parsePlan(planWithDepth(Limits::kMaxDepth + 1), 2); }, "plan: nested deeper than 32 levels");
  // Far past it the scan refuses without recursing (no stack overflow).
  expectRefused([] { parsePlan(planWithDepth(1000000), 2); }, "nested deeper than 32 levels");
  expectRefused([] { parseScenario(std::string(100000, '[')); }, "scenario: nested deeper than 32 levels");
}

// Obstacles, motion pieces and trajectory rows have no count limit of their
// own: the file size and value limits bound memory, and whatever fits in
// them loads. A city block map of 20,000 boxes (2 MB) is an ordinary input.
TEST(Limits, ObstaclesAreBoundedByTheValueLimitOnly) {
  EXPECT_EQ(parseScenario(scenario2d(obstacles(20000))).obstacles.size(), 20000u);
  // Past the value limit it is that limit, counted before parsing, that refuses.
  std::string many = "[";
  const std::string tiny = R"({"shape":{"type":"box","center":[0,15],"half_extents":[1,1]}})";
  const std::size_t n = Limits::kMaxValues / 9 + 1;  // a box takes 9 values
  many.reserve(n * (tiny.size() + 1));
  for (std::size_t i = 0; i < n; ++i) many += (i ? "," : "") + tiny;
  expectRefused([&] { parseScenario(scenario2d(many + "]")); }, "scenario: more than 6000000 JSON values");
}

TEST(Limits, PiecesAreBoundedByTheValueLimitOnly) {
  EXPECT_EQ(parseScenario(scenario2d(pieces(100000))).obstacles[0].motion.size(), 100000u);
}

TEST(Limits, VerticesPerPolygonAndPolytope) {
  EXPECT_EQ(parseScenario(scenario2d(polygon(Limits::kMaxVertices))).obstacles[0].body.vertices().size(),
            Limits::kMaxVertices);
  expectRefused([] { parseScenario(scenario2d(polygon(Limits::kMaxVertices + 1))); },
                "obstacles[0].shape.vertices: must have at most 256 entries, has 257");
  EXPECT_EQ(parseScenario(polytope(Limits::kMaxVertices)).obstacles[0].body.vertices().size(), Limits::kMaxVertices);
  expectRefused([] { parseScenario(polytope(Limits::kMaxVertices + 1)); },
                "obstacles[0].shape.vertices: must have at most 256 entries, has 257");
}

TEST(Limits, TrajectoryRowsAreBoundedByTheValueLimitOnly) {
  // 1.2 million rows of 4 values each: within the value limit, so they load.
  EXPECT_EQ(parsePlan(planWithRows(1200000), 2).trajectory.size(), 1200000u);
  expectRefused([] { parsePlan(planWithRows(Limits::kMaxValues / 4 + 1), 2); }, "plan: more than 6000000 JSON values");
}

}  // namespace
}  // namespace stplan::io
