// The documentation that travels with the code: every scenario in
// scenarios/ and every file stplan writes conforms to the JSON Schemas of
// docs/schema/ (validated by python3-jsonschema), the schemas do refuse
// what the readers refuse, every relative link of README.md and docs/
// resolves inside the repository, and nothing points outside it.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.h"

namespace stplan::test {
namespace {

namespace fs = std::filesystem;

/// Exit status of validate_json.py for `schema` (docs/schema/<schema>.schema.json) over `files`.
RunResult validate(const std::string& schema, const std::vector<fs::path>& files) {
  std::string cmd = "python3 " + sourcePath("tests/docs/validate_json.py") + " " +
                    sourcePath("docs/schema/" + schema + ".schema.json");
  for (const fs::path& f : files) cmd += " '" + f.string() + "'";
  return runCommand(cmd);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Docs, EveryScenarioConformsToTheSchema) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(sourcePath("scenarios"))) {
    if (e.path().extension() == ".json") files.push_back(e.path());
  }
  ASSERT_GE(files.size(), 9u);
  const RunResult r = validate("scenario", files);
  EXPECT_EQ(r.status, 0) << r.output;
}

TEST(Docs, EveryWrittenFileConformsToTheSchemas) {
  const fs::path dir = tempDir("docs_written");
  std::vector<fs::path> scenarios, plans, reports;
  // Solved in 2D and 3D, with each objective, a disc; infeasible; a plan
  // that collides (contacts in both reports); a generated field.
  for (const char* name : {"figure4", "disc", "space3d", "fixed_time", "min_distance", "euclidean", "negative/infeasible"}) {
    const fs::path s = sourcePath(std::string("scenarios/") + name + ".json");
    const std::string stem = fs::path(name).filename().string();
    const fs::path plan = dir / (stem + ".plan.json");
    const RunResult p = runStplan("plan " + s.string() + " -o " + plan.string());
    ASSERT_TRUE(p.status == 0 || p.status == 2) << p.output;
    plans.push_back(plan);
    if (p.status != 0) continue;
    ASSERT_EQ(runStplan("check " + s.string() + " " + plan.string() + " -o " + (dir / (stem + ".check.json")).string()).status, 0);
    reports.push_back(dir / (stem + ".check.json"));
    if (stem == "space3d") continue;
    ASSERT_EQ(runStplan("validate " + s.string() + " " + plan.string() + " -o " + (dir / (stem + ".replay.json")).string()).status, 0);
    reports.push_back(dir / (stem + ".replay.json"));
  }
  writeText(dir / "through.plan.json", R"({"format": "stplan-plan/1", "status": "solved",
    "trajectory": [[0, 5, 0], [5, 0, 2]]})");
  const std::string f4 = sourcePath("scenarios/figure4.json");
  EXPECT_EQ(runStplan("check " + f4 + " " + (dir / "through.plan.json").string() + " -o " + (dir / "c.json").string()).status, 3);
  EXPECT_EQ(runStplan("validate " + f4 + " " + (dir / "through.plan.json").string() + " -o " + (dir / "r.json").string()).status, 3);
  reports.push_back(dir / "c.json");
  reports.push_back(dir / "r.json");
  EXPECT_NE(slurp(dir / "c.json").find("\"depth\""), std::string::npos);
  EXPECT_NE(slurp(dir / "r.json").find("\"source\""), std::string::npos);
  ASSERT_EQ(runStplan("generate --seed 3 --obstacles 8 --shapes box,polygon -o " + (dir / "g.json").string()).status, 0);
  scenarios.push_back(dir / "g.json");
  ASSERT_EQ(runStplan("run " + (dir / "g.json").string() + " -o " + (dir / "run").string()).status, 0);
  plans.push_back(dir / "run" / "g.plan.json");
  reports.push_back(dir / "run" / "g.check.json");
  reports.push_back(dir / "run" / "g.replay.json");

  RunResult r = validate("scenario", scenarios);
  EXPECT_EQ(r.status, 0) << r.output;
  r = validate("plan", plans);
  EXPECT_EQ(r.status, 0) << r.output;
  r = validate("validation", reports);
  EXPECT_EQ(r.status, 0) << r.output;
  fs::remove_all(dir);
}

// The schemas are not "anything goes": each refuses a file the reader or
// the format refuses.
TEST(Docs, SchemasRefuseWhatTheFormatsRefuse) {
  const fs::path dir = tempDir("docs_refuse");
  const std::string ok_scenario = R"({"format": "stplan-scenario/1", "workspace": {"min": [0, 0], "max": [1, 1]},
    "robot": {"start": [0, 0], "goal": [1, 1], "vmax": 1})";
  writeText(dir / "ok.json", ok_scenario + "}");
  writeText(dir / "unknown_key.json", ok_scenario + R"(, "gravity": 9.81})");
  writeText(dir / "no_final_time.json", ok_scenario + R"(, "objective": {"type": "fixed_time"}})");
  writeText(dir / "zero_duration.json", ok_scenario + R"(, "obstacles": [{"shape": {"type": "box", "center": [0.5, 0.5],
    "half_extents": [0.1, 0.1]}, "motion": [{"velocity": [1, 0], "duration": 0}]}]})");
  EXPECT_EQ(validate("scenario", {dir / "ok.json"}).status, 0);
  for (const char* bad : {"unknown_key.json", "no_final_time.json", "zero_duration.json"}) {
    EXPECT_EQ(validate("scenario", {dir / bad}).status, 1) << bad;
  }
  writeText(dir / "plan.json", R"({"format": "stplan-plan/1", "scenario": "", "status": "solved",
    "objective": {"type": "min_time"}, "trajectory": [[0, 0, 0], [1, 1, 1]], "stats": {}})");
  EXPECT_EQ(validate("plan", {dir / "plan.json"}).status, 1) << "solved without arrival_time and length";
  writeText(dir / "report.json", R"({"format": "stplan-validation/1", "scenario": "", "method": "exact",
    "valid": true, "collision_free": true, "contacts": [], "min_clearance": null, "min_clearance_t": null,
    "speed_ok": true, "reaches_goal": true, "starts_at_start": true, "time_ok": true, "workspace_ok": true,
    "objective_ok": true, "safe_at_goal": true, "problems": [], "dt": 0, "steps": 1, "undocumented": 1})");
  EXPECT_EQ(validate("validation", {dir / "report.json"}).status, 1) << "a key the format does not describe";
  fs::remove_all(dir);
}

/// Files of the repository that users and other tools read: everything but
/// build trees and git's own folder.
std::vector<fs::path> repositoryFiles() {
  std::vector<fs::path> files;
  const fs::path root(STPLAN_SOURCE_DIR);
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (name == ".git") {  // a folder, or in a worktree a file naming one
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    // Generated, never tracked: build trees, output, Python's caches.
    const bool generated = name.rfind("build", 0) == 0 || name == "out" || name == "__pycache__" ||
                           name == ".pytest_cache" || name.ends_with(".egg-info");
    if (it->is_directory() && generated) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && it->file_size() < (1 << 20)) files.push_back(it->path());
  }
  return files;
}

TEST(Docs, NothingPointsOutsideTheRepository) {
  // Spelled in pieces so that this file does not match itself.
  const std::string shared = std::string("..") + "/shared";
  const std::string work = std::string("/work") + "/";
  int checked = 0;
  for (const fs::path& f : repositoryFiles()) {
    const std::string text = slurp(f);
    ++checked;
    EXPECT_EQ(text.find(shared), std::string::npos) << f;
    EXPECT_EQ(text.find(work), std::string::npos) << f;
    // Comments and docs say what and why, not which tracker entry.
    for (std::size_t at = text.find("ssue "); at != std::string::npos; at = text.find("ssue ", at + 1)) {
      const bool numbered = at > 0 && (text[at - 1] == 'i' || text[at - 1] == 'I') && at + 5 < text.size() &&
                            std::isdigit(static_cast<unsigned char>(text[at + 5]));
      EXPECT_FALSE(numbered) << f << " names a tracker entry: " << text.substr(at - 1, 12);
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Docs, EveryRelativeLinkResolves) {
  std::vector<fs::path> pages{sourcePath("README.md")};
  for (const auto& e : fs::directory_iterator(sourcePath("docs"))) {
    if (e.path().extension() == ".md") pages.push_back(e.path());
  }
  ASSERT_GE(pages.size(), 5u);
  const std::regex link(R"(\]\(([^)#\s]+)(#[^)]*)?\))");
  for (const fs::path& page : pages) {
    const std::string text = slurp(page);
    for (auto m = std::sregex_iterator(text.begin(), text.end(), link); m != std::sregex_iterator(); ++m) {
      const std::string target = (*m)[1];
      if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0) continue;
      EXPECT_TRUE(fs::exists(page.parent_path() / target)) << page.filename() << " links to a missing " << target;
    }
    // Say what and why; tracker numbers mean nothing to a reader of a clone.
    EXPECT_FALSE(std::regex_search(text, std::regex(R"([Ii]ssues? #?[0-9])"))) << page << " names an issue number";
  }
}

}  // namespace
}  // namespace stplan::test
