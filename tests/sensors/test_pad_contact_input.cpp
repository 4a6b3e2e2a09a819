// What the rig hands each pad's gel in a grasp (sensors/rig/pad_contact_input.h): the object's
// surface near the pad as curved patches, with the patches' smooth normals (so that the gel is
// shaded without seams, test_tactile_smooth_normals.cpp) and the pad's simulated load.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "sensors/rig/pad_contact_input.h"
#include "sim/episode.h"
#include "sim/grasp_scene.h"
#include "sim/scenario.h"

using namespace twin;

namespace {

// Builds the left pad's input once, at the first step of the hold.
class HoldProbe : public StepListener {
 public:
  explicit HoldProbe(TimeUs at_us) : at_us_(at_us) {}
  void start(const GraspScene& scene) override { pad_ = std::make_unique<PadContactInput>(scene, 0); }
  void afterStep(const GraspScene& scene, TimeUs now_us) override {
    if (now_us < at_us_ || taken_) return;
    input = pad_->build(scene);
    // The pad's simulated normal load, node by node, and where the touching nodes are in G.
    const Eigen::Isometry3d X_WG = pad_->padFrame(scene);
    for (const auto& c : scene.world().nodeContacts()) {
      if (c.collider != scene.pad(0)) continue;
      simulated_load_N += std::max(0.0, c.force_W.dot(X_WG.linear().col(2)));
      touching_G_mm.push_back((X_WG.inverse() * scene.object().nodePosition(c.node)) * 1e3);
    }
    taken_ = true;
  }
  void finish(const GraspScene&) override {}
  TactileContactInput input;
  double simulated_load_N = 0;
  std::vector<Eigen::Vector3d> touching_G_mm;

 private:
  TimeUs at_us_;
  bool taken_ = false;
  std::unique_ptr<PadContactInput> pad_;
};

}  // namespace

TEST(PadContactInput, InAGraspTheGelGetsTheObjectsCurvedSurfaceWithItsSmoothNormalsAndLoad) {
  Scenario scenario = loadScenario(std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/default_grasp.yaml");
  scenario.grasp.hold_s = 0.2;
  const double hold_start_s =
      scenario.grasp.move_s + scenario.grasp.approach_s + scenario.grasp.close_s + scenario.grasp.lift_s;
  HoldProbe probe(fromSeconds(hold_start_s + 0.05));
  std::ostringstream trace;
  ASSERT_TRUE(runScriptedEpisode(scenario, trace, nullptr, &probe).success);
  const TactileContactInput& in = probe.input;
  ASSERT_GT(in.triangles.size(), 100u);  // the ball's facets near the pad, 16 curved sub-triangles each
  EXPECT_GT(in.normal_load_N, 0.5);
  // The load is every touching node's, carried by the pad's whole face; the gel's model takes the
  // share its field images (test_field_load_share.cpp). The nodes are far apart, off the centre.
  EXPECT_NEAR(in.normal_load_N, probe.simulated_load_N, 1e-12);
  EXPECT_EQ(in.load_window_half_mm, Eigen::Vector2d(0.5 * kPadFaceWidthMm, 0.5 * kPadFaceHeightMm));
  double farthest = 0;
  for (const Eigen::Vector3d& p : probe.touching_G_mm) farthest = std::max(farthest, p.head<2>().norm());
  std::printf("%zu touching nodes, the farthest %.1f mm from the pad's centre, load %.3f N\n", probe.touching_G_mm.size(),
              farthest, in.normal_load_N);
  EXPECT_GT(farthest, 5.0);  // measured 8.1 mm: the load is not one node's at the centre
  ASSERT_EQ(in.normals_G.size(), in.vertices_G_mm.size());
  ASSERT_EQ(in.shear_G_mm.size(), in.vertices_G_mm.size());
  // The normals are unit and follow the patches: within 20 degrees of every sub-triangle's own
  // normal at its corners (either orientation), where the ball faces the gel (|n_z| > 0.7).
  int facing = 0;
  for (const Eigen::Vector3i& t : in.triangles) {
    const Eigen::Vector3f& a = in.vertices_G_mm[t[0]];
    const Eigen::Vector3f face = (in.vertices_G_mm[t[1]] - a).cross(in.vertices_G_mm[t[2]] - a).normalized();
    if (std::abs(face.z()) < 0.7f) continue;
    ++facing;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& n = in.normals_G[t[k]];
      ASSERT_NEAR(n.norm(), 1.f, 1e-4f);
      EXPECT_GT(std::abs(n.dot(face)), std::cos(20.0 * M_PI / 180.0)) << "vertex " << t[k];
    }
  }
  EXPECT_GT(facing, 50);
}
