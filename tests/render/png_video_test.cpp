// PNG round trips, atomic writes, and the ffmpeg pipe.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "stplan/render/motion.h"
#include "stplan/render/png.h"
#include "stplan/render/video.h"
#include "test_util.h"

namespace stplan::test {
namespace {

using render::Image;
using render::Rgba;

Image pattern(int w, int h, std::uint8_t alpha) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      img.set(x, y, Rgba{static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 11),
                         static_cast<std::uint8_t>(x ^ y), (x + y) % 3 ? std::uint8_t{255} : alpha});
    }
  }
  return img;
}

TEST(Png, RoundTripsOpaqueAndTranslucentImages) {
  for (std::uint8_t alpha : {std::uint8_t{255}, std::uint8_t{17}}) {
    const Image img = pattern(37, 23, alpha);
    const std::string bytes = render::encodePng(img);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(1, 3), "PNG");
    const Image back = render::decodePng(bytes);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.pixels, img.pixels);
    EXPECT_EQ(render::encodePng(img), bytes);  // deterministic
  }
  EXPECT_THROW(render::decodePng("not a png"), std::runtime_error);
  EXPECT_THROW(render::encodePng(Image()), std::invalid_argument);
}

TEST(Png, WritesAtomicallyIntoNewFolders) {
  const auto dir = tempDir("png");
  const std::string path = (dir / "sub" / "a.png").string();
  render::writePng(path, pattern(10, 10, 255));
  EXPECT_EQ(render::readPng(path).pixels, pattern(10, 10, 255).pixels);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "sub")) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);  // no temporary file left behind
  std::filesystem::remove_all(dir);
}

TEST(Png, BlitClipsAtTheBorders) {
  Image dst(4, 4, Rgba{0, 0, 0, 255});
  render::blit(Image(3, 3, Rgba{9, 9, 9, 255}), dst, 2, -1);
  EXPECT_EQ(dst.at(3, 0), (Rgba{9, 9, 9, 255}));
  EXPECT_EQ(dst.at(2, 1), (Rgba{9, 9, 9, 255}));
  EXPECT_EQ(dst.at(1, 1), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(dst.at(3, 2), (Rgba{0, 0, 0, 255}));
}

TEST(Video, FrameTimesCoverTheWholeMotion) {
  EXPECT_EQ(render::frameTimes(1.0, 4), (std::vector<double>{0, 0.25, 0.5, 0.75, 1.0}));
  const std::vector<double> t = render::frameTimes(1.1, 4);
  EXPECT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t.back(), 1.1);
  EXPECT_EQ(render::frameTimes(0, 30), (std::vector<double>{0}));
}

TEST(Video, MissingFfmpegIsAClearError) {
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent-stplan-path", 1);
  const auto dir = tempDir("video_missing");
  try {
    render::VideoWriter w((dir / "v.mp4").string(), 64, 64);
    ADD_FAILURE() << "no error without ffmpeg";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg is not installed"), std::string::npos) << e.what();
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST(Video, StreamsFramesToFfmpeg) {
  if (render::findProgram("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg is not installed";
  const auto dir = tempDir("video");
  const std::string path = (dir / "v.mp4").string();
  EXPECT_THROW(render::VideoWriter(path, 63, 64), io::InputError);
  {
    render::VideoWriter w(path, 64, 48, {.fps = 10});
    for (int i = 0; i < 10; ++i) w.add(Image(64, 48, Rgba{static_cast<std::uint8_t>(i * 25), 0, 0, 255}));
    EXPECT_THROW(w.add(Image(32, 32)), std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(path));  // not in place before finish()
    w.finish();
    EXPECT_EQ(w.frames(), 10);
  }
  const std::string bytes = io::readFile(path);
  ASSERT_GT(bytes.size(), 100u);
  EXPECT_EQ(bytes.substr(4, 4), "ftyp");
  {
    render::VideoWriter abandoned((dir / "never.mp4").string(), 64, 48);
    abandoned.add(Image(64, 48));
  }
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);  // the abandoned video left nothing behind
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stplan::test
