#include "stplan/sim/junit.h"

#include <cstdio>
#include <sstream>

namespace stplan::sim {

std::string xmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (c < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') break;  // not allowed in XML 1.0
        out += ch;
    }
  }
  return out;
}

namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

}  // namespace

std::string junitXml(const std::string& suite_name, const std::vector<JUnitCase>& cases) {
  int failures = 0;
  double total = 0.0;
  for (const JUnitCase& c : cases) {
    failures += c.failed ? 1 : 0;
    total += c.time_s;
  }
  const std::string head = "name=\"" + xmlEscape(suite_name) + "\" tests=\"" + std::to_string(cases.size()) +
                           "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\" time=\"" +
                           seconds(total) + "\"";
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites " << head << ">\n";
  x << "  <testsuite " << head << " skipped=\"0\">\n";
  for (const JUnitCase& c : cases) {
    x << "    <testcase classname=\"" << xmlEscape(c.classname) << "\" name=\"" << xmlEscape(c.name)
      << "\" time=\"" << seconds(c.time_s) << "\"";
    if (!c.failed && c.details.empty()) {
      x << "/>\n";
      continue;
    }
    x << ">\n";
    if (c.failed) {
      x << "      <failure type=\"" << xmlEscape(c.failure_type) << "\" message=\"" << xmlEscape(c.failure_message)
        << "\">" << xmlEscape(c.details) << "</failure>\n";
    } else {
      x << "      <system-out>" << xmlEscape(c.details) << "</system-out>\n";
    }
    x << "    </testcase>\n";
  }
  x << "  </testsuite>\n";
  x << "</testsuites>\n";
  return x.str();
}

}  // namespace stplan::sim
