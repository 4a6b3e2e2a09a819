#include "sensors/background_png_writer.h"

#include "sensors/png_writer.h"

namespace twin::sensors {

void BackgroundPngWriter::writeRgb8(const std::string& path, int width_px, int height_px,
                                    const std::vector<std::uint8_t>& rgb) {
  worker_.submit([path, width_px, height_px, rgb] { writePngRgb8(path, width_px, height_px, rgb); });
}

void BackgroundPngWriter::writeGrey16(const std::string& path, int width_px, int height_px,
                                      const std::vector<std::uint16_t>& grey) {
  worker_.submit([path, width_px, height_px, grey] { writePngGrey16(path, width_px, height_px, grey); });
}

}  // namespace twin::sensors
