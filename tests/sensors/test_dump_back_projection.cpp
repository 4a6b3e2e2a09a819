// A dump is usable without the twin's source: the depth PNGs back-projected through camera.csv's
// intrinsics and pose land where the scene is. Here the table top (z = 0 in the world, sim/scenario.h)
// seen in the lower right of the default scenario's camera view.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sensors/rig/episode_dump.h"
#include "sensors/rig/sensor_rig.h"
#include "sensors/rig/sensor_rig_config.h"
#include "sim/grasp_scene.h"
#include "sim/scenario.h"
#include "sim/scripted_grasp.h"
#include "tests/sensors/png_test_reader.h"

using namespace twin;
namespace fs = std::filesystem;

namespace {

struct CameraRow {
  std::string depth_file;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
};

/// The first frame's row of camera.csv, read by its documented columns.
CameraRow firstCameraRow(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  CameraRow r;
  int frame = 0, w = 0, h = 0;
  double capture = 0, delivered = 0, x = 0, y = 0, z = 0, qw = 1, qx = 0, qy = 0, qz = 0;
  char rgb[160] = {}, depth[160] = {};
  const int n = std::sscanf(row.c_str(), "%d,%lf,%lf,%159[^,],%159[^,],%d,%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf",
                            &frame, &capture, &delivered, rgb, depth, &w, &h, &r.fx, &r.fy, &r.cx, &r.cy, &x, &y, &z,
                            &qw, &qx, &qy, &qz);
  EXPECT_EQ(n, 18) << row;
  r.depth_file = depth;
  r.X_WC = Eigen::Translation3d(x, y, z) * Eigen::Quaterniond(qw, qx, qy, qz);
  return r;
}

}  // namespace

TEST(DumpBackProjection, DepthThroughCameraCsvLandsOnTheTableTop) {
  const fs::path dir = fs::temp_directory_path() / ("twin_dump_back_projection_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Scenario scenario = loadScenario(std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/default_grasp.yaml");
  const SensorRigSettings settings = sensorRigSettingsFor(scenario);
  GraspScene scene(scenario);
  const Vector6d q = ScriptedGrasp(scene.kinematics(), scenario.grasp, scene.objectStartPose()).homeConfiguration();
  {
    EpisodeDump dump(dir.string());
    SensorRig rig(settings, scenario.seed, dump);
    rig.start(scene);
    while (scene.world().time() < 60'000) {  // the first frame, captured at 33 ms, is delivered at 51 ms
      scene.robot().setArmState(q);
      scene.world().step();
      rig.afterStep(scene, scene.world().time());
    }
    rig.finish(scene);
    ASSERT_GE(dump.cameraFrames(), 1);
    dump.finish();
  }
  const CameraRow cam = firstCameraRow(dir / "camera.csv");
  const twin_png_test::Decoded depth = twin_png_test::readPng((dir / cam.depth_file).string());
  ASSERT_EQ(depth.bit_depth, 16);
  const int W = static_cast<int>(depth.width), H = static_cast<int>(depth.height);
  std::vector<double> z_W;
  int pixels = 0;
  for (int v = H * 7 / 8; v < H; ++v)
    for (int u = W * 3 / 4; u < W; ++u, ++pixels) {
      const std::uint16_t mm = twin_png_test::grey16(depth, u, v);
      if (mm == 0) continue;  // invalid
      const double z = mm * 1e-3;
      const Eigen::Vector3d p_C((u - cam.cx) / cam.fx * z, (v - cam.cy) / cam.fy * z, z);
      z_W.push_back((cam.X_WC * p_C).z());
    }
  ASSERT_GT(static_cast<double>(z_W.size()), 0.9 * pixels) << "valid depth in the table patch";
  std::sort(z_W.begin(), z_W.end());
  const double median = z_W[z_W.size() / 2];
  // The depth's noise at 0.3-0.6 m is about 1 mm RMS (docs/sensors.md, "Depth model"), and the
  // PNG holds whole millimetres, but the median of ~9,000 pixels is far steadier (measured 0.02 mm):
  // half a millimetre catches a pose, intrinsics or unit written differently from what was rendered.
  EXPECT_NEAR(median, 0.0, 0.0005) << "median height of the back-projected table patch, m";
  EXPECT_GT(z_W[z_W.size() / 20], -0.01);
  EXPECT_LT(z_W[z_W.size() * 19 / 20], 0.01);
  fs::remove_all(dir);
}
