// Shared helpers for the tests: scenarios from JSON text, files, the CLI.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "stplan/io/io.h"
#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"

namespace stplan::test {

inline planner::VecX vec(std::initializer_list<double> values) {
  planner::VecX v(static_cast<int>(values.size()));
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

inline planner::Trajectory traj(std::initializer_list<std::initializer_list<double>> rows) {
  planner::Trajectory t;
  for (const auto& row : rows) {
    planner::VecX r = vec(row);
    t.push_back({r[0], r.tail(r.size() - 1)});
  }
  return t;
}

inline std::string sourcePath(const std::string& relative) {
  return std::string(STPLAN_SOURCE_DIR) + "/" + relative;
}

/// A fresh empty folder under the build tree's temp area.
inline std::filesystem::path tempDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("stplan_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

struct RunResult {
  int status = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs a shell command line (stderr joins stdout).
inline RunResult runCommand(const std::string& command_line) {
  const std::string cmd = command_line + " 2>&1";
  RunResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int raw = ::pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return r;
}

/// Runs the stplan executable with `args` (a shell fragment).
inline RunResult runStplan(const std::string& args) { return runCommand(std::string(STPLAN_BINARY) + " " + args); }

/// A 2D scenario with the given obstacles JSON array (text), point robot,
/// vmax 1 unless `robot_extra` gives one (a key may appear only once).
inline std::string scenario2d(const std::string& obstacles, const std::string& robot_extra = "",
                              const std::string& start = "[0, 0]", const std::string& goal = "[10, 0]") {
  const std::string vmax = robot_extra.find("\"vmax\"") == std::string::npos ? R"(, "vmax": 1.0)" : "";
  return R"({"format": "stplan-scenario/1", "name": "t",
    "workspace": {"min": [-20, -20], "max": [20, 20]},
    "robot": {"start": )" + start + R"(, "goal": )" + goal + vmax + robot_extra + R"(},
    "obstacles": )" + obstacles + "}";
}

}  // namespace stplan::test
