#include "atomic_file.h"

#include <unistd.h>

#include "stplan/io/io.h"

namespace stplan::stress::internal {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())), file_(std::fopen(tmp_.c_str(), "wb")) {
  if (!file_) throw io::InputError(path_ + ": cannot write");
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
}

AtomicFile::~AtomicFile() {
  if (!file_) return;
  std::fclose(file_);
  ::unlink(tmp_.c_str());
}

void AtomicFile::write(std::string_view text) { std::fwrite(text.data(), 1, text.size(), file_); }

void AtomicFile::commit() {
  const bool written = std::fflush(file_) == 0 && !std::ferror(file_) && ::fsync(::fileno(file_)) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!written || !closed || ::rename(tmp_.c_str(), path_.c_str()) != 0) {
    ::unlink(tmp_.c_str());
    throw io::InputError(path_ + ": write failed (disk full?)");
  }
}

}  // namespace stplan::stress::internal
