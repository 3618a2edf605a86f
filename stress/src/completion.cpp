#include "stplan/stress/completion.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "stplan/io/io.h"

namespace stplan::stress {

namespace fs = std::filesystem;

void markComplete(const std::string& dir, const std::string& shard, long results) {
  const nlohmann::ordered_json j{{"format", "stplan-stress-complete/1"},
                                 {"shard", shard},
                                 {"results", results},
                                 {"results_bytes", fs::file_size(fs::path(dir) / "results.jsonl")}};
  io::writeFileAtomic((fs::path(dir) / kCompletionFile).string(), j.dump(2) + "\n");
}

std::optional<Completion> readCompletion(const std::string& dir) {
  const fs::path path = fs::path(dir) / kCompletionFile;
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const std::string where = path.string();
  try {
    const nlohmann::json j = nlohmann::json::parse(io::readFile(where));
    if (j.value("format", "") != "stplan-stress-complete/1") {
      throw io::InputError(where + ": format: expected \"stplan-stress-complete/1\"");
    }
    Completion c;
    c.shard = j.at("shard").get<std::string>();
    c.results = j.at("results").get<long>();
    c.results_bytes = j.at("results_bytes").get<std::uintmax_t>();
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(where + ": not a completion marker (" + std::string(e.what()) + ")");
  }
}

}  // namespace stplan::stress
