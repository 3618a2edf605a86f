#include "flat_object.h"

#include <nlohmann/json.hpp>

namespace stplan::stress::internal {

namespace {

using json = nlohmann::json;

class Reader final : public nlohmann::json_sax<json> {
 public:
  Reader(const std::vector<std::string_view>& keys, std::vector<FlatValue>& values) : keys_(keys), values_(values) {}

  bool null() override { return set(FlatValue::Kind::kNull); }
  bool boolean(bool v) override {
    if (FlatValue* f = target()) f->boolean = v;
    return set(FlatValue::Kind::kBool);
  }
  bool number_integer(number_integer_t v) override {
    if (FlatValue* f = target()) {
      f->integer = v;
      f->number = static_cast<double>(v);
    }
    return set(FlatValue::Kind::kInteger);
  }
  bool number_unsigned(number_unsigned_t v) override {
    if (FlatValue* f = target()) {
      f->unsigned_ = v;
      f->integer = static_cast<long long>(v);
      f->number = static_cast<double>(v);
    }
    return set(FlatValue::Kind::kUnsigned);
  }
  bool number_float(number_float_t v, const string_t&) override {
    if (FlatValue* f = target()) f->number = v;
    return set(FlatValue::Kind::kFloat);
  }
  bool string(string_t& v) override {
    if (FlatValue* f = target()) f->text = std::move(v);
    return set(FlatValue::Kind::kString);
  }
  bool binary(binary_t&) override { return set(FlatValue::Kind::kNested); }
  bool start_object(std::size_t) override { return open(); }
  bool start_array(std::size_t) override {
    if (depth_ == 0) not_object_ = true;
    return open();
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    if (depth_ == 1) {
      current_ = -1;
      for (std::size_t i = 0; i < keys_.size(); ++i) {
        if (keys_[i] == k) current_ = static_cast<int>(i);
      }
    }
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    error_ = std::string("not a JSON line (") + e.what() + ")";
    return false;
  }

  std::string error() const {
    if (!error_.empty()) return error_;
    return not_object_ || !seen_object_ ? "expected a JSON object" : "";
  }

 private:
  /// The field a value at this point belongs to (a top-level key asked for).
  FlatValue* target() { return depth_ == 1 && current_ >= 0 ? &values_[static_cast<std::size_t>(current_)] : nullptr; }
  bool set(FlatValue::Kind kind) {
    if (depth_ == 0) not_object_ = true;
    if (FlatValue* f = target()) f->kind = kind;
    return true;
  }
  bool open() {
    if (depth_ == 0) seen_object_ = true;
    if (FlatValue* f = target()) f->kind = FlatValue::Kind::kNested;
    ++depth_;
    return true;
  }
  bool close() {
    --depth_;
    return true;
  }

  const std::vector<std::string_view>& keys_;
  std::vector<FlatValue>& values_;
  int depth_ = 0, current_ = -1;
  bool seen_object_ = false, not_object_ = false;
  std::string error_;
};

}  // namespace

std::string readFlatObject(const std::string& text, const std::vector<std::string_view>& keys,
                           std::vector<FlatValue>& values) {
  values.assign(keys.size(), FlatValue{});
  Reader reader(keys, values);
  json::sax_parse(text, &reader);
  return reader.error();
}

}  // namespace stplan::stress::internal
