// Fuzzes io::parsePlan in 2D and 3D: a byte string parses or is refused
// with an InputError. A parsed plan written with planToJson must read back
// to the same plan: planToJson(parse(planToJson(p))) == planToJson(p)
// (numbers are written with round-trip precision).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "stplan/io/io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (int dim : {2, 3}) {
    stplan::planner::Plan plan;
    try {
      plan = stplan::io::parsePlan(text, dim);
    } catch (const stplan::io::InputError&) {
      continue;
    }
    const std::string once = stplan::io::planToJson(plan);
    std::string twice;
    try {
      twice = stplan::io::planToJson(stplan::io::parsePlan(once, dim));
    } catch (const stplan::io::InputError& e) {
      stplan::fuzz::fail("planToJson output is re-readable", std::string(e.what()) + "\n" + once);
    }
    if (once != twice) stplan::fuzz::fail("plan round trip is exact", once + "\n---- became ----\n" + twice);
  }
  return 0;
}
