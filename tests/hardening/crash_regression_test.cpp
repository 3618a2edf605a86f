// Every input that ever made a fuzz target fail is replayed here through the
// very same harness (fuzz/*.cpp, compiled into this test with its entry point
// renamed), so a fixed finding stays fixed without clang or libFuzzer:
// tests/data/crashes/<target>/*. Inputs of findings still open in code owned
// by others live in tests/data/crashes/open/<target>/ and are replayed by a
// DISABLED_ test until fixed (then they move up one folder). The seed
// corpora are replayed too, which keeps the harnesses building and passing.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "stplan/io/io.h"
#include "test_util.h"

extern "C" int stplanFuzzScenario(const std::uint8_t* data, std::size_t size);
extern "C" int stplanFuzzPlan(const std::uint8_t* data, std::size_t size);
extern "C" int stplanFuzzCheck(const std::uint8_t* data, std::size_t size);
extern "C" int stplanFuzzPlanner(const std::uint8_t* data, std::size_t size);

namespace stplan {
namespace {

namespace fs = std::filesystem;
using Harness = int (*)(const std::uint8_t*, std::size_t);

struct Target {
  const char* name;
  Harness run;
};
const Target kTargets[] = {{"fuzz_scenario", stplanFuzzScenario},
                           {"fuzz_plan", stplanFuzzPlan},
                           {"fuzz_check", stplanFuzzCheck},
                           {"fuzz_planner", stplanFuzzPlanner}};

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file()) out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Runs each file through its target's harness; a broken property aborts
/// (the whole test fails, naming the file in the trace). Returns the count.
std::size_t replay(const fs::path& root) {
  std::size_t n = 0;
  for (const Target& t : kTargets) {
    for (const fs::path& f : filesIn(root / t.name)) {
      std::ifstream in(f, std::ios::binary);
      std::stringstream s;
      s << in.rdbuf();
      const std::string bytes = s.str();
      std::fprintf(stderr, "replaying %s\n", f.string().c_str());
      EXPECT_EQ(t.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0) << f;
      ++n;
    }
  }
  return n;
}

TEST(CrashRegression, EveryPastFindingIsHandled) {
  const std::size_t n = replay(test::sourcePath("tests/data/crashes"));
  if (n == 0) GTEST_SKIP() << "no fixed findings recorded yet";
}

TEST(CrashRegression, SeedCorporaPassTheHarnesses) {
  EXPECT_GE(replay(test::sourcePath("fuzz/corpus")), 20u);
}

}  // namespace
}  // namespace stplan
