#include "sensors/png_writer.h"

#include <png.h>
#include <zlib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace twin::sensors {
namespace {

struct PngErrorSink {
  char message[512];
};

void onPngError(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof(sink->message), "%s", msg);
  png_longjmp(png, 1);
}
void onPngWarning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp: keep everything between setjmp and the write plain C (no
// objects with destructors), and turn the outcome into a return value for the C++ caller.
bool encodePng(std::FILE* f, int width, int height, int bit_depth, int colour_type, const std::uint8_t* const* rows,
               PngErrorSink* sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, onPngError, onPngWarning);
  if (!png) {
    std::snprintf(sink->message, sizeof(sink->message), "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(sink->message, sizeof(sink->message), "png_create_info_struct failed");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  // Depth dumps compress well and are written often: favour speed (level 1 is ~5x faster than 6).
  png_set_compression_level(png, 1);
  // One row filter (Sub: the left neighbour predicts) instead of libpng's default of trying all five
  // per row and keeping the smallest: that search cost as much as the compression itself.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_strategy(png, Z_HUFFMAN_ONLY);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth, colour_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

void writeAtomically(const std::string& path, int width, int height, int bit_depth, int colour_type,
                     const std::vector<const std::uint8_t*>& rows) {
  if (width <= 0 || height <= 0) throw ImageWriteError(path + ": cannot write an empty image");
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw ImageWriteError(path + ": cannot create " + tmp + ": " + std::strerror(errno));
  PngErrorSink sink{};
  const bool ok = encodePng(f, width, height, bit_depth, colour_type, rows.data(), &sink);
  const bool io_ok = std::ferror(f) == 0;
  const int close_rc = std::fclose(f);
  if (!ok || !io_ok || close_rc != 0) {
    std::remove(tmp.c_str());
    throw ImageWriteError(path + ": PNG write failed: " + (ok ? std::string(std::strerror(errno)) : sink.message));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw ImageWriteError(path + ": cannot rename " + tmp + " into place: " + reason);
  }
}

}  // namespace

void writePngRgb8(const std::string& path, int width_px, int height_px, const std::vector<std::uint8_t>& rgb) {
  if (rgb.size() != 3u * static_cast<std::size_t>(std::max(width_px, 0)) * static_cast<std::size_t>(std::max(height_px, 0)))
    throw ImageWriteError(path + ": RGB buffer holds " + std::to_string(rgb.size()) + " bytes, expected " +
                          std::to_string(3ull * width_px * height_px));
  std::vector<const std::uint8_t*> rows(static_cast<std::size_t>(height_px));
  for (int y = 0; y < height_px; ++y) rows[static_cast<std::size_t>(y)] = rgb.data() + 3ull * width_px * y;
  writeAtomically(path, width_px, height_px, 8, PNG_COLOR_TYPE_RGB, rows);
}

void writePngGrey16(const std::string& path, int width_px, int height_px, const std::vector<std::uint16_t>& grey) {
  if (grey.size() != static_cast<std::size_t>(std::max(width_px, 0)) * static_cast<std::size_t>(std::max(height_px, 0)))
    throw ImageWriteError(path + ": grey buffer holds " + std::to_string(grey.size()) + " values, expected " +
                          std::to_string(1ull * width_px * height_px));
  std::vector<std::uint8_t> be(2 * grey.size());
  for (std::size_t i = 0; i < grey.size(); ++i) {
    be[2 * i] = static_cast<std::uint8_t>(grey[i] >> 8);
    be[2 * i + 1] = static_cast<std::uint8_t>(grey[i] & 0xff);
  }
  std::vector<const std::uint8_t*> rows(static_cast<std::size_t>(height_px));
  for (int y = 0; y < height_px; ++y) rows[static_cast<std::size_t>(y)] = be.data() + 2ull * width_px * y;
  writeAtomically(path, width_px, height_px, 16, PNG_COLOR_TYPE_GRAY, rows);
}

RgbImage makeContactSheet(const std::vector<RgbImage>& images, int tile_height_px, int columns, int gap_px,
                          int max_tile_width_px) {
  if (images.empty()) throw ImageWriteError("contact sheet: no images");
  if (tile_height_px <= 0) throw ImageWriteError("contact sheet: tile height must be positive");
  gap_px = std::max(gap_px, 0);
  const std::size_t per_row = columns > 0 ? static_cast<std::size_t>(columns) : images.size();
  std::vector<int> tile_w(images.size()), tile_h(images.size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    const RgbImage& im = images[i];
    if (im.width_px <= 0 || im.height_px <= 0 ||
        im.rgb.size() != 3ull * static_cast<std::size_t>(im.width_px) * static_cast<std::size_t>(im.height_px))
      throw ImageWriteError("contact sheet: image " + std::to_string(i) + " has inconsistent size");
    double scale = static_cast<double>(tile_height_px) / im.height_px;
    if (max_tile_width_px > 0 && im.width_px * scale > max_tile_width_px) scale = static_cast<double>(max_tile_width_px) / im.width_px;
    tile_w[i] = std::max(1, static_cast<int>(std::lround(im.width_px * scale)));
    tile_h[i] = std::clamp(static_cast<int>(std::lround(im.height_px * scale)), 1, tile_height_px);
  }
  const std::size_t n_rows = (images.size() + per_row - 1) / per_row;
  int sheet_w = 0;
  for (std::size_t r = 0; r < n_rows; ++r) {
    int w = gap_px;
    for (std::size_t i = r * per_row; i < std::min(images.size(), (r + 1) * per_row); ++i) w += tile_w[i] + gap_px;
    sheet_w = std::max(sheet_w, w);
  }
  RgbImage sheet;
  sheet.width_px = sheet_w;
  sheet.height_px = static_cast<int>(n_rows) * (tile_height_px + gap_px) + gap_px;
  sheet.rgb.assign(3ull * sheet.width_px * sheet.height_px, 40);
  for (std::size_t r = 0; r < n_rows; ++r) {
    int x0 = gap_px;
    const int y0 = gap_px + static_cast<int>(r) * (tile_height_px + gap_px);
    for (std::size_t i = r * per_row; i < std::min(images.size(), (r + 1) * per_row); ++i) {
      const RgbImage& im = images[i];
      const double sx = static_cast<double>(im.width_px) / tile_w[i], sy = static_cast<double>(im.height_px) / tile_h[i];
      const int y_top = y0 + (tile_height_px - tile_h[i]) / 2;
      for (int y = 0; y < tile_h[i]; ++y) {
        // Bilinear sample at the source position of this output pixel's centre.
        const double fy = std::clamp((y + 0.5) * sy - 0.5, 0.0, im.height_px - 1.0);
        const int ya = static_cast<int>(fy), yb = std::min(ya + 1, im.height_px - 1);
        const double wy = fy - ya;
        for (int x = 0; x < tile_w[i]; ++x) {
          const double fx = std::clamp((x + 0.5) * sx - 0.5, 0.0, im.width_px - 1.0);
          const int xa = static_cast<int>(fx), xb = std::min(xa + 1, im.width_px - 1);
          const double wx = fx - xa;
          std::uint8_t* out = &sheet.rgb[3ull * (static_cast<std::size_t>(y_top + y) * sheet.width_px + x0 + x)];
          for (int c = 0; c < 3; ++c) {
            auto at = [&](int xx, int yy) { return static_cast<double>(im.rgb[3ull * (static_cast<std::size_t>(yy) * im.width_px + xx) + c]); };
            const double v = (1 - wy) * ((1 - wx) * at(xa, ya) + wx * at(xb, ya)) + wy * ((1 - wx) * at(xa, yb) + wx * at(xb, yb));
            out[c] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
          }
        }
      }
      x0 += tile_w[i] + gap_px;
    }
  }
  return sheet;
}

void writeContactSheet(const std::string& path, const std::vector<RgbImage>& images, int tile_height_px, int columns,
                       int gap_px, int max_tile_width_px) {
  const RgbImage sheet = makeContactSheet(images, tile_height_px, columns, gap_px, max_tile_width_px);
  writePngRgb8(path, sheet.width_px, sheet.height_px, sheet.rgb);
}

}  // namespace twin::sensors
