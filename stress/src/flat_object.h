// The top-level fields of one JSON object read straight from the text
// (nlohmann's SAX parser), without building a document: a results.jsonl
// line is read a million times in a merge, and the document's allocations
// were most of that time.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace stplan::stress::internal {

struct FlatValue {
  enum class Kind { kMissing, kNull, kBool, kInteger, kUnsigned, kFloat, kString, kNested };
  Kind kind = Kind::kMissing;
  bool boolean = false;
  long long integer = 0;            ///< kInteger (negative whole numbers)
  unsigned long long unsigned_ = 0; ///< kUnsigned (whole numbers >= 0)
  double number = 0;                ///< every number kind
  std::string text;                 ///< kString

  bool isNumber() const { return kind == Kind::kInteger || kind == Kind::kUnsigned || kind == Kind::kFloat; }
  bool isWhole() const { return kind == Kind::kInteger || kind == Kind::kUnsigned; }
};

/// The values of `keys` (kMissing when absent; kNested for an object or an
/// array) in the object `text`. Other keys are skipped. Returns "" or what
/// is wrong: not JSON (with the parser's message), or not an object.
std::string readFlatObject(const std::string& text, const std::vector<std::string_view>& keys,
                           std::vector<FlatValue>& values);

}  // namespace stplan::stress::internal
