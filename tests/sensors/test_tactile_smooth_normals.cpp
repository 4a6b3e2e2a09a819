// A coarse surface refined into PN-triangle patches (as the rig prints a soft body's facets) is
// continuous in position but not in slope: shaded from the depth map's differences, the pad image
// shows straight seams where the patches meet. Given the patches' smooth normal field
// (TactileContactInput::normals_G), the image follows the smooth object. Reference: the same
// sphere as a fine height field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "sensors/gelsight_model.h"
#include "sensors/rig/pn_triangles.h"

using namespace twin;

namespace {

constexpr double kR = 32.5, kPress = 0.5;  // the default ball's radius, a typical grasp's depth (mm)

double sphereZ(double x, double y) { return (kR - kPress) - std::sqrt(kR * kR - x * x - y * y); }

// The sphere's near face on a coarse grid (8 mm facets, as the default ball's are wider than the
// gel's features), with its exact normals, refined as the rig refines a soft body's surface.
TactileContactInput coarseSphereAsPatches(bool with_normals) {
  const TactileContactInput grid = makeHeightFieldMesh(sphereZ, -16, 16, -16, 16, 5, 5);
  SurfacePatch coarse;
  coarse.vertices = grid.vertices_G_mm;
  coarse.triangles = grid.triangles;
  for (const Eigen::Vector3f& p : coarse.vertices) {
    const Eigen::Vector3f centre(0.f, 0.f, static_cast<float>(kR - kPress));
    coarse.normals.push_back((p - centre).normalized());  // the sphere's own, as a soft body's would be
    coarse.shear.emplace_back(0.f, 0.f);
  }
  SurfacePatch fine;
  refinePnTriangles(coarse, 4, fine);
  TactileContactInput in;
  in.vertices_G_mm = fine.vertices;
  in.triangles = fine.triangles;
  if (with_normals) in.normals_G = fine.normals;
  return in;
}

std::vector<std::uint8_t> noiseFreeImage(const TactileContactInput& in, std::vector<float>* depth = nullptr) {
  GelSightParams p;
  p.optics.noise_sigma_dn = 0;
  GelSightModel pad(p, Rng(7));
  const TactileMsg msg = pad.sense(0, in);
  if (depth) *depth = pad.truth().depth_mm;
  return msg.rgb;
}

// How far an image is from the reference inside the contact, away from its rim (reference depth
// above 0.1 mm): per pixel the difference summed over the channels (DN), its RMS and its largest.
struct Deviation {
  double rms_dn = 0;
  int largest_dn = 0;
};
Deviation deviationInContact(const std::vector<std::uint8_t>& img, const std::vector<std::uint8_t>& ref,
                             const std::vector<float>& ref_depth) {
  Deviation d;
  double sum_sq = 0;
  int n = 0;
  for (std::size_t i = 0; i < ref_depth.size(); ++i) {
    if (!(ref_depth[i] > 0.1f)) continue;
    int sum = 0;
    for (int c = 0; c < 3; ++c) sum += std::abs(static_cast<int>(img[3 * i + c]) - static_cast<int>(ref[3 * i + c]));
    sum_sq += static_cast<double>(sum) * sum;
    ++n;
    d.largest_dn = std::max(d.largest_dn, sum);
  }
  d.rms_dn = n > 0 ? std::sqrt(sum_sq / n) : 0.0;
  return d;
}

}  // namespace

TEST(TactileSmoothNormals, PatchesShadedWithTheirNormalsShowNoSeams) {
  std::vector<float> ref_depth;
  const auto ref = noiseFreeImage(makeHeightFieldMesh(sphereZ, -7, 7, -7, 7, 141, 141), &ref_depth);
  const int contact_px = static_cast<int>(std::count_if(ref_depth.begin(), ref_depth.end(), [](float d) { return d > 0.1f; }));
  ASSERT_GT(contact_px, 10000);  // the press spans several patches (contact radius ~5.7 mm, facets 8 mm)

  const Deviation seams = deviationInContact(noiseFreeImage(coarseSphereAsPatches(false)), ref, ref_depth);
  const Deviation smooth = deviationInContact(noiseFreeImage(coarseSphereAsPatches(true)), ref, ref_depth);
  std::printf("deviation from the smooth sphere in contact (DN, summed over RGB): RMS %.2f, largest %d from the depth "
              "map's slopes; RMS %.2f, largest %d from the patches' normals\n",
              seams.rms_dn, seams.largest_dn, smooth.rms_dn, smooth.largest_dn);
  // Measured: 7.8 and 15 DN from the depth map (the seams and the patches' wrong slopes between
  // them), 2.9 and 6 DN from the normals (what is left is mostly the patches' small depth error,
  // through the LEDs' distance).
  EXPECT_GT(seams.rms_dn, 6.0);  // the test sees the seams where the slopes come from the depth map
  EXPECT_LT(smooth.rms_dn, 4.0);
  EXPECT_LE(smooth.largest_dn, 8);
}

TEST(TactileSmoothNormals, NormalsOfEitherOrientationGiveTheSameImage) {
  TactileContactInput in = coarseSphereAsPatches(true);
  const auto outward = noiseFreeImage(in);
  for (auto& n : in.normals_G) n = -n;
  EXPECT_EQ(noiseFreeImage(in), outward);
}

TEST(TactileSmoothNormals, AFlatPressIsUnchangedByNormalsAlongTheGelNormal) {
  // A flat face: its normals' slopes are zero, as are its depth map's inside the plateau; only the
  // rim (where the depth map has slopes and the normals do not) may differ.
  TactileContactInput in = makeHeightFieldMesh([](double, double) { return -0.3; }, -4, 4, -3, 3, 33, 25);
  std::vector<float> depth;
  const auto plain = noiseFreeImage(in, &depth);
  in.normals_G.assign(in.vertices_G_mm.size(), Eigen::Vector3f::UnitZ());
  const auto with_normals = noiseFreeImage(in);
  const TactileGrid g;
  int compared = 0;
  for (int v = 0; v < g.height_px; ++v)
    for (int u = 0; u < g.width_px; ++u) {
      if (std::abs(g.xMm(u)) > 3.0 || std::abs(g.yMm(v)) > 2.0) continue;  // the plateau, 1 mm inside
      ++compared;
      const int i = v * g.width_px + u;
      for (int c = 0; c < 3; ++c) ASSERT_EQ(with_normals[3 * i + c], plain[3 * i + c]) << "pixel " << u << ", " << v;
    }
  EXPECT_GT(compared, 5000);
}

TEST(TactileSmoothNormals, NormalsOfTheWrongCountAreRefused) {
  TactileContactInput in = coarseSphereAsPatches(true);
  in.normals_G.pop_back();
  GelSightModel pad(GelSightParams{}, Rng(7));
  EXPECT_THROW(pad.sense(0, in), std::exception);
}
