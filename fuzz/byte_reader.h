// Decodes fuzz bytes into small integers and booleans, front to back; an
// exhausted input reads as zeros. Used instead of libFuzzer's
// FuzzedDataProvider so that the targets also compile with GCC, where
// tests/hardening replays the inputs that once crashed them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace stplan::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  /// An integer in [lo, hi] (hi - lo < 2^16), from two bytes.
  int intIn(int lo, int hi) {
    const unsigned raw = (unsigned{byte()} << 8) | byte();
    return lo + static_cast<int>(raw % static_cast<unsigned>(hi - lo + 1));
  }
  bool flag() { return byte() & 1u; }

 private:
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace stplan::fuzz
