// Same input, same options: byte-identical files from `stplan plan` and
// `stplan check -o`, apart from the plan's stats keys ending in
// "_seconds" (wall-clock figures), which are cut before comparing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "test_util.h"

namespace stplan {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Determinism, CliPlanAndCheckFiles) {
  const auto dir = test::tempDir("determinism_cli");
  const std::string sc = test::sourcePath("scenarios/wait.json");
  std::string plans[2], reports[2];
  for (int i = 0; i < 2; ++i) {
    const auto p = dir / ("plan" + std::to_string(i) + ".json");
    const auto r = dir / ("report" + std::to_string(i) + ".json");
    ASSERT_EQ(test::runStplan("plan " + sc + " -o " + p.string()).status, 0);
    ASSERT_EQ(test::runStplan("check " + sc + " " + p.string() + " -o " + r.string()).status, 0);
    // One stats key per line (dumpCompact), so the wall-clock lines can be cut.
    plans[i] = std::regex_replace(slurp(p), std::regex(R"(\n *"[a-z_]*_seconds": [^\n]*)"), "");
    reports[i] = slurp(r);
  }
  EXPECT_NE(plans[0].find("\"trajectory\""), std::string::npos);
  EXPECT_EQ(plans[0], plans[1]);
  EXPECT_EQ(reports[0], reports[1]);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stplan
