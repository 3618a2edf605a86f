// Shared by the fuzz targets: a loud abort that names the broken property,
// so that a finding reads as a sentence in the libFuzzer log.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace stplan::fuzz {

[[noreturn]] inline void fail(const char* property, const std::string& detail) {
  std::fprintf(stderr, "FUZZ PROPERTY BROKEN: %s\n%s\n", property, detail.c_str());
  std::abort();
}

/// The (scenario, plan) pair format of fuzz_check: the two JSON texts split
/// at the first separator line. JSON never needs this line, so a seed is
/// simply the two files joined.
inline constexpr const char* kPairSeparator = "\n----\n";

}  // namespace stplan::fuzz
