// Where the scripted grasp puts the pads (GraspScene::graspPose), checked against the geometry of
// every catalog category without simulating: the palm stays above the object's top, the pads stay
// off the table and overlap the object, and a top_cap object is held just under its top. Measured
// before this check: at mid-height of the 95 mm PET cup the palm came down on the rim.
#include <gtest/gtest.h>

#include "sim/grasp_scene.h"
#include "sim/object_catalog.h"
#include "sim/urdf_loader.h"

using namespace twin;

namespace {
constexpr double kPadHalfHeight_m = 0.0126;  // GelSight Mini gel, 25.25 mm tall, centred on the tcp
constexpr double kPalmAboveTcp_m = 0.04;     // gripper body underside: tool z 0.10 m, tcp at 0.14 m
constexpr double kTipsBelowTcp_m = 0.020;    // finger tips: URDF finger.obj, 7.4 mm past the pads
}  // namespace

TEST(CatalogGraspPose, PalmClearsTheTopPadsClearTheTableAndTopCapHoldsNearTheTop) {
  for (const CategorySpec& spec : loadObjectCatalog(defaultCatalogPath()).categories) {
    SCOPED_TRACE(spec.name);
    Scenario s;
    s.robot_urdf = defaultRobotUrdfPath();
    s.object.category = spec.name;
    const GraspScene scene(s);
    double top = -1e9;
    for (int i = 0; i < scene.object().nodeCount(); ++i) top = std::max(top, scene.object().nodePosition(i).z());
    const double tcp = scene.graspPose().translation().z();
    EXPECT_GT(tcp + kPalmAboveTcp_m, top) << "the palm would press on the object's top";
    EXPECT_GT(tcp - kPadHalfHeight_m, 0.0) << "the pads would touch the table";
    EXPECT_GT(tcp - kTipsBelowTcp_m, 0.0) << "the finger tips would drag on the table";
    EXPECT_LT(tcp - kPadHalfHeight_m, top) << "the pads would close above the object";
    if (spec.region == Region::top_cap && top > 2 * kPadHalfHeight_m + 0.02) {
      EXPECT_NEAR(tcp + kPadHalfHeight_m, top, 0.005) << "top_cap: the pads' upper edge belongs just under the top";
    }
  }
}
