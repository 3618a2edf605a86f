// JUnit XML for CI systems (the de-facto schema read by Jenkins, GitLab and
// GitHub test reporters): one <testsuite> of <testcase>s.
#pragma once

#include <string>
#include <vector>

namespace stplan::sim {

struct JUnitCase {
  std::string name;        ///< e.g. the scenario name
  std::string classname;   ///< e.g. "stplan.validate"
  double time_s = 0.0;     ///< wall-clock seconds
  bool failed = false;
  std::string failure_type;     ///< e.g. "collision", "invalid", "no_plan"
  std::string failure_message;  ///< one line (the first contact)
  std::string details;          ///< free text inside <failure> or <system-out>
};

/// A complete XML document (declaration, <testsuites>, one <testsuite>).
std::string junitXml(const std::string& suite_name, const std::vector<JUnitCase>& cases);

/// `text` with &, <, >, " and ' escaped and characters XML 1.0 forbids
/// (control characters other than tab, newline, carriage return) dropped.
std::string xmlEscape(const std::string& text);

}  // namespace stplan::sim
