// What the stress CLI tests read back: whole files, summaries and result
// lines as JSON, and JSON without its wall-clock figures.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stplan::test {

inline std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The value without wall-clock figures (keys ending in "_seconds").
inline nlohmann::json withoutSeconds(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [k, v] : j.items()) {
      if (k.size() < 8 || k.compare(k.size() - 8, 8, "_seconds") != 0) out[k] = withoutSeconds(v);
    }
    return out;
  }
  if (j.is_array()) {
    for (auto& v : j) v = withoutSeconds(v);
  }
  return j;
}

inline std::vector<nlohmann::json> resultLines(const std::filesystem::path& dir) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(dir / "results.jsonl");
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

inline nlohmann::json summaryOf(const std::filesystem::path& dir) {
  return nlohmann::json::parse(readAll(dir / "summary.json"));
}

}  // namespace stplan::test
