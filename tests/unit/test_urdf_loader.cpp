// The shipped URDF parses into the published numbers; broken URDFs fail with messages that name the
// file, the element and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "sim/urdf_loader.h"

namespace twin {
namespace {

constexpr double kPi = 3.141592653589793;

TEST(UrdfLoader, ShippedRobotHasPublishedMassesAndLimits) {
  const RobotDescription robot = loadUrdf(defaultRobotUrdfPath());
  EXPECT_EQ(robot.root_link, "base_link");
  const char* arm[] = {"shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link"};
  const double mass[] = {3.761, 8.058, 2.846, 1.37, 1.3, 0.365};
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(robot.link(arm[i]).mass_kg, mass[i]) << arm[i];
  const char* joints[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"};
  const double effort[] = {150, 150, 150, 28, 28, 28};
  for (int i = 0; i < 6; ++i) {
    const JointDescription& j = robot.joint(joints[i]);
    EXPECT_EQ(j.type, JointDescription::Type::kRevolute);
    EXPECT_NEAR(j.lower, -2 * kPi, 1e-12);
    EXPECT_NEAR(j.upper, 2 * kPi, 1e-12);
    EXPECT_NEAR(j.velocity, kPi, 1e-12);
    EXPECT_DOUBLE_EQ(j.effort, effort[i]);
    EXPECT_GT(j.damping, 0);
  }
  for (const char* f : {"left_finger_joint", "right_finger_joint"}) {
    const JointDescription& j = robot.joint(f);
    EXPECT_EQ(j.type, JointDescription::Type::kPrismatic);
    EXPECT_DOUBLE_EQ(j.lower, 0);
    EXPECT_DOUBLE_EQ(j.upper, 0.0425);
    EXPECT_DOUBLE_EQ(j.effort, 235);
    EXPECT_DOUBLE_EQ(j.velocity, 0.15);
  }
  // Arm 20.6 kg (published) is links 1-6 plus base; the gripper adds 0.925 kg.
  double arm_mass = 0;
  for (const char* l : arm) arm_mass += robot.link(l).mass_kg;
  EXPECT_NEAR(arm_mass + robot.link("base_link").mass_kg, 21.7, 0.1);
  EXPECT_NEAR(robot.totalMass() - arm_mass - robot.link("base_link").mass_kg, 0.925, 1e-9);  // the 2F-85's
  // The shoulder's inertia frame is rolled by pi/2; its CoM is in the ROS-style link frame.
  const LinkDescription& shoulder = robot.link("shoulder_link");
  EXPECT_NEAR(shoulder.com_L().z(), -0.02561, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(shoulder.X_LI.linear()).angle(), kPi / 2, 1e-12);
  // Frames exist and meshes resolved to existing absolute paths.
  EXPECT_EQ(robot.link("tcp").mass_kg, 0);
  EXPECT_EQ(robot.parentJoint("tcp")->parent_link, "gripper_body");
  EXPECT_EQ(robot.parentJoint("flange")->parent_link, "wrist_3_link");
  ASSERT_EQ(robot.link("left_pad").collisions.size(), 1u);
  EXPECT_EQ(robot.link("left_pad").collisions[0].type, GeometryDescription::Type::kMesh);
  EXPECT_TRUE(std::filesystem::path(robot.link("left_pad").collisions[0].mesh_path).is_absolute());
  // Tree order: every joint's parent link appears before its child.
  for (const JointDescription& j : robot.joints) {
    int parent = -1, child = -1;
    for (int i = 0; i < static_cast<int>(robot.links.size()); ++i) {
      if (robot.links[i].name == j.parent_link) parent = i;
      if (robot.links[i].name == j.child_link) child = i;
    }
    EXPECT_LT(parent, child) << j.name;
  }
}

class BrokenUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("twin_urdf_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& body) {
    const std::string path = (dir_ / "robot.urdf").string();
    std::ofstream(path) << body;
    return path;
  }
  // Loads and returns the error message (fails the test if nothing is thrown).
  std::string errorOf(const std::string& path) {
    try {
      loadUrdf(path);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an InputError for " << path;
    return "";
  }
  static std::string robot(const std::string& inner) { return "<?xml version=\"1.0\"?><robot name=\"r\">" + inner + "</robot>"; }
  static std::string link(const std::string& name, const std::string& mass = "1", const std::string& ixx = "0.01") {
    return "<link name=\"" + name + "\"><inertial><mass value=\"" + mass + "\"/><inertia ixx=\"" + ixx +
           "\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>";
  }
  static std::string joint(const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
           "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>";
  }
  std::filesystem::path dir_;
};

TEST_F(BrokenUrdf, GoodMinimalRobotLoads) {
  const RobotDescription r = loadUrdf(write(robot(link("a") + link("b") + joint("j", "a", "b"))));
  EXPECT_EQ(r.links.size(), 2u);
  EXPECT_EQ(r.joints[0].name, "j");
}

TEST_F(BrokenUrdf, MissingFileNamesTheFile) {
  const std::string path = (dir_ / "nope.urdf").string();
  const std::string msg = errorOf(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

TEST_F(BrokenUrdf, XmlErrorNamesTheFile) {
  const std::string path = write("<robot name=\"r\"><link name=\"a\"></robot>");
  const std::string msg = errorOf(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("invalid URDF"), std::string::npos) << msg;
}

TEST_F(BrokenUrdf, JointWithMissingLinkNamesJointAndLink) {
  const std::string path = write(robot(link("a") + link("b") + joint("j_bad", "a", "ghost") + joint("j", "a", "b")));
  const std::string msg = errorOf(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("joint 'j_bad'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ghost"), std::string::npos) << msg;
}

TEST_F(BrokenUrdf, NonPositiveMassNamesLink) {
  const std::string msg = errorOf(write(robot(link("a") + link("light", "-0.5") + joint("j", "a", "light"))));
  EXPECT_NE(msg.find("link 'light'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected a mass in (0, 10000] kg"), std::string::npos) << msg;
}

TEST_F(BrokenUrdf, IndefiniteInertiaNamesLink) {
  const std::string msg = errorOf(write(robot(link("a") + link("odd", "1", "-0.01") + joint("j", "a", "odd"))));
  EXPECT_NE(msg.find("link 'odd'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("positive-definite"), std::string::npos) << msg;
  // Positive moments that violate the triangle inequality are not a real body either.
  const std::string msg2 = errorOf(write(robot(link("a") + link("thin", "1", "0.05") + joint("j", "a", "thin"))));
  EXPECT_NE(msg2.find("link 'thin'"), std::string::npos) << msg2;
}

TEST_F(BrokenUrdf, MissingMeshNamesLinkAndPath) {
  const std::string path = write(robot(link("a") +
                                       "<link name=\"m\"><collision><geometry><mesh filename=\"meshes/none.obj\"/>"
                                       "</geometry></collision></link>" +
                                       "<joint name=\"f\" type=\"fixed\"><parent link=\"a\"/><child link=\"m\"/></joint>"));
  const std::string msg = errorOf(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("link 'm'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("none.obj"), std::string::npos) << msg;
}

TEST_F(BrokenUrdf, RevoluteWithoutLimitsNamesJoint) {
  const std::string msg = errorOf(write(robot(
      link("a") + link("b") +
      "<joint name=\"nolim\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>")));
  EXPECT_NE(msg.find("nolim"), std::string::npos) << msg;
}

// urdfdom 3.0 logs a value it cannot parse and returns the model without that element, so a link
// silently lost its collision shape (found by a fuzz of the shipped URDF, 2026-12-13).
TEST_F(BrokenUrdf, AnUnparsableValueIsAnErrorNotADroppedShape) {
  auto shape = [](const std::string& geometry, const std::string& origin = "0 0 0") {
    return "<link name=\"s\"><collision><origin xyz=\"" + origin + "\" rpy=\"0 0 0\"/><geometry>" + geometry +
           "</geometry></collision></link><joint name=\"f\" type=\"fixed\"><parent link=\"a\"/><child link=\"s\"/></joint>";
  };
  std::string msg = errorOf(write(robot(link("a") + shape("<cylinder radius=\"abc\" length=\"0.1\"/>"))));
  EXPECT_NE(msg.find("field 'link 's''"), std::string::npos) << msg;
  EXPECT_NE(msg.find("radius [abc] is not a valid float"), std::string::npos) << msg;
  // Numbers strtod takes but no robot has: named with the bound they break.
  msg = errorOf(write(robot(link("a") + shape("<cylinder radius=\"1e308\" length=\"0.1\"/>"))));
  EXPECT_NE(msg.find("cylinder radius is 1e+308, expected a length in (0, 10] m"), std::string::npos) << msg;
  msg = errorOf(write(robot(link("a") + shape("<box size=\"0.1 0.1 0.1\"/>", "1e308 0 0"))));
  EXPECT_NE(msg.find("origin xyz has 1e+308, expected a finite offset within 100 m"), std::string::npos) << msg;
  msg = errorOf(write(robot(link("a") + link("heavy", "1e308") + joint("j", "a", "heavy"))));
  EXPECT_NE(msg.find("link 'heavy'"), std::string::npos) << msg;
  // The same shapes with plausible numbers load.
  EXPECT_EQ(loadUrdf(write(robot(link("a") + shape("<cylinder radius=\"0.05\" length=\"0.1\"/>", "0.1 0 0"))))
                .links.size(),
            2u);
}

}  // namespace
}  // namespace twin
