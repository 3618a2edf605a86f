#include "option_checks.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace stplan::cli {

namespace {

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

/// The whole string as a finite double, or nothing.
bool parseNumber(const std::string& s, double& out) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

CLI::Validator numberCheck(bool (*ok)(double), const std::string& allowed) {
  return CLI::Validator(
      [ok, allowed](std::string& s) {
        double v = 0;
        return parseNumber(s, v) && ok(v) ? std::string() : "must be " + allowed + ", not " + inQuotes(s);
      },
      "", allowed);
}

}  // namespace

CLI::Validator positiveNumber() {
  return numberCheck([](double v) { return v > 0.0; }, "a number > 0");
}

CLI::Validator nonNegativeNumber() {
  return numberCheck([](double v) { return v >= 0.0; }, "a number >= 0");
}

CLI::Validator integerIn(std::int64_t lo, std::int64_t hi) {
  const std::string allowed = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, allowed](std::string& s) {
        std::int64_t v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        const bool ok = ec == std::errc() && end == s.data() + s.size() && v >= lo && v <= hi;
        return ok ? std::string() : "must be " + allowed + ", not " + inQuotes(s);
      },
      "", allowed);
}

CLI::Validator unsignedInteger() {
  const std::string allowed = "an integer from 0 to " + std::to_string(UINT64_MAX);
  return CLI::Validator(
      [allowed](std::string& s) {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        const bool ok = ec == std::errc() && end == s.data() + s.size();
        return ok ? std::string() : "must be " + allowed + ", not " + inQuotes(s);
      },
      "", allowed);
}

CLI::Validator oneOf(const std::vector<std::string>& choices) {
  std::string allowed;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    allowed += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  }
  return CLI::Validator(
      [choices, allowed](std::string& s) {
        for (const std::string& c : choices) {
          if (s == c) return std::string();
        }
        return "must be " + allowed + ", not " + inQuotes(s);
      },
      "", "one of " + allowed);
}

std::string nearestName(const std::string& name, const std::vector<std::string>& names) {
  // Levenshtein distance; "close" is at most a third of the name (at least 2:
  // a swap of two letters).
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diagonal = up;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const std::string& n : names) {
    const std::size_t d = distance(name, n);
    if (d < best_d) best = n, best_d = d;
  }
  return best;
}

}  // namespace stplan::cli
