// Fuzzes io::parseScenario: any byte string either parses or is refused with
// an InputError; nothing else may escape (a crash, a sanitizer report, a
// std::exception of another type). A scenario that parses is written back
// with scenarioToJson, which must parse again: the writer's output is a
// scenario file like any other.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "stplan/io/io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  stplan::planner::Scenario sc;
  try {
    sc = stplan::io::parseScenario(text);
  } catch (const stplan::io::InputError&) {
    return 0;  // refused with a message: the expected outcome for most inputs
  }
  const std::string written = stplan::io::scenarioToJson(sc);
  try {
    stplan::io::parseScenario(written);
  } catch (const stplan::io::InputError& e) {
    stplan::fuzz::fail("scenarioToJson output is re-readable", std::string(e.what()) + "\n" + written);
  }
  return 0;
}
