// GelSight YAML: values reach the params, bad input fails with file, field and line.
#include <gtest/gtest.h>

#include "core/config.h"
#include "core/error.h"
#include "sensors/tactile_config.h"

using namespace twin;

TEST(TactileConfig, ReadsSectionsAndKeepsDefaults) {
  const auto c = ConfigNode::loadString(
      "grid: {width_px: 160, height_px: 120, mm_per_px: 0.127}\n"
      "gel: {thickness_mm: 4.5, youngs_modulus_MPa: 0.3}\n"
      "optics: {noise_sigma_dn: 5, background_rgb: [140, 150, 160]}\n"
      "degradation: {led_intensity: [0.8, 1, 1], dead_pixel_fraction: 0.001}\n",
      "pad.yaml");
  const GelSightParams p = loadGelSightParams(c);
  EXPECT_EQ(p.grid.width_px, 160);
  EXPECT_DOUBLE_EQ(p.grid.mm_per_px, 0.127);
  EXPECT_DOUBLE_EQ(p.gel.thickness_mm, 4.5);
  EXPECT_NEAR(defaultNormalForceK(p.gel), 0.3 / 4.5, 1e-12);
  EXPECT_DOUBLE_EQ(p.optics.noise_sigma_dn, 5);
  EXPECT_DOUBLE_EQ(p.optics.background_rgb.z(), 160);
  EXPECT_DOUBLE_EQ(p.degradation.led_intensity.x(), 0.8);
  EXPECT_DOUBLE_EQ(p.gel.spread_sigma_mm, 0.15);  // default kept
  EXPECT_EQ(p.optics.marker_rows, 7);
}

namespace {
std::string errorOf(const std::string& yaml) {
  try {
    loadGelSightParams(ConfigNode::loadString(yaml, "pad.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(TactileConfig, ClearErrors) {
  std::string m = errorOf("gel: {thicknes_mm: 4}\n");
  EXPECT_NE(m.find("pad.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("gel.thicknes_mm"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  m = errorOf("optics:\n  noise_sigma_dn: -1\n");
  EXPECT_NE(m.find("optics.noise_sigma_dn"), std::string::npos) << m;
  EXPECT_NE(m.find("line 2"), std::string::npos) << m;
  m = errorOf("grid: {width_px: 321}\n");
  EXPECT_NE(m.find("must be even"), std::string::npos) << m;
  m = errorOf("optics: {ambient: 0.6}\n");
  EXPECT_NE(m.find("depth inversion"), std::string::npos) << m;
  m = errorOf("degradation: {led_intensity: [1, 2.1, 1]}\n");
  EXPECT_NE(m.find("element 1: expected a number in [0, 2], found 2.1"), std::string::npos) << m;
  m = errorOf("degradation: {led_intensity: [1, 1]}\n");
  EXPECT_NE(m.find("degradation.led_intensity"), std::string::npos) << m;
  m = errorOf("gel: {thickness_mm: 12}\n");
  EXPECT_NE(m.find("light_distance_mm"), std::string::npos) << m;
  EXPECT_NE(m.find("field 'gel.thickness_mm'"), std::string::npos) << m;  // what the user wrote, with its line
  EXPECT_NE(m.find("gel.thickness_mm 12)"), std::string::npos) << m;
  EXPECT_NE(m.find("(line 1)"), std::string::npos) << m;
  m = errorOf("optics: {light_distance_mm: 3}\n");  // the default 4 mm gel, the LEDs moved in
  EXPECT_NE(m.find("field 'optics.light_distance_mm'"), std::string::npos) << m;
  m = errorOf("degradation: {dead_pixel_fraction: 0.6}\n");  // beyond what the pipeline's correction learns
  EXPECT_NE(m.find("field 'degradation.dead_pixel_fraction'"), std::string::npos) << m;
  EXPECT_NE(m.find("[0, 0.5]"), std::string::npos) << m;
  m = errorOf("camera: {}\n");
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  EXPECT_EQ(errorOf("{}\n"), "");
}

// The tracker's window (0.9 mm) around a marker must not take in its neighbour's dot: a grid of 18
// columns on the 20.3 mm field (1.13 mm, with 14 rows) turned the shear's sign, 36 overlapped the dots.
TEST(TactileConfig, MarkersCrowdedIntoTheTrackersWindowAreAnError) {
  std::string m = errorOf("optics: {marker_rows: 7, marker_cols: 18}\n");
  EXPECT_NE(m.find("field 'optics.marker_cols'"), std::string::npos) << m;
  EXPECT_NE(m.find("pitch, 1.127 mm (field width / marker_cols), must be at least"), std::string::npos) << m;
  EXPECT_NE(m.find("+ 1.5 px = 1.295 mm"), std::string::npos) << m;  // 0.9 + 0.3 + 1.5 x 0.0634
  m = errorOf("optics: {marker_rows: 14}\n");  // 15.2 mm / 14 = 1.09 mm
  EXPECT_NE(m.find("field 'optics.marker_rows'"), std::string::npos) << m;
  m = errorOf("pipeline: {marker_search_radius_mm: 2.5}\n");  // the default 2.17 mm pitch
  EXPECT_NE(m.find("field 'pipeline.marker_search_radius_mm'"), std::string::npos) << m;
  m = errorOf("optics: {marker_radius_mm: 1.0}\n");
  EXPECT_NE(m.find("field 'optics.marker_radius_mm': the markers' dots"), std::string::npos) << m;
  m = errorOf("grid: {width_px: 16, height_px: 16}\n");  // a 1 mm field under 7 x 9 markers
  EXPECT_NE(m.find("field 'grid.width_px'"), std::string::npos) << m;
  m = errorOf("grid: {mm_per_px: 0.02}\n");
  EXPECT_NE(m.find("field 'grid.mm_per_px'"), std::string::npos) << m;
  EXPECT_EQ(errorOf("grid: {width_px: 16, height_px: 16}\noptics: {marker_rows: 0, marker_cols: 0}\n"), "");
  EXPECT_NE(errorOf("optics: {marker_rows: 12, marker_cols: 16}\n").find("must be at least"), std::string::npos);  // 1.27 mm
  EXPECT_EQ(errorOf("optics: {marker_rows: 10, marker_cols: 14}\n"), "");  // 1.45 mm pitch
  // One marker has no neighbour, however small the field.
  EXPECT_EQ(errorOf("grid: {width_px: 16, height_px: 16}\noptics: {marker_rows: 1, marker_cols: 1}\n"), "");
  m = errorOf("optics: {marker_darkness: 1}\n");  // a black centre would read as dead pixels
  EXPECT_NE(m.find("field 'optics.marker_darkness'"), std::string::npos) << m;
}

// The gel's spreading is a Gaussian on the pixel grid whose kernel stops at 31 px (3 sigma): a
// spreading wider than 10 px is refused, naming the key that made it so, not blurred with a cut
// kernel (2 mm on the default 0.0634 mm grid is 31.5 px; 0.15 mm on a 0.001 mm grid, 150 px).
TEST(TactileConfig, SpreadingWiderThanTheBlurTakesIsAnError) {
  std::string m = errorOf("gel: {spread_sigma_mm: 2.0}\n");
  EXPECT_NE(m.find("field 'gel.spread_sigma_mm'"), std::string::npos) << m;
  EXPECT_NE(m.find("at most 10 px"), std::string::npos) << m;
  m = errorOf("grid: {mm_per_px: 0.001}\n");
  EXPECT_NE(m.find("field 'grid.mm_per_px'"), std::string::npos) << m;
  EXPECT_NE(m.find("at least 0.015"), std::string::npos) << m;
  EXPECT_EQ(errorOf("gel: {spread_sigma_mm: 0.6}\n"), "");  // 9.5 px
  EXPECT_EQ(errorOf("grid: {width_px: 160, height_px: 120, mm_per_px: 0.127}\ngel: {spread_sigma_mm: 1.2}\n"), "");
}
