// Output files: written whole through a temporary file and a rename; a
// symbolic link is followed, a folder, a FIFO or a device is refused with
// one line; "-" is standard input and output.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>

#include "stplan/io/io.h"
#include "test_util.h"

namespace stplan::io {
namespace {

namespace fs = std::filesystem;

std::string writeError(const std::string& path) {
  try {
    writeFileAtomic(path, "{}\n");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(written)";
}

TEST(Files, WritingThroughASymbolicLinkReplacesItsTarget) {
  const auto dir = test::tempDir("files_link");
  test::writeText(dir / "target.json", "old\n");
  fs::create_symlink("target.json", dir / "link.json");  // relative, as ln -s makes them
  writeFileAtomic((dir / "link.json").string(), "new\n");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.json")));
  EXPECT_EQ(readFile((dir / "target.json").string()), "new\n");
  // A dangling link: the file it names is created.
  fs::create_symlink(dir / "sub" / "later.json", dir / "dangling.json");
  writeFileAtomic((dir / "dangling.json").string(), "made\n");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "dangling.json")));
  EXPECT_EQ(readFile((dir / "sub" / "later.json").string()), "made\n");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.path().filename().string().find(".tmp") == std::string::npos;
  EXPECT_EQ(entries, 4u);  // target, link, dangling, sub: no temporary file left
  fs::remove_all(dir);
}

TEST(Files, FoldersFifosAndDevicesAreRefused) {
  const auto dir = test::tempDir("files_special");
  EXPECT_EQ(writeError(dir.string()), dir.string() + ": is a folder, not a regular file (output files are written "
                                                     "whole and renamed into place; -o - writes to standard output)");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  EXPECT_NE(writeError((dir / "fifo").string()).find("fifo: is a named pipe (FIFO), not a regular file"),
            std::string::npos);
  EXPECT_TRUE(fs::is_fifo(dir / "fifo"));
  // /dev/null is a device: still a device afterwards (as root, a rename
  // would have replaced it with a regular file).
  EXPECT_NE(writeError("/dev/null").find("/dev/null: is a device, not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // A link to a device is refused the same way.
  fs::create_symlink("/dev/null", dir / "null_link");
  EXPECT_NE(writeError((dir / "null_link").string()).find("is a device"), std::string::npos);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "null_link")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stplan::io
