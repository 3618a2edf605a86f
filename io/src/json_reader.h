// A strict reader over nlohmann::json that knows the JSON path of every
// value, so that each error names the field: "obstacles[2].motion[1].duration".
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stplan/io/io.h"
#include "stplan/planner/vec.h"

namespace stplan::io::internal {

using nlohmann::json;

using ordered_json = nlohmann::ordered_json;

/// A vector as a JSON array of numbers.
ordered_json vecToJson(const planner::VecX& v);

/// Pretty JSON (two-space indent) with arrays of plain numbers kept on one
/// line, so that trajectory rows and points read as rows.
std::string dumpCompact(const ordered_json& value);

/// Parses text as JSON; InputError with line and column when it is not.
json parseJson(const std::string& text, const std::string& what);

class Node {
 public:
  Node(const json& value, std::string path) : value_(value), path_(std::move(path)) {}

  const json& value() const { return value_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& problem) const;
  /// Fails naming the member `key` (which need not exist).
  [[noreturn]] void failAt(const char* key, const std::string& problem) const;

  /// Requires an object whose keys are all in `allowed`.
  void expectObject(std::initializer_list<const char*> allowed) const;
  bool has(const char* key) const { return value_.contains(key); }
  Node at(const char* key) const;  ///< a required member
  Node at(std::size_t i) const;    ///< an array element

  double number() const;  ///< finite number
  std::string string() const;
  std::size_t arraySize(std::size_t min, std::size_t max = SIZE_MAX) const;
  planner::VecX vec(int dim) const;  ///< array of exactly `dim` finite numbers

 private:
  const json& value_;
  std::string path_;
};

/// Requires root.format == `expected`. Another stplan format gets a message
/// saying which file it is and which argument comes first.
void expectFormat(const Node& root, const std::string& expected);

}  // namespace stplan::io::internal
