#pragma once
// PNG dumps of camera frames: 8-bit RGB colour and 16-bit grey depth (millimetres, 0 = invalid, as
// RealSense tools write them). Files are written to a temporary name in the same folder and then
// renamed, so a reader never sees half a file and an interrupted run leaves no truncated image.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace twin::sensors {

/// A file could not be written; the message names the path and the reason.
class ImageWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RgbImage {
  int width_px = 0, height_px = 0;
  std::vector<std::uint8_t> rgb;  ///< width*height*3, row-major, top row first
};

/// `rgb` holds width*height*3 bytes, top row first.
void writePngRgb8(const std::string& path, int width_px, int height_px, const std::vector<std::uint8_t>& rgb);
/// `grey` holds width*height values (e.g. depth in mm), top row first; stored big-endian as PNG wants.
void writePngGrey16(const std::string& path, int width_px, int height_px, const std::vector<std::uint16_t>& grey);

/// Tiles images of any sizes into one: each scaled (bilinear) to `tile_height_px`, keeping its aspect
/// ratio, placed left to right in rows of at most `columns` tiles (0 = one row), `gap_px` apart on a
/// dark grey background. With `max_tile_width_px` > 0 an image wider than that at this height is
/// scaled to that width instead (shorter, centred in its row), so a 4096 x 16 image does not make
/// the sheet 60,000 px wide.
RgbImage makeContactSheet(const std::vector<RgbImage>& images, int tile_height_px, int columns = 0, int gap_px = 4,
                          int max_tile_width_px = 0);
void writeContactSheet(const std::string& path, const std::vector<RgbImage>& images, int tile_height_px,
                       int columns = 0, int gap_px = 4, int max_tile_width_px = 0);


}  // namespace twin::sensors
