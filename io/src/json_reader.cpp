#include "json_reader.h"

#include <cctype>
#include <cmath>
#include <set>

namespace stplan::io::internal {

namespace {

const char* typeName(const json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_null()) return "null";
  return "something else";
}

/// A SAX pass that knows the JSON path of the current value and refuses a
/// key named twice in one object (nlohmann::json would keep the last one
/// silently, so a file could say two things and mean one). A pass of its own:
/// nlohmann's callback parser rescans a container at every member's end,
/// which is quadratic in an array of 100,000 obstacles.
class DuplicateKeys : public nlohmann::json_sax<json> {
 public:
  bool null() override { return element(); }
  bool boolean(bool) override { return element(); }
  bool number_integer(number_integer_t) override { return element(); }
  bool number_unsigned(number_unsigned_t) override { return element(); }
  bool number_float(number_float_t, const string_t&) override { return element(); }
  bool string(string_t&) override { return element(); }
  bool binary(binary_t&) override { return element(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) throw InputError(path() + ": duplicate key (named twice in one object)");
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;  // syntax errors are the DOM parser's to report
  }

 private:
  struct Frame {
    bool array;
    std::size_t next;  // index of the array's next element
    std::string key;   // the object's current key
    std::set<std::string> keys;
  };

  bool element() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().next;
    return true;
  }
  bool open(bool array) {
    element();
    frames_.push_back({array, 0, {}, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array) p += "[" + std::to_string(f.next - 1) + "]";
      else p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }

  std::vector<Frame> frames_;
};

}  // namespace

ordered_json vecToJson(const planner::VecX& v) {
  ordered_json a = ordered_json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

std::string dumpCompact(const ordered_json& value) {
  const std::string text = value.dump(2);
  std::string out;
  out.reserve(text.size());
  auto numeric = [](char c) {
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
  };
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '"') {
      // A string (a key, a name) is copied as it is, brackets and all.
      std::size_t j = i + 1;
      while (j < text.size() && text[j] != '"') j += text[j] == '\\' ? 2 : 1;
      out.append(text, i, j + 1 - i);
      i = j + 1;
      continue;
    }
    if (text[i] == '[') {
      // Is everything up to the matching ']' numbers, commas and blanks?
      std::size_t j = i + 1;
      bool plain = false;
      while (j < text.size() && (numeric(text[j]) || text[j] == ',' || std::isspace(static_cast<unsigned char>(text[j])))) {
        plain = plain || numeric(text[j]);
        ++j;
      }
      if (plain && j < text.size() && text[j] == ']') {
        out += '[';
        bool space = false;
        for (std::size_t k = i + 1; k < j; ++k) {
          const char c = text[k];
          if (std::isspace(static_cast<unsigned char>(c))) continue;
          if (space) out += ' ';
          space = false;
          out += c;
          if (c == ',') space = true;
        }
        out += ']';
        i = j + 1;
        continue;
      }
    }
    out += text[i++];
  }
  return out + "\n";
}

json parseJson(const std::string& text, const std::string& what) {
  // Depth and size are checked by a cheap scan first so that a deeply nested
  // or huge document never reaches the recursive, allocating parser.
  int depth = 0, worst = 0;
  std::size_t values = 1;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') worst = std::max(worst, ++depth), ++values;
    else if (c == ']' || c == '}') --depth;
    else if (c == ',') ++values;
  }
  // Every value but the first follows a comma or opens a container: a bound
  // on the values the parser would build, checked before it builds any.
  if (values > Limits::kMaxValues) {
    throw InputError(what + ": more than " + std::to_string(Limits::kMaxValues) + " JSON values");
  }
  if (worst > Limits::kMaxDepth) {
    throw InputError(what + ": nested deeper than " + std::to_string(Limits::kMaxDepth) + " levels");
  }
  try {
    json doc = json::parse(text);
    DuplicateKeys duplicates;
    json::sax_parse(text, &duplicates);
    return doc;
  } catch (const json::parse_error& e) {
    std::size_t line = 1, column = 1;
    const std::size_t end = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string msg = e.what();
    const auto pos = msg.find("syntax error");
    if (pos != std::string::npos) msg = msg.substr(pos);
    throw InputError(what + ": invalid JSON at line " + std::to_string(line) + ", column " +
                     std::to_string(column) + ": " + msg);
  } catch (const json::exception& e) {
    // Number overflow (1e999): not a finite number.
    std::string msg = e.what();
    const auto pos = msg.find("] ");
    if (pos != std::string::npos) msg = msg.substr(pos + 2);
    throw InputError(what + ": invalid JSON: " + msg + " (numbers must be finite)");
  }
}

void Node::fail(const std::string& problem) const {
  throw InputError((path_.empty() ? std::string("(document)") : path_) + ": " + problem);
}

void Node::expectObject(std::initializer_list<const char*> allowed) const {
  if (!value_.is_object()) fail(std::string("must be an object, not ") + typeName(value_));
  for (const auto& item : value_.items()) {
    bool known = false;
    for (const char* k : allowed) known = known || item.key() == k;
    if (!known) {
      std::string keys;
      for (const char* k : allowed) keys += std::string(keys.empty() ? "" : ", ") + k;
      Node(item.value(), path_.empty() ? item.key() : path_ + "." + item.key())
          .fail("unknown key (allowed here: " + keys + ")");
    }
  }
}

void Node::failAt(const char* key, const std::string& problem) const {
  Node(value_, path_.empty() ? key : path_ + "." + key).fail(problem);
}

Node Node::at(const char* key) const {
  if (!value_.contains(key)) failAt(key, "missing");
  return Node(value_.at(key), path_.empty() ? key : path_ + "." + key);
}

Node Node::at(std::size_t i) const {
  return Node(value_.at(i), path_ + "[" + std::to_string(i) + "]");
}

double Node::number() const {
  if (!value_.is_number()) fail(std::string("must be a number, not ") + typeName(value_));
  const double v = value_.get<double>();
  if (!std::isfinite(v)) fail("must be finite");
  return v;
}

std::string Node::string() const {
  if (!value_.is_string()) fail(std::string("must be a string, not ") + typeName(value_));
  return value_.get<std::string>();
}

std::size_t Node::arraySize(std::size_t min, std::size_t max) const {
  if (!value_.is_array()) fail(std::string("must be an array, not ") + typeName(value_));
  const std::size_t n = value_.size();
  if (n < min) fail("must have at least " + std::to_string(min) + " entries, has " + std::to_string(n));
  if (n > max) fail("must have at most " + std::to_string(max) + " entries, has " + std::to_string(n));
  return n;
}

planner::VecX Node::vec(int dim) const {
  if (!value_.is_array()) fail(std::string("must be an array of numbers, not ") + typeName(value_));
  if (static_cast<int>(value_.size()) != dim) {
    fail("must have " + std::to_string(dim) + " entries (the workspace dimension), has " +
         std::to_string(value_.size()));
  }
  planner::VecX v(dim);
  for (int i = 0; i < dim; ++i) v[i] = at(static_cast<std::size_t>(i)).number();
  return v;
}

void expectFormat(const Node& root, const std::string& expected) {
  const Node format = root.at("format");
  const std::string got = format.string();
  if (got == expected) return;
  static const char* const kNames[][2] = {{"stplan-scenario/1", "a scenario file"},
                                          {"stplan-plan/1", "a plan file"},
                                          {"stplan-validation/1", "a validation report"}};
  for (const auto& [name, what] : kNames) {
    if (got == name) {
      format.fail("this is " + std::string(what) + " (\"" + got + "\"), not " +
                  (expected == "stplan-plan/1" ? "a plan" : "a scenario") +
                  "; the scenario comes first, then the plan (stplan check SCENARIO PLAN)");
    }
  }
  format.fail("must be \"" + expected + "\", not \"" + got + "\"");
}

}  // namespace stplan::io::internal
