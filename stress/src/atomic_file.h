// A file written in pieces (results.jsonl of a merge, a line at a time)
// that readers only ever see whole: it goes to a temporary next to the
// target and is renamed into place by commit(). Dropped without commit (an
// error on the way), the temporary is removed and the target left as it was.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace stplan::stress::internal {

class AtomicFile {
 public:
  /// io::InputError naming `path` when the temporary cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view text);
  /// Flushes, syncs and renames into place; io::InputError when any fails.
  void commit();

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
};

}  // namespace stplan::stress::internal
