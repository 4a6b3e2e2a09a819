#include <gtest/gtest.h>

#include "controller/contact_projection.h"
#include "controller/engineered_encoders.h"
#include "controller/semantic_fusion.h"
#include "controller/tactile_visual_alignment.h"
#include "controller/wrench_history_encoder.h"
#include "core/arm_kinematics.h"
#include "sim/urdf_loader.h"
#include "synthetic_scene.h"

using namespace twin;
using namespace twin::testing;

namespace {
CameraFrameMsg boxFrame() {
  SceneObject box;
  box.centre_W = Eigen::Vector3d(-0.45, -0.13, 0.025);
  return renderFrame(d435Intrinsics(), lookAt({-0.15, -0.35, 0.55}, box.centre_W), box);
}
TactileMsg pad(int finger, double force) {
  TactileMsg t;
  t.finger = finger;
  t.width_px = 320, t.height_px = 240, t.mm_per_px = 0.0634;
  t.rgb.assign(320 * 240 * 3, 100);
  t.in_contact = true;
  t.contact_area_mm2 = 60;
  t.normal_force_estimate_N = force;
  t.markers = {Eigen::Vector4f(100, 80, 1.0f, 0.0f), Eigen::Vector4f(200, 160, -0.5f, 0.5f)};
  return t;
}
}  // namespace

TEST(VisualEncoder, Has64x14x14ShapeAndIsDeterministic) {
  const CameraFrameMsg frame = boxFrame();
  EngineeredVisualEncoder a, b;
  Eigen::MatrixXd ta(kVisualTokens, kVisualChannels), tb(kVisualTokens, kVisualChannels);
  const ImageRoi roi{200, 120, 240};
  a.encode(frame, roi, VisualContext{0.0}, ta);
  b.encode(frame, roi, VisualContext{0.0}, tb);
  EXPECT_EQ(ta.rows(), 196);
  EXPECT_EQ(ta.cols(), 64);
  EXPECT_TRUE(ta.allFinite());
  EXPECT_EQ((ta - tb).cwiseAbs().maxCoeff(), 0.0);
  a.encode(frame, roi, VisualContext{0.0}, tb);  // the same encoder again: no hidden state
  EXPECT_EQ((ta - tb).cwiseAbs().maxCoeff(), 0.0);
  // The box shows up: some cell sees object height and intensity edges; the channels are not dead.
  EXPECT_GT(ta.col(39).maxCoeff(), 0.5);       // object fraction
  EXPECT_GT(ta.block(0, 0, 196, 8).maxCoeff(), 0.01);  // edges
  EXPECT_NEAR(ta.col(38).maxCoeff(), 1.0, 1e-12);  // valid depth
}

TEST(TactileEncoder, Has64DimsFromPadsAndFtAndIsDeterministic) {
  TactileMsg p0 = pad(0, 3.0), p1 = pad(1, 2.0);
  WrenchHistoryEncoder ft;
  WrenchMsg w;
  for (int i = 0; i < 100; ++i) {
    w.capture_us = 500 * i;
    w.force_S_N = Eigen::Vector3d(0, 0, i < 50 ? 1.0 : 2.0);
    ft.update(w, Eigen::Matrix3d::Identity());
  }
  TactileInputs in;
  in.pad[0] = &p0, in.pad[1] = &p1, in.ft = &ft;
  EngineeredTactileEncoder enc;
  Eigen::VectorXd a(kTactileDim), b(kTactileDim);
  enc.encode(in, a);
  enc.encode(in, b);
  EXPECT_EQ(a.size(), 64);
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(a(0), 1.0);             // pad 0 in contact
  EXPECT_NEAR(a(4), 0.3, 1e-12);           // 3 N / 10 N
  EXPECT_NEAR(a(16 + 4), 0.2, 1e-12);      // pad 1
  EXPECT_GT(a(32 + 2), 0.0);               // F/T code: tared? no: raw filtered force z present
  in.ft = nullptr;
  enc.encode(in, b);
  EXPECT_EQ(b.tail(32).cwiseAbs().maxCoeff(), 0.0);  // no F/T feedback: zero half
}

// The marker-field moments are over the markers the pipeline found: one it lost (its displacement
// reported as 0) neither dilutes the mean nor counts as unmoved.
TEST(TactileEncoder, MarkerMomentsLeaveLostMarkersOut) {
  TactileMsg p0 = pad(0, 1.0);
  p0.markers = {Eigen::Vector4f(100, 80, 10.0f, 0.0f), Eigen::Vector4f(200, 160, 0.0f, 0.0f)};
  TactileInputs in;
  in.pad[0] = &p0;
  EngineeredTactileEncoder enc;
  Eigen::VectorXd both(kTactileDim), found(kTactileDim);
  enc.encode(in, both);
  p0.marker_lost = {0, 1};
  enc.encode(in, found);
  const double moved_mm = 10 * 0.0634;
  EXPECT_NEAR(both(9), moved_mm / 2, 1e-12);  // mean displacement over two markers
  EXPECT_NEAR(found(9), moved_mm, 1e-12);     // over the one that was found
  EXPECT_NEAR(both(15), 0.5, 1e-12);          // fraction moved
  EXPECT_NEAR(found(15), 1.0, 1e-12);
}

TEST(WrenchHistoryEncoder, TaresAndEstimatesThePayload) {
  WrenchHistoryEncoder ft;
  WrenchMsg w;
  TimeUs t = 0;
  auto feed = [&](double fz, int n) {
    for (int i = 0; i < n; ++i, t += 500) {
      w.capture_us = t;
      w.force_S_N = Eigen::Vector3d(0, 0, fz);
      ft.update(w, Eigen::Matrix3d::Identity());
    }
  };
  feed(-9.0, 4000);  // the gripper's own weight (sensor z up here)
  ft.tare();
  feed(-10.5, 6000);  // + a 1.5 N load
  EXPECT_NEAR(payloadWeight_N(ft, Eigen::Matrix3d::Identity()), 1.5, 1e-3);
  double code[WrenchHistoryEncoder::kCodeDim];
  ft.encode(code);
  EXPECT_NEAR(code[2], -1.5 / WrenchHistoryEncoder::kForceScale_N, 1e-3);
}

// A tool of known mass tilts after the tare: the reading changes by its weight's rotation, and
// the gravity compensation must keep the tared wrench at zero (no phantom external load). Without
// the tool model the same tilt reads as a load of m g sin(tilt).
TEST(WrenchHistoryEncoder, AWristTiltAfterTheTareIsNoExternalLoad) {
  const double m = 1.2, g = 9.81;
  const Eigen::Vector3d com_S(0.01, -0.02, 0.08);
  const Eigen::Vector3d bias_f(0.3, -0.2, 0.5), bias_t(0.01, 0.02, -0.01);
  auto reading = [&](const Eigen::Matrix3d& R_WS) {
    WrenchMsg w;
    const Eigen::Vector3d f = R_WS.transpose() * Eigen::Vector3d(0, 0, -m * g);
    w.force_S_N = f + bias_f;
    w.torque_S_Nm = com_S.cross(f) + bias_t;
    return w;
  };
  const Eigen::Matrix3d down = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d tilted = down * Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  for (const bool compensated : {true, false}) {
    WrenchHistoryEncoder ft;
    if (compensated) ft.setToolGravity(m, com_S);
    TimeUs t = 0;
    auto feed = [&](const Eigen::Matrix3d& R, int n) {
      for (int i = 0; i < n; ++i, t += 500) {
        WrenchMsg w = reading(R);
        w.capture_us = t;
        ft.update(w, R);
      }
    };
    feed(down, 4000);
    ft.tare();
    feed(tilted, 6000);
    const Vector6d tared = ft.taredWrench_S(WrenchHistoryEncoder::kNumScales - 1);
    if (compensated) {
      EXPECT_LT(tared.head<3>().norm(), 1e-6);
      EXPECT_LT(tared.tail<3>().norm(), 1e-6);
    } else {
      EXPECT_NEAR(tared.head<3>().norm(), 2 * m * g * std::sin(0.15), 1e-3);  // chord of the rotated weight
    }
  }
}

TEST(Alignment, AttentionWeightsSumToOneAndFollowTheContactMask) {
  const CameraFrameMsg frame = boxFrame();
  EngineeredVisualEncoder venc;
  Eigen::MatrixXd tokens(kVisualTokens, kVisualChannels);
  venc.encode(frame, ImageRoi{200, 120, 240}, VisualContext{0.0}, tokens);
  Eigen::VectorXd tactile = Eigen::VectorXd::LinSpaced(kTactileDim, -0.5, 0.5);
  Eigen::VectorXd mask = Eigen::VectorXd::Zero(kVisualTokens);
  TactileVisualAlignment align;
  Eigen::VectorXd f_vis(kSharedDim);
  align.align(tokens, tactile, mask, f_vis);
  ASSERT_EQ(align.attentionWeights().rows(), 4);
  ASSERT_EQ(align.attentionWeights().cols(), 196);
  for (int h = 0; h < 4; ++h) EXPECT_NEAR(align.attentionWeights().row(h).sum(), 1.0, 1e-12);
  EXPECT_TRUE((align.channelGate().array() > 0).all() && (align.channelGate().array() < 1).all());
  const double before = align.attentionWeights()(0, 100);
  mask(100) = 1.0;
  align.align(tokens, tactile, mask, f_vis);
  for (int h = 0; h < 4; ++h) EXPECT_NEAR(align.attentionWeights().row(h).sum(), 1.0, 1e-12);
  EXPECT_GT(align.attentionWeights()(0, 100), 5 * before);  // the contact cell draws attention
  Eigen::VectorXd f_again(kSharedDim);
  align.align(tokens, tactile, mask, f_again);
  EXPECT_EQ((f_vis - f_again).cwiseAbs().maxCoeff(), 0.0);
}

TEST(ContactMask, LandsOnTheCellsWhereThePadsProject) {
  const RobotDescription robot = loadUrdf(defaultRobotUrdfPath());
  const ArmKinematics kin(robot);
  Vector6d q;
  q << 0.3, -1.2, 1.4, -1.77, -1.57, 0.2;
  const Eigen::Isometry3d X_WT = kin.tipPose(q);
  const CameraIntrinsics in = d435Intrinsics();
  // A camera looking straight at the tcp: a contact at the tcp projects to the principal point.
  const Eigen::Isometry3d X_WC = lookAt(X_WT.translation() + Eigen::Vector3d(0.5, 0.2, 0.4), X_WT.translation());
  Eigen::Vector2d uv;
  ASSERT_TRUE(projectToPixel(X_WC, in, padContactPoint_W(X_WT, 0.0, 0, Eigen::Vector2d::Zero()), &uv));
  EXPECT_NEAR(uv.x(), in.cx, 1e-6);
  EXPECT_NEAR(uv.y(), in.cy, 1e-6);
  // A 60 mm opening: the left pad (finger 0) at +w/2 along tool y.
  const double w = 0.06;
  PadContact pads[2];
  pads[0].in_contact = true;
  pads[0].area_mm2 = 20;
  const ImageRoi roi{100, 20, 420};
  Eigen::VectorXd mask(kVisualTokens);
  ASSERT_EQ(contactMask(X_WT, w, pads, in, X_WC, roi, mask), 1);
  const Eigen::Vector3d p_left = X_WT.translation() + 0.5 * w * X_WT.linear().col(1);
  ASSERT_TRUE(projectToPixel(X_WC, in, p_left, &uv));
  const double cell = 420.0 / 14;
  const int col = static_cast<int>((uv.x() - roi.u0) / cell), row = static_cast<int>((uv.y() - roi.v0) / cell);
  Eigen::Index best;
  mask.maxCoeff(&best);
  EXPECT_EQ(best, row * 14 + col) << "uv " << uv.transpose();
  EXPECT_GT(mask(row * 14 + col), 0.5);
  EXPECT_LT(mask(0), 1e-6);  // a far corner stays unmarked
  pads[0].in_contact = false;
  EXPECT_EQ(contactMask(X_WT, w, pads, in, X_WC, roi, mask), 0);
  EXPECT_EQ(mask.maxCoeff(), 0.0);
}

TEST(SemanticFusion, Eq1ShapesAndDeterminism) {
  SemanticPrior p;
  p.known = true;
  p.category = "tomato";
  p.material = MaterialClass::kFruit;
  p.tolerance = DeformationTolerance::kLow;
  Eigen::VectorXd s(kSemanticEmbeddingDim), s2(kSemanticEmbeddingDim), phi(kPhiDim);
  semanticEmbedding(p, s);
  semanticEmbedding(p, s2);
  EXPECT_NEAR(s.norm(), 1.0, 1e-12);
  EXPECT_EQ((s - s2).cwiseAbs().maxCoeff(), 0.0);
  semanticFeatures(p, 3000, phi);
  EXPECT_EQ(phi(1), 1.0);                         // fruit
  EXPECT_EQ(phi(kNumMaterialClasses + 1), 1.0);   // low
  EXPECT_EQ(phi(kNumMaterialClasses + kNumTolerances + 0), 1.0);  // body_center
  EXPECT_EQ(phi.head(17).sum(), 3.0);
  SemanticFusion fusion;
  Eigen::VectorXd f_vis = Eigen::VectorXd::Constant(kSharedDim, 0.1), f_hap = Eigen::VectorXd::Constant(kTactileDim, 0.2);
  Eigen::VectorXd z(kSharedDim), z2(kSharedDim);
  fusion.fuse(f_vis, f_hap, s, phi, z);
  fusion.fuse(f_vis, f_hap, s, phi, z2);
  EXPECT_EQ(z.size(), 128);
  EXPECT_GE(z.minCoeff(), 0.0);  // ReLU
  EXPECT_GT(z.maxCoeff(), 0.0);
  EXPECT_EQ((z - z2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(fusion.projection().rows(), 6);
  EXPECT_EQ(fusion.projection().cols(), 128);
  Vector6d limits;
  limits << 0.05, 0.05, 0.05, 1, 1, 1;
  const Vector6d w = fusion.wrench(z, limits);
  EXPECT_TRUE((w.cwiseAbs().array() <= limits.array()).all());
}

TEST(SemanticFusion, Eq4GradientPointsAwayFromTheContactPose) {
  SemanticContactPose pose;
  pose.X_WT.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  pose.weight = 1.0;
  Eigen::Isometry3d X = pose.X_WT;
  X.translation().x() += 0.01;
  Vector6d K = Vector6d::Constant(100), grad;
  const double e = fusionEnergy(X, &pose, 1, K, &grad);
  EXPECT_NEAR(e, 0.5 * 100 * 1e-4, 1e-12);
  EXPECT_NEAR(grad(3), 1.0, 1e-12);  // descending the gradient moves back toward the pose
  EXPECT_NEAR(fusionEnergy(pose.X_WT, &pose, 1, K, &grad), 0.0, 1e-15);
}
