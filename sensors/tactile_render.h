#pragma once
// Photometric model of a GelSight-type pad: how the gel's indentation height map becomes an RGB
// image. Three directional LEDs, pure red, green and blue, 120 degrees apart in azimuth at a low
// elevation, light the gel's reflective coating; the camera looks straight along the gel normal.
// Per channel c (light c), with n the coating normal from the height map gradient and d the depth:
//   S_c(n, d) = att(d) * (ambient + diffuse * max(0, n.l_c) + specular * max(0, r_c.v)^shininess)
//   att(d)   = (r0 / (r0 - d))^2    the LEDs sit ~r0 behind the surface; indenting the gel brings
//                                   it nearer to them (1/r^2). This is the cue that makes a flat
//                                   press visible: pure slope shading shows only its rim.
//   I_c      = B_c * S_c(n, d) / S_c(flat, 0) * marker_factor
// so an untouched gel reproduces the background B exactly (before noise). B is generated: a smooth,
// vignetted bluish grey with a faint tint toward each LED, like a real GelSight background frame.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "sensors/tactile_heightmap.h"

namespace twin {

struct TactileOptics {
  double light_elevation_deg = 30;     ///< above the gel plane; low, as in a GelSight
  double light_azimuth_red_deg = 90;   ///< green at +120, blue at +240
  double ambient = 0.2;
  double diffuse = 1.0;
  double specular = 0.15;
  int shininess = 20;                  ///< integer: evaluated by repeated squaring, not pow()
  double light_distance_mm = 10;       ///< r0 in att(d)
  Eigen::Vector3d background_rgb = Eigen::Vector3d(150, 165, 185);  ///< DN at the field centre
  double vignette = 0.25;              ///< relative darkening at the field corners
  double led_tint = 0.08;              ///< relative brightening toward each LED's side
  int marker_rows = 7, marker_cols = 9;
  double marker_radius_mm = 0.3;
  double marker_darkness = 0.75;       ///< a marker centre keeps 1 - darkness of the light
  double noise_sigma_dn = 3;           ///< per-pixel, per-channel camera noise (TACTO uses 7)
};

/// Light directions l_c (unit, in (x, y, toward the camera)); row c is LED c.
Eigen::Matrix3d tactileLightDirections(const TactileOptics& o);

/// The marker-free background B, interleaved RGB floats in DN (grid.pixels() * 3).
std::vector<float> makeTactileBackground(const TactileGrid& grid, const TactileOptics& o);

/// Rest positions (u, v) in pixels of the printed marker grid: rows x cols at cell centres.
std::vector<Eigen::Vector2d> markerRestPositionsPx(const TactileGrid& grid, const TactileOptics& o);

/// The pixels that stampMarker at (u, v) may change (clipped to the grid; empty when off it).
PixelBox markerStampBox(const TactileGrid& grid, const TactileOptics& o, double u_px, double v_px);

/// Multiplies marker_factor (grid.pixels(), 1 = no marker) by an anti-aliased dark dot at (u, v).
void stampMarker(const TactileGrid& grid, const TactileOptics& o, double u_px, double v_px,
                 std::vector<float>& marker_factor);

/// Shading ratios S_c / S_c(flat, 0) of one pixel, given the height map slopes (mm/mm) and depth.
/// The scalar reference of TactileShader::shadeRow.
Eigen::Vector3f shadingRatio(const TactileOptics& o, const Eigen::Matrix3d& lights, float dh_dx, float dh_dy,
                             float depth_mm);

/// The optics' constants of the shading, in single precision, as the row shader uses them.
struct TactileShadingConstants {
  static constexpr int kPowBits = 10;  ///< shininess < 2^10 (the config allows up to 1000)
  float lx[3], ly[3], lz[3];           ///< light directions, per LED
  float ka, kd, ks, r0, inv_flat;      ///< ambient, diffuse, specular, LED distance, 1 / S(flat, 0)
  float bit[kPowBits];                 ///< bit b of the shininess, as 0 or 1
};

/// The same shading for a row of pixels at a time, written for the vectoriser (the contact's pixels
/// are the tactile frame's most expensive ones), with the optics' constants computed once.
class TactileShader {
 public:
  TactileShader(const TactileOptics& o, const Eigen::Matrix3d& lights);
  /// out (3 n values) = 1 + sensitivity * (S_c / S_c(flat, 0) - 1) per pixel, exactly 1 where
  /// neighbourhood[i] == 0 (the pixel and its 4 neighbours untouched). sensitivity may be null (1).
  void shadeRow(const float* slope_x, const float* slope_y, const float* depth_mm, const float* neighbourhood,
                const float* sensitivity, int n, float* out) const;
  /// shadeRow over the pixels of `box` of a W x H height map (gel depth, mm; central differences,
  /// the image's edge pixels repeated): out = box width x height x 3 values, row by row.
  /// sensitivity: per pixel of the whole image, or null (1).
  /// slopes: the height map's slopes (mm/mm, along x and y of G) per pixel of the whole image, used
  /// instead of the central differences; null = the differences.
  void shadeBox(const std::vector<float>& height_mm, int W, int H, double mm_per_px, const PixelBox& box,
                const float* sensitivity, std::vector<float>& out, const PenetrationSlopes* slopes = nullptr) const;

 private:
  TactileShadingConstants k_;
  int light_ratios_bits_ = TactileShadingConstants::kPowBits;  // bits of the shininess
  mutable std::vector<float> ones_;    // the sensitivity of a uniform gel
  mutable std::vector<float> planes_;  // one row's ratios per channel, and its normals
  mutable std::vector<float> terms_;   // one row's slopes, depths and neighbourhood sums
};


}  // namespace twin
