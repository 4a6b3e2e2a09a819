#pragma once
// A PNG read back with libpng itself, rows as stored (16-bit samples big-endian), for the tests
// that check what the writers and the dump put in their files.
#include <png.h>

#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace twin_png_test {

struct Decoded {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, colour_type = 0;
  std::vector<std::vector<png_byte>> rows;
};

inline Decoded readPng(const std::string& path) {
  Decoded d;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open " + path);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(f);
    throw std::runtime_error("libpng failed on " + path);
  }
  png_init_io(png, f);
  png_read_info(png, info);
  d.width = png_get_image_width(png, info);
  d.height = png_get_image_height(png, info);
  d.bit_depth = png_get_bit_depth(png, info);
  d.colour_type = png_get_color_type(png, info);
  d.rows.assign(d.height, std::vector<png_byte>(png_get_rowbytes(png, info)));
  std::vector<png_bytep> ptrs;
  for (auto& r : d.rows) ptrs.push_back(r.data());
  png_read_image(png, ptrs.data());
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return d;
}

/// Sample x of row y of a 16-bit single-channel image.
inline std::uint16_t grey16(const Decoded& d, int x, int y) {
  return static_cast<std::uint16_t>((d.rows[y][2 * x] << 8) | d.rows[y][2 * x + 1]);
}

}  // namespace twin_png_test
