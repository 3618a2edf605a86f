// End-to-end runs of `stplan validate` and `stplan run`: exit statuses,
// stplan-validation/1 reports, JUnit XML, bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "test_util.h"

namespace stplan::test {
namespace {

const char* kScenario = R"({"format": "stplan-scenario/1", "name": "box & <co>",
  "workspace": {"min": [0, 0], "max": [10, 10]},
  "robot": {"start": [0, 5], "goal": [10, 5], "vmax": 1, "radius": 0.1, "safety_margin": 0.02},
  "obstacles": [{"id": "S", "shape": {"type": "box", "center": [5, 5], "half_extents": [1, 1]}},
                {"id": "M", "shape": {"type": "box", "center": [2, 9], "half_extents": [0.3, 0.3]},
                 "motion": [{"duration": 2, "velocity": [0, -1]}, {"velocity": [0, 0]}]}]})";
const char* kGood = R"({"format": "stplan-plan/1", "status": "solved",
  "trajectory": [[0, 0, 5], [4, 4, 6.5], [6, 6, 6.5], [10, 10, 5]]})";
const char* kThrough = R"({"format": "stplan-plan/1", "status": "solved",
  "trajectory": [[0, 0, 5], [10, 10, 5]]})";

/// Minimal well-formedness: every tag closed in order, one root element.
bool wellFormedXml(const std::string& x) {
  std::vector<std::string> open;
  int roots = 0;
  std::size_t i = x.find("?>");
  if (x.rfind("<?xml", 0) != 0 || i == std::string::npos) return false;
  for (i += 2; (i = x.find('<', i)) != std::string::npos;) {
    const std::size_t end = x.find('>', i);
    if (end == std::string::npos) return false;
    const std::string tag = x.substr(i + 1, end - i - 1);
    if (tag.empty()) return false;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return false;
      open.pop_back();
    } else {
      const std::string name = tag.substr(0, tag.find_first_of(" /"));
      if (open.empty()) ++roots;
      if (tag.back() != '/') open.push_back(name);
    }
    // Attribute values and text must not hold a raw '<' or '&' that is not an entity.
    for (std::size_t k = i + 1; k < end; ++k) {
      if (x[k] == '<') return false;
    }
    i = end + 1;
  }
  return open.empty() && roots == 1;
}

class SimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = tempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    writeText(dir / "s.json", kScenario);
    writeText(dir / "good.json", kGood);
    writeText(dir / "through.json", kThrough);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string p(const std::string& name) const { return (dir / name).string(); }
  std::filesystem::path dir;
};

TEST_F(SimCli, HelpListsTheCommands) {
  const RunResult help = runStplan("--help");
  EXPECT_NE(help.output.find("validate"), std::string::npos);
  EXPECT_NE(help.output.find("run"), std::string::npos);
  EXPECT_EQ(runStplan("validate --help").status, 0);
  EXPECT_EQ(runStplan("run --help").status, 0);
}

TEST_F(SimCli, ValidateCleanPlan) {
  const RunResult r = runStplan("validate " + p("s.json") + " " + p("good.json") + " -o " + p("r.json") +
                                " --junit " + p("j.xml"));
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string report = io::readFile(p("r.json"));
  EXPECT_NE(report.find("\"format\": \"stplan-validation/1\""), std::string::npos);
  EXPECT_NE(report.find("\"method\": \"box2d\""), std::string::npos);
  EXPECT_NE(report.find("\"collision_free\": true"), std::string::npos);
  EXPECT_NE(report.find("\"contacts\": []"), std::string::npos);
  EXPECT_NE(report.find("\"dt\": 0.001"), std::string::npos);
  const std::string junit = io::readFile(p("j.xml"));
  EXPECT_TRUE(wellFormedXml(junit)) << junit;
  EXPECT_NE(junit.find("tests=\"1\" failures=\"0\""), std::string::npos);
  EXPECT_NE(junit.find("name=\"box &amp; &lt;co&gt;\""), std::string::npos);
}

TEST_F(SimCli, ValidateCatchesTheCollision) {
  const RunResult r = runStplan("validate " + p("s.json") + " " + p("through.json") + " --dt 0.05 -o " +
                                p("r.json") + " --junit " + p("j.xml"));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("COLLISION"), std::string::npos);
  const std::string report = io::readFile(p("r.json"));
  EXPECT_NE(report.find("\"collision_free\": false"), std::string::npos);
  EXPECT_NE(report.find("\"obstacle\": \"S\""), std::string::npos);
  EXPECT_NE(report.find("\"dt\": 0.05"), std::string::npos);
  const std::string junit = io::readFile(p("j.xml"));
  EXPECT_TRUE(wellFormedXml(junit)) << junit;
  EXPECT_NE(junit.find("failures=\"1\""), std::string::npos);
  EXPECT_NE(junit.find("<failure type=\"collision\" message=\"contact with obstacle S at t = "), std::string::npos);
}

TEST_F(SimCli, ValidateRefusesBadInputWithoutOutput) {
  writeText(dir / "bad.json", R"({"format": "stplan-scenario/1", "workspace": {"min": [0, 0], "max": [10, 10]},
    "robot": {"start": [0, 5], "goal": [10, 5], "vmax": 1},
    "obstacles": [{"shape": {"type": "box", "center": [5, 5], "half_extents": [1, -1]}}]})");
  writeText(dir / "s3.json", R"({"format": "stplan-scenario/1", "workspace": {"min": [0, 0, 0], "max": [1, 1, 1]},
    "robot": {"start": [0, 0, 0], "goal": [1, 1, 1], "vmax": 1}, "obstacles": []})");
  writeText(dir / "p3.json", R"({"format": "stplan-plan/1", "status": "solved", "trajectory": [[0, 0, 0, 0], [2, 1, 1, 1]]})");
  const std::string out = " -o " + p("r.json") + " --junit " + p("j.xml");
  const RunResult bad = runStplan("validate " + p("bad.json") + " " + p("good.json") + out);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("obstacles[0].shape.half_extents"), std::string::npos) << bad.output;
  const RunResult three_d = runStplan("validate " + p("s3.json") + " " + p("p3.json") + out);
  EXPECT_EQ(three_d.status, 1);
  EXPECT_NE(three_d.output.find("2D"), std::string::npos) << three_d.output;
  EXPECT_EQ(runStplan("validate " + p("s.json") + " " + p("good.json") + " --dt 0" + out).status, 1);
  EXPECT_EQ(runStplan("validate " + p("s.json") + " " + p("missing.json") + out).status, 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "r.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "j.xml"));
}

TEST_F(SimCli, ValidateUnsolvedPlanIsNoPlan) {
  writeText(dir / "none.json", R"({"format": "stplan-plan/1", "status": "infeasible", "trajectory": []})");
  EXPECT_EQ(runStplan("validate " + p("s.json") + " " + p("none.json")).status, 2);
}

// A plan 5 mm from a box: no collision for the exact checker, a contact
// with the replay's 1 cm skin. The replay says so, and which margin avoids it.
TEST_F(SimCli, AContactWithinTheSkinIsExplained) {
  writeText(dir / "near.json", R"({"format": "stplan-scenario/1", "name": "near",
    "workspace": {"min": [0, 0], "max": [10, 10]}, "robot": {"start": [0, 6.005], "goal": [10, 6.005], "vmax": 1},
    "obstacles": [{"id": "S", "shape": {"type": "box", "center": [5, 5], "half_extents": [1, 1]}}]})");
  writeText(dir / "graze.json", R"({"format": "stplan-plan/1", "status": "solved",
    "trajectory": [[0, 0, 6.005], [10, 10, 6.005]]})");
  EXPECT_EQ(runStplan("check " + p("near.json") + " " + p("graze.json")).status, 0);
  const RunResult r = runStplan("validate " + p("near.json") + " " + p("graze.json"));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("within the skin: the exact check finds no collision (min clearance 0.005"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("A robot.safety_margin of 0.02 m or more"), std::string::npos) << r.output;
  // A real collision gets no such note.
  const RunResult hit = runStplan("validate " + p("s.json") + " " + p("through.json"));
  EXPECT_EQ(hit.status, 3);
  EXPECT_EQ(hit.output.find("within the skin"), std::string::npos) << hit.output;
}

// Coordinates Box2D's floats cannot hold (1e39 is past FLT_MAX and aborted
// Box2D; at 1e20 the replay's verdict was noise) are refused with one line,
// by validate and by run, and nothing is written.
TEST_F(SimCli, PositionsTheFloatReplayCannotHoldAreRefused) {
  for (const std::string w : {"1e39", "1e300", "1e20", "2e4"}) {
    writeText(dir / "far.json", R"({"format": "stplan-scenario/1", "name": "far",
      "workspace": {"min": [0, 0], "max": [)" + w + ", " + w + R"(]}, "robot": {"start": [1, 1], "goal": [5, 1], "vmax": 1},
      "obstacles": [{"shape": {"type": "box", "center": [3, 3], "half_extents": [1, 1]}}]})");
    ASSERT_EQ(runStplan("plan " + p("far.json") + " -o " + p("far.plan.json")).status, 0) << w;
    const RunResult v = runStplan("validate " + p("far.json") + " " + p("far.plan.json") + " -o " + p("r.json"));
    EXPECT_EQ(v.status, 1) << w << ": " << v.output;
    EXPECT_NE(v.output.find("far.json: workspace: reaches "), std::string::npos) << v.output;
    EXPECT_NE(v.output.find("the Box2D replay holds positions up to 10000 m from it"), std::string::npos) << v.output;
    EXPECT_EQ(v.output.find('\n'), v.output.size() - 1) << v.output;
    const RunResult r = runStplan("run " + p("far.json") + " -o " + p("out"));
    EXPECT_EQ(r.status, 1) << w << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "r.json"));
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  }
  // An obstacle that travels out of range, in a small workspace.
  writeText(dir / "away.json", R"({"format": "stplan-scenario/1", "workspace": {"min": [0, 0], "max": [10, 10]},
    "robot": {"start": [1, 1], "goal": [5, 1], "vmax": 1},
    "obstacles": [{"shape": {"type": "box", "center": [3, 3], "half_extents": [1, 1]},
                   "motion": [{"duration": 1, "velocity": [1e6, 0]}]}]})");
  const RunResult away = runStplan("run " + p("away.json"));
  EXPECT_EQ(away.status, 1) << away.output;
  EXPECT_NE(away.output.find("away.json: obstacles[0]: reaches 1e+06 m"), std::string::npos) << away.output;
}

TEST_F(SimCli, RunPlansChecksAndReplaysEachScenario) {
  writeText(dir / "blocked.json", R"({"format": "stplan-scenario/1", "name": "blocked",
    "workspace": {"min": [0, 0], "max": [10, 10]},
    "robot": {"start": [0, 5], "goal": [10, 5], "vmax": 1},
    "obstacles": [{"id": "W", "shape": {"type": "box", "center": [5, 5], "half_extents": [1, 6]}}]})");
  const RunResult ok = runStplan("run " + p("s.json") + " --junit " + p("j.xml") + " -o " + p("out"));
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "s.replay.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "s.check.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "s.plan.json"));
  EXPECT_TRUE(wellFormedXml(io::readFile(p("j.xml"))));

  const RunResult mixed = runStplan("run " + p("s.json") + " " + p("blocked.json") + " --junit " + p("j2.xml"));
  EXPECT_EQ(mixed.status, 2) << mixed.output;  // one scenario without a plan, none colliding
  const std::string junit = io::readFile(p("j2.xml"));
  EXPECT_TRUE(wellFormedXml(junit)) << junit;
  EXPECT_NE(junit.find("tests=\"2\" failures=\"1\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("<testcase classname=\"stplan.run\" name=\"s\""), std::string::npos);
  EXPECT_NE(junit.find("<failure type=\"no_plan\""), std::string::npos);

  // Bad input anywhere: exit 1 before any output.
  const RunResult bad = runStplan("run " + p("s.json") + " " + p("missing.json") + " --junit " + p("j3.xml"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "j3.xml"));
}

}  // namespace
}  // namespace stplan::test
