// PNGs written on the worker thread are byte-identical to those written in place, every queued
// image is on disk after finish(), and a failed write is reported (by the next call or finish()).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sensors/background_png_writer.h"
#include "sensors/png_writer.h"

using namespace twin::sensors;
namespace fs = std::filesystem;

namespace {
std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
fs::path tempDir(const char* tag) {
  fs::path p = fs::temp_directory_path() / (std::string("twin_bgpng_") + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
}  // namespace

TEST(BackgroundPngWriter, WritesTheSameBytesAsTheDirectWriter) {
  const fs::path dir = tempDir("same");
  const int w = 64, h = 48;
  std::vector<std::uint8_t> rgb(w * h * 3);
  std::vector<std::uint16_t> depth(w * h);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>((i * 37) % 251);
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<std::uint16_t>(300 + (i * 13) % 900);
  {
    BackgroundPngWriter writer(2);  // a short queue: the writes below must wait for the worker
    for (int k = 0; k < 20; ++k) {
      writer.writeRgb8((dir / ("bg_rgb_" + std::to_string(k) + ".png")).string(), w, h, rgb);
      writer.writeGrey16((dir / ("bg_depth_" + std::to_string(k) + ".png")).string(), w, h, depth);
    }
    writer.finish();
    for (int k = 0; k < 20; ++k) {
      EXPECT_TRUE(fs::exists(dir / ("bg_rgb_" + std::to_string(k) + ".png")));
      EXPECT_TRUE(fs::exists(dir / ("bg_depth_" + std::to_string(k) + ".png")));
    }
  }
  writePngRgb8((dir / "rgb.png").string(), w, h, rgb);
  writePngGrey16((dir / "depth.png").string(), w, h, depth);
  EXPECT_EQ(bytes(dir / "bg_rgb_19.png"), bytes(dir / "rgb.png"));
  EXPECT_EQ(bytes(dir / "bg_depth_19.png"), bytes(dir / "depth.png"));
  fs::remove_all(dir);
}

TEST(BackgroundPngWriter, AFailedWriteIsReportedWithItsPath) {
  const std::string bad = "/nonexistent_twin_dir/sub/frame.png";
  BackgroundPngWriter writer;
  writer.writeRgb8(bad, 2, 2, std::vector<std::uint8_t>(12, 0));
  try {
    writer.finish();
    FAIL() << "expected ImageWriteError";
  } catch (const ImageWriteError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  writer.finish();  // reported once; the writer keeps working
  const fs::path dir = tempDir("after");
  writer.writeRgb8((dir / "ok.png").string(), 2, 2, std::vector<std::uint8_t>(12, 9));
  writer.finish();
  EXPECT_TRUE(fs::exists(dir / "ok.png"));
  fs::remove_all(dir);
}
