// PNG dumps read back with libpng itself: 8-bit RGB and 16-bit depth must survive bit for bit,
// writes must be atomic (no temp file left behind) and errors must name the path.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sensors/png_writer.h"
#include "tests/sensors/png_test_reader.h"

using namespace twin::sensors;
using twin_png_test::Decoded;
using twin_png_test::readPng;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  fs::path p = fs::temp_directory_path() / ("twin_png_test_" + std::to_string(::getpid()));
  fs::create_directories(p);
  return p;
}

}  // namespace

TEST(PngWriter, RgbRoundTripIsExact) {
  const fs::path dir = tempDir();
  const int W = 37, H = 23;
  std::vector<std::uint8_t> rgb(3 * W * H);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>((i * 131 + 7) % 256);
  const std::string path = (dir / "rgb.png").string();
  writePngRgb8(path, W, H, rgb);
  const Decoded d = readPng(path);
  ASSERT_EQ(d.width, static_cast<png_uint_32>(W));
  ASSERT_EQ(d.height, static_cast<png_uint_32>(H));
  EXPECT_EQ(d.bit_depth, 8);
  EXPECT_EQ(d.colour_type, PNG_COLOR_TYPE_RGB);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < 3 * W; ++x) ASSERT_EQ(d.rows[y][x], rgb[static_cast<std::size_t>(3 * W * y + x)]) << y << "," << x;
  // Nothing but the image itself is left in the folder.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(PngWriter, Depth16RoundTripIsExact) {
  const fs::path dir = tempDir();
  const int W = 50, H = 20;
  std::vector<std::uint16_t> depth(W * H);
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<std::uint16_t>((i * 2654435761u) & 0xffff);
  depth[0] = 0;
  depth[1] = 65535;
  depth[2] = 500;
  const std::string path = (dir / "depth.png").string();
  writePngGrey16(path, W, H, depth);
  const Decoded d = readPng(path);
  ASSERT_EQ(d.width, static_cast<png_uint_32>(W));
  EXPECT_EQ(d.bit_depth, 16);
  EXPECT_EQ(d.colour_type, PNG_COLOR_TYPE_GRAY);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::uint16_t v = twin_png_test::grey16(d, x, y);
      ASSERT_EQ(v, depth[static_cast<std::size_t>(W * y + x)]) << y << "," << x;
    }
  fs::remove_all(dir);
}

TEST(PngWriter, ErrorsNameThePath) {
  const std::string path = "/nonexistent_twin_dir/sub/frame.png";
  try {
    writePngRgb8(path, 2, 2, std::vector<std::uint8_t>(12, 0));
    FAIL() << "expected ImageWriteError";
  } catch (const ImageWriteError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  try {
    writePngGrey16("/tmp/wrong_size.png", 4, 4, std::vector<std::uint16_t>(3, 0));
    FAIL() << "expected ImageWriteError";
  } catch (const ImageWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/wrong_size.png"), std::string::npos) << e.what();
  }
}

TEST(PngWriter, ContactSheetScalesTilesToOneHeight) {
  RgbImage a{40, 30, std::vector<std::uint8_t>(40 * 30 * 3, 200)};
  RgbImage b{100, 50, std::vector<std::uint8_t>(100 * 50 * 3, 0)};
  for (std::size_t i = 0; i < b.rgb.size(); i += 3) b.rgb[i] = 255;  // pure red
  const RgbImage sheet = makeContactSheet({a, b}, 20, 0, 4);
  // Tiles 27x20 (40*20/30 rounded) and 40x20, with 4 px gaps around and between.
  EXPECT_EQ(sheet.width_px, 4 + 27 + 4 + 40 + 4);
  EXPECT_EQ(sheet.height_px, 4 + 20 + 4);
  auto px = [&](int x, int y, int c) { return sheet.rgb[3 * (static_cast<std::size_t>(y) * sheet.width_px + x) + c]; };
  EXPECT_EQ(px(4 + 13, 14, 0), 200);
  EXPECT_EQ(px(4 + 27 + 4 + 20, 14, 0), 255);
  EXPECT_EQ(px(4 + 27 + 4 + 20, 14, 1), 0);
  // Two rows when limited to one column.
  const RgbImage column = makeContactSheet({a, b}, 20, 1, 4);
  EXPECT_EQ(column.height_px, 4 + 2 * (20 + 4));
  const fs::path dir = tempDir();
  writeContactSheet((dir / "sheet.png").string(), {a, b}, 20);
  EXPECT_EQ(readPng((dir / "sheet.png").string()).width, static_cast<png_uint_32>(sheet.width_px));
  fs::remove_all(dir);
}

// A dump at an unusual camera or pad resolution made a sheet 245,780 px wide (a 4096 x 16 camera
// frame scaled to 240 px high). With a width bound the wide tile is scaled to it, shorter and
// centred in its row; tiles inside the bound are as before.
TEST(PngWriter, ContactSheetBoundsTheWidthOfWideTiles) {
  RgbImage wide{400, 10, std::vector<std::uint8_t>(400 * 10 * 3, 255)};
  RgbImage a{40, 30, std::vector<std::uint8_t>(40 * 30 * 3, 200)};
  const RgbImage unbounded = makeContactSheet({wide, a}, 20, 0, 4);
  EXPECT_EQ(unbounded.width_px, 4 + 800 + 4 + 27 + 4);
  const RgbImage sheet = makeContactSheet({wide, a}, 20, 0, 4, 50);
  // The wide tile 50 x 1 (400 x 10 scaled by 1/8, rounded), the other 27 x 20 as before.
  EXPECT_EQ(sheet.width_px, 4 + 50 + 4 + 27 + 4);
  EXPECT_EQ(sheet.height_px, 4 + 20 + 4);
  auto px = [&](int x, int y) { return sheet.rgb[3 * (static_cast<std::size_t>(y) * sheet.width_px + x)]; };
  EXPECT_EQ(px(4 + 25, 4 + 9), 255);  // the wide tile's one row, (20 - 1) / 2 px down the row
  EXPECT_EQ(px(4 + 25, 4 + 8), 40);   // background above and below it
  EXPECT_EQ(px(4 + 25, 4 + 10), 40);
  EXPECT_EQ(px(4 + 50 + 4 + 13, 14), 200);
  // An image inside the bound is scaled to the height as without one.
  const RgbImage same = makeContactSheet({a}, 20, 0, 4, 50);
  EXPECT_EQ(same.rgb, makeContactSheet({a}, 20, 0, 4).rgb);
}
