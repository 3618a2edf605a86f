#include "stplan/stress/options.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "stplan/io/io.h"

namespace stplan::stress {

namespace {

constexpr int kMaxObstacles = 10000;  // the generator's and the CLI's limit

/// A whole number of the full text, or nothing.
bool parseLong(const std::string& text, long& value) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

std::string trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

/// Shortest text that reads back as the same double, so that a printed
/// command regenerates the field bit for bit.
std::string number(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::to_string(v);
}

std::string shapesLabel(const fields::FieldOptions& f) {
  if (f.boxes && f.polygons) return "box,polygon";
  return f.polygons ? "polygon" : "box";
}

/// The generator options every subcommand spells the same way.
std::string fieldArgs(const fields::FieldOptions& f) {
  std::ostringstream s;
  s << " --pieces " << f.max_pieces << " --shapes " << shapesLabel(f) << " --speed-ratio " << number(f.speed_ratio)
    << " --size " << number(f.min_size) << " " << number(f.max_size) << " --workspace " << number(f.workspace)
    << " --vmax " << number(f.vmax) << " --radius " << number(f.radius) << " --safety-margin "
    << number(f.safety_margin);
  return s.str();
}

}  // namespace

std::string formatNumber(double v) { return number(v); }

std::string shellQuote(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                             "0123456789_./:=+,@%-") == std::string::npos;
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

fields::FieldOptions defaultStressField() {
  fields::FieldOptions f;
  f.safety_margin = 0.02;
  return f;
}

std::vector<int> parseObstacleList(const std::string& text, const std::string& option) {
  auto bad = [&](const std::string& why) {
    return io::InputError(option + ": " + why + " (got \"" + text + "\"; e.g. 20, 5,10,20 or 3..20)");
  };
  std::vector<int> out;
  std::stringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ',')) {
    part = trim(part);
    std::size_t sep = part.find("..");
    std::size_t sep_len = 2;
    if (sep == std::string::npos && part.size() > 1) {
      sep = part.find('-', 1);  // not a leading minus sign
      sep_len = 1;
    }
    long lo = 0, hi = 0;
    if (sep == std::string::npos) {
      if (!parseLong(part, lo)) throw bad("\"" + part + "\" is not a whole number");
      hi = lo;
    } else if (!parseLong(trim(part.substr(0, sep)), lo) || !parseLong(trim(part.substr(sep + sep_len)), hi)) {
      throw bad("\"" + part + "\" is not a range A..B of whole numbers");
    }
    if (lo < 0 || hi > kMaxObstacles) throw bad("counts must be within 0.." + std::to_string(kMaxObstacles));
    if (lo > hi) throw bad("range \"" + part + "\" runs backwards");
    for (long n = lo; n <= hi; ++n) out.push_back(static_cast<int>(n));
  }
  if (out.empty()) throw bad("needs at least one obstacle count");
  return out;
}

Shard parseShard(const std::string& text, const std::string& option) {
  const std::size_t slash = text.find('/');
  long i = 0, n = 0;
  if (slash == std::string::npos || !parseLong(text.substr(0, slash), i) || !parseLong(text.substr(slash + 1), n)) {
    throw io::InputError(option + ": expected i/n, e.g. 0/4 (got \"" + text + "\")");
  }
  if (n < 1 || n > 1000000) throw io::InputError(option + ": shard count n must be within 1..1000000 (got " + text + ")");
  if (i < 0 || i >= n) throw io::InputError(option + ": shard index i must be within 0..n-1 (got " + text + ")");
  return {static_cast<int>(i), static_cast<int>(n)};
}

std::string shardLabel(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

std::string obstacleListLabel(const std::vector<int>& obstacles) {
  std::string out;
  for (std::size_t i = 0; i < obstacles.size();) {
    std::size_t j = i;
    while (j + 1 < obstacles.size() && obstacles[j + 1] == obstacles[j] + 1) ++j;
    if (!out.empty()) out += ",";
    // Runs of three or more read better as ranges; two stay a list.
    if (j >= i + 2) {
      out += std::to_string(obstacles[i]) + ".." + std::to_string(obstacles[j]);
      i = j + 1;
    } else {
      out += std::to_string(obstacles[i]);
      ++i;
    }
  }
  return out;
}

void validate(const StressOptions& o) {
  const fields::FieldOptions& f = o.field;
  auto finite = [](double v) { return std::isfinite(v); };
  if (o.count < 1) throw io::InputError("--count: must be >= 1 (got " + std::to_string(o.count) + ")");
  if (o.count > 100000000) throw io::InputError("--count: at most 100000000 scenarios per run");
  // Seeds seed .. seed + count - 1 must not wrap around.
  if (o.seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(o.count)) {
    throw io::InputError("--seed: seed + count overflows a 64-bit seed");
  }
  if (o.obstacles.empty()) throw io::InputError("--obstacles: needs at least one obstacle count");
  for (int n : o.obstacles) {
    if (n < 0 || n > kMaxObstacles) throw io::InputError("--obstacles: counts must be within 0..10000");
  }
  if (f.max_pieces < 1 || f.max_pieces > 1000) throw io::InputError("--pieces: must be within 1..1000");
  if (!f.boxes && !f.polygons) throw io::InputError("--shapes: needs box, polygon or box,polygon");
  if (!(f.speed_ratio >= 0.0) || !finite(f.speed_ratio)) throw io::InputError("--speed-ratio: must be >= 0 and finite");
  if (!(f.min_size > 0.0) || !(f.max_size >= f.min_size) || !finite(f.max_size)) {
    throw io::InputError("--size: needs 0 < MIN <= MAX, finite");
  }
  if (!(f.workspace > 0.0) || !finite(f.workspace)) throw io::InputError("--workspace: must be > 0 m and finite");
  if (!(f.vmax > 0.0) || !finite(f.vmax)) throw io::InputError("--vmax: must be > 0 m/s and finite");
  if (!(f.radius >= 0.0) || !finite(f.radius)) throw io::InputError("--radius: must be >= 0 m and finite");
  if (!(f.safety_margin >= 0.0) || !finite(f.safety_margin)) {
    throw io::InputError("--safety-margin: must be >= 0 m and finite");
  }
  if (!(o.time_limit_s > 0.0) || !finite(o.time_limit_s)) throw io::InputError("--time-limit: must be > 0 s and finite");
  if (o.node_limit < 1) throw io::InputError("--node-limit: must be >= 1");
  if (!(o.dt > 0.0) || !finite(o.dt)) throw io::InputError("--dt: must be > 0 s and finite");
  if (o.shard.count < 1 || o.shard.index < 0 || o.shard.index >= o.shard.count) {
    throw io::InputError("--shard: shard index i must be within 0..n-1");
  }
}

std::string firstDifference(const StressOptions& a, const StressOptions& b) {
  const fields::FieldOptions &f = a.field, &g = b.field;
  if (a.seed != b.seed) return "seed";
  if (a.count != b.count) return "count";
  if (a.obstacles != b.obstacles) return "obstacles";
  if (f.max_pieces != g.max_pieces) return "pieces";
  if (f.boxes != g.boxes || f.polygons != g.polygons) return "shapes";
  if (f.speed_ratio != g.speed_ratio) return "speed_ratio";
  if (f.min_size != g.min_size || f.max_size != g.max_size) return "size";
  if (f.workspace != g.workspace) return "workspace";
  if (f.vmax != g.vmax) return "vmax";
  if (f.radius != g.radius) return "radius";
  if (f.safety_margin != g.safety_margin) return "safety_margin";
  if (a.time_limit_s != b.time_limit_s) return "time_limit_s";
  if (a.node_limit != b.node_limit) return "node_limit";
  if (a.dt != b.dt) return "dt";
  return "";
}

std::vector<long> shardIndices(const StressOptions& o) {
  std::vector<long> out;
  for (long k = o.shard.index; k < o.count; k += o.shard.count) out.push_back(k);
  return out;
}

fields::FieldOptions fieldFor(const StressOptions& o, long index) {
  fields::FieldOptions f = o.field;
  f.seed = o.seed + static_cast<std::uint64_t>(index);
  f.obstacles = o.obstacles[static_cast<std::size_t>(index) % o.obstacles.size()];
  return f;
}

std::string runCommand(const StressOptions& o, const std::string& out_dir) {
  std::ostringstream s;
  s << "stplan stress --count " << o.count << " --seed " << o.seed << " --obstacles " << obstacleListLabel(o.obstacles)
    << fieldArgs(o.field) << " --time-limit " << number(o.time_limit_s) << " --node-limit " << o.node_limit
    << " --dt " << number(o.dt);
  if (o.shard.count > 1) s << " --shard " << shardLabel(o.shard);
  s << " -o " << shellQuote(out_dir);
  return s.str();
}

std::string reproduceStressCommand(const StressOptions& o, long index, const std::string& out_dir) {
  const fields::FieldOptions f = fieldFor(o, index);
  std::ostringstream s;
  s << "stplan stress --count 1 --seed " << f.seed << " --obstacles " << f.obstacles << fieldArgs(f)
    << " --time-limit " << number(o.time_limit_s) << " --node-limit " << o.node_limit << " --dt " << number(o.dt)
    << " --jobs 1 -o " << shellQuote(out_dir);
  return s.str();
}

std::string generateCommand(const StressOptions& o, long index, const std::string& scenario_file) {
  const fields::FieldOptions f = fieldFor(o, index);
  std::ostringstream s;
  s << "stplan generate --seed " << f.seed << " --obstacles " << f.obstacles << fieldArgs(f) << " -o "
    << shellQuote(scenario_file);
  return s.str();
}

}  // namespace stplan::stress
