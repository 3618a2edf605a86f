// Reading inputs and writing outputs: files, "-" for stdin and stdout.
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fcntl.h>
#include <unistd.h>

#include "stplan/io/io.h"

namespace stplan::io {

namespace {

std::string tooLarge(const std::string& what) {
  return what + ": larger than " + std::to_string(Limits::kMaxFileBytes >> 20) + " MiB";
}

/// A stream without a size (standard input, a pipe), refused as soon as it
/// passes the file size limit.
std::string readStream(std::istream& in, const std::string& what) {
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > Limits::kMaxFileBytes) throw InputError(tooLarge(what));
  }
  if (in.bad()) throw InputError(what + ": cannot read");
  return text;
}

/// What a non-regular file is, for the refusal.
const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/// The file a write to `path` must replace: `path` itself, or where its
/// chain of symbolic links ends (so that the link stays a link). Refuses
/// anything but a regular file or a new name.
std::string writeTarget(const std::string& path) {
  namespace fs = std::filesystem;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) {
      throw InputError(path + ": is " + kindOf(st.st_mode) +
                       ", not a regular file (output files are written whole and renamed into place; "
                       "-o - writes to standard output)");
    }
    std::error_code ec;
    const fs::path real = fs::canonical(path, ec);
    return ec ? path : real.string();
  }
  // Nothing there, or a dangling link: follow the links to the name to create.
  fs::path p(path);
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p.string();
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) break;
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  throw InputError(path + ": too many levels of symbolic links");
}

void writeAll(int fd, const std::string& contents, const std::string& what) {
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(what + ": write failed (" + std::strerror(errno) + ")");
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string readFile(const std::string& path) {
  if (path == "-") return readStream(std::cin, "-");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) {
    // A pipe or a device (e.g. <(...) or /dev/stdin): read it as a stream.
    in.clear();
    return readStream(in, path);
  }
  if (static_cast<std::size_t>(size) > Limits::kMaxFileBytes) throw InputError(tooLarge(path));
  in.seekg(0);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), size);
  if (!in) throw InputError(path + ": cannot read");
  return text;
}

void writeFileAtomic(const std::string& path, const std::string& contents) {
  if (path == "-") {
    std::cout.flush();  // anything already printed comes first
    writeAll(STDOUT_FILENO, contents, "-");
    return;
  }
  namespace fs = std::filesystem;
  const std::string real = writeTarget(path);
  const fs::path target(real);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  const std::string tmp = real + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
  try {
    writeAll(fd, contents, path);
  } catch (const InputError&) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::fsync(fd);
  ::close(fd);
  if (::rename(tmp.c_str(), real.c_str()) != 0) {
    ::unlink(tmp.c_str());
    throw InputError(path + ": cannot rename the temporary file into place");
  }
}

}  // namespace stplan::io
