// Forward kinematics of the bundled hands against hand-computed values (hands/NOTES.md), the
// couplings, and a third-party URDF's <mimic> tags.
#include <gtest/gtest.h>

#include <cmath>

#include "hand/hand.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

using testing::SourceDir;

Hand LoadHand(const std::string& sidecar) {
  Diagnostics d;
  auto hand = Hand::Load(SourceDir() / "hands" / sidecar, d);
  EXPECT_FALSE(d.HasErrors()) << (d.items().empty() ? "" : d.items().front().Format());
  return std::move(*hand);
}

// Tip link origin in the URDF root frame at configuration q.
Eigen::Vector3d Tip(const Hand& hand, const Eigen::VectorXd& q, const std::string& tip) {
  const int link = hand.model().LinkIndex(tip);
  EXPECT_GE(link, 0) << tip;
  return hand.model().LinkPoses(q)[link].translation();
}

// Every joint value given explicitly (no couplings applied).
Eigen::VectorXd Explicit(const Hand& hand, const std::map<std::string, double>& values) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(hand.model().num_dofs());
  for (const auto& [name, value] : values) {
    const int j = hand.model().JointIndex(name);
    EXPECT_GE(j, 0) << name;
    q[hand.model().joints()[j].dof] = value;
  }
  return q;
}

void ExpectNear(const Eigen::Vector3d& got, const Eigen::Vector3d& want, const std::string& what) {
  EXPECT_LT((got - want).norm(), 1e-6) << what << ": got " << got.transpose() << ", want " << want.transpose();
}

// hands/NOTES.md §1 (a): prox 0 = inner links flat, pointing outward; distal 0.733 bends the
// fingertip 42° up from the inner link. F1: joint (0.025, 0.05, 0.0754), distal joint 0.070
// further along +y, tip + 0.050·(cos 0.733, sin 0.733) in (y, z).
TEST(BarrettFk, OpenHandWithCoupledDistals) {
  const Hand hand = LoadHand("barrett/barrett.yaml");
  const Eigen::VectorXd q = hand.Configuration(std::map<std::string, double>{});
  ExpectNear(Tip(hand, q, "f1_tip"), {0.025, 0.157158522, 0.108855108}, "f1");
  ExpectNear(Tip(hand, q, "f2_tip"), {-0.025, 0.157158522, 0.108855108}, "f2");
  ExpectNear(Tip(hand, q, "f3_tip"), {0.0, -0.157158522, 0.108855108}, "f3");
}

TEST(BarrettFk, UncoupledJointValues) {
  const Hand hand = LoadHand("barrett/barrett.yaml");
  const Eigen::VectorXd q = Explicit(hand, {{"f1_spread", M_PI / 2}, {"f2_spread", M_PI / 2}, {"f1_prox", M_PI / 6},
                                            {"f2_prox", M_PI / 6}, {"f1_dist", M_PI / 3}, {"f2_dist", M_PI / 3},
                                            {"f3_prox", M_PI / 4}, {"f3_dist", M_PI / 4}});
  // NOTES.md §1 (b): both fingertips end at φ = π/2, i.e. pointing straight up.
  ExpectNear(Tip(hand, q, "f1_tip"), {0.135621778, 0.0, 0.1604}, "f1");
  ExpectNear(Tip(hand, q, "f2_tip"), {-0.135621778, 0.0, 0.1604}, "f2");
  ExpectNear(Tip(hand, q, "f3_tip"), {0.0, -0.099497475, 0.174897475}, "f3");
}

TEST(BarrettFk, CouplingsDriveFollowers) {
  const Hand hand = LoadHand("barrett/barrett.yaml");
  const Eigen::VectorXd q = hand.Configuration(
      std::map<std::string, double>{{"f1_spread", M_PI / 3}, {"f1_prox", 0.6}, {"f2_prox", 0.6}, {"f3_prox", 0.6}});
  const KinematicModel& m = hand.model();
  auto value = [&](const std::string& joint) { return q[m.joints()[m.JointIndex(joint)].dof]; };
  EXPECT_DOUBLE_EQ(value("f2_spread"), M_PI / 3);
  for (const char* f : {"f1", "f2", "f3"}) {
    EXPECT_NEAR(value(std::string(f) + "_dist"), 0.6 / 3 + 0.733, 1e-9) << f;
  }
  // NOTES.md §1 (c).
  ExpectNear(Tip(hand, q, "f1_tip"), {0.119970822, 0.054831430, 0.164889263}, "f1");
  ExpectNear(Tip(hand, q, "f2_tip"), {-0.119970822, 0.054831430, 0.164889263}, "f2");
  ExpectNear(Tip(hand, q, "f3_tip"), {0.0, -0.109662859, 0.164889263}, "f3");
  EXPECT_EQ(hand.ActuatedJoints(), (std::vector<std::string>{"f1_spread", "f1_prox", "f2_prox", "f3_prox"}));
}

TEST(ShadowFk, ZeroPoseMatchesTheTable) {
  const Hand hand = LoadHand("shadow/shadow.yaml");
  EXPECT_EQ(hand.model().num_dofs(), 24);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(24);
  ExpectNear(Tip(hand, q, "fftip"), {0.033, 0.0, 0.285}, "ff");
  ExpectNear(Tip(hand, q, "mftip"), {0.011, 0.0, 0.289}, "mf");
  ExpectNear(Tip(hand, q, "rftip"), {-0.011, 0.0, 0.285}, "rf");
  ExpectNear(Tip(hand, q, "lftip"), {-0.033, 0.0, 0.2765}, "lf");
  ExpectNear(Tip(hand, q, "thtip"), {0.102942911, -0.00858, 0.191942911}, "th");
}

TEST(ShadowFk, FlexedFingersAndOpposedThumb) {
  const Hand hand = LoadHand("shadow/shadow.yaml");
  const Eigen::VectorXd q = Explicit(hand, {{"FFJ3", M_PI / 2}, {"MFJ3", M_PI / 6}, {"MFJ2", M_PI / 6}, {"MFJ1", M_PI / 6},
                                            {"RFJ4", M_PI / 9}, {"LFJ5", 0.5}, {"THJ4", M_PI / 3}, {"THJ1", M_PI / 2}});
  ExpectNear(Tip(hand, q, "fftip"), {0.033, -0.096, 0.189}, "ff");
  ExpectNear(Tip(hand, q, "mftip"), {0.011, -0.070150635, 0.244471143}, "mf");
  ExpectNear(Tip(hand, q, "rftip"), {0.021833934, 0.0, 0.279210492}, "rf");
  ExpectNear(Tip(hand, q, "lftip"), {-0.023694263, -0.044490178, 0.269984053}, "lf");
  ExpectNear(Tip(hand, q, "thtip"), {0.039303301, -0.069201778, 0.167194174}, "th");
}

TEST(ShadowFk, WristAndThumbBase) {
  const Hand hand = LoadHand("shadow/shadow.yaml");
  const Eigen::VectorXd q = Explicit(hand, {{"WRJ2", 0.1}, {"WRJ1", -0.5}, {"THJ5", M_PI / 3}, {"THJ4", M_PI / 6}});
  ExpectNear(Tip(hand, q, "fftip"), {0.052963378, 0.091570278, 0.257316515}, "ff");
  ExpectNear(Tip(hand, q, "thtip"), {0.078893047, 0.027919704, 0.206701927}, "th");
  // J1 follows J2 one to one.
  const Eigen::VectorXd c = hand.Configuration(std::map<std::string, double>{{"FFJ2", 0.7}});
  EXPECT_DOUBLE_EQ(c[hand.model().joints()[hand.model().JointIndex("FFJ1")].dof], 0.7);
}

TEST(ApproachFrame, BarrettPalmFace) {
  const Hand hand = LoadHand("barrett/barrett.yaml");
  const Eigen::Isometry3d X_RH = hand.ApproachFrame(hand.Configuration(std::map<std::string, double>{}));
  EXPECT_LT((X_RH.translation() - Eigen::Vector3d(0, 0, 0.080)).norm(), 1e-12);
  EXPECT_LT((X_RH.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

TEST(ApproachFrame, ShadowTiltedFortyFiveDegrees) {
  const Hand hand = LoadHand("shadow/shadow.yaml");
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(24);
  const int palm = hand.model().LinkIndex("palm");
  const Eigen::Isometry3d X_PH = hand.model().LinkPoses(q)[palm].inverse() * hand.ApproachFrame(q);
  EXPECT_LT((X_PH.linear().col(2) - Eigen::Vector3d(0, -M_SQRT1_2, M_SQRT1_2)).norm(), 1e-9);
}

// A third-party style URDF: a two-link finger whose distal joint mimics the proximal.
const char kMimicUrdf[] = R"(<?xml version="1.0"?>
<robot name="mimic_finger">
  <link name="base"><collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision></link>
  <link name="prox"><collision><origin xyz="0 0 0.025"/><geometry><cylinder radius="0.008" length="0.05"/></geometry></collision></link>
  <link name="dist"><collision><origin xyz="0 0 0.015"/><geometry><sphere radius="0.008"/></geometry></collision></link>
  <joint name="j_prox" type="revolute">
    <parent link="base"/><child link="prox"/><origin xyz="0 0 0.01"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j_dist" type="revolute">
    <parent link="prox"/><child link="dist"/><origin xyz="0 0 0.05"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="2" effort="1" velocity="1"/>
    <mimic joint="j_prox" multiplier="0.5" offset="0.1"/>
  </joint>
</robot>
)";

TEST(ThirdPartyUrdf, MimicTagsBecomeCouplings) {
  const auto dir = testing::FreshTempDir("mimic");
  const auto urdf = testing::WriteText(dir / "finger.urdf", kMimicUrdf);
  Diagnostics d;
  auto hand = Hand::LoadUrdfOnly(urdf, d);
  ASSERT_TRUE(hand.has_value());
  ASSERT_EQ(hand->couplings().size(), 1u);
  EXPECT_EQ(hand->couplings()[0].joint, "j_dist");
  EXPECT_EQ(hand->couplings()[0].leader, "j_prox");
  EXPECT_EQ(hand->ActuatedJoints(), std::vector<std::string>{"j_prox"});
  const Eigen::VectorXd q = hand->Configuration(std::map<std::string, double>{{"j_prox", 0.8}});
  EXPECT_DOUBLE_EQ(q[1], 0.5 * 0.8 + 0.1);
  // The sphere centre of the distal link: prox rotated 0.8 about x, dist a further 0.5.
  const Eigen::Vector3d tip = hand->model().LinkPoses(q)[2] * Eigen::Vector3d(0, 0, 0.015);
  const double a = 0.8, b = 0.8 + 0.5;
  const Eigen::Vector3d want(0, -0.05 * std::sin(a) - 0.015 * std::sin(b), 0.01 + 0.05 * std::cos(a) + 0.015 * std::cos(b));
  EXPECT_LT((tip - want).norm(), 1e-12);
  // Collision geometry per link is kept.
  EXPECT_EQ(hand->model().links()[1].collision.primitives.size(), 1u);
  // check's advice names what the sidecar must add.
  const std::string advice = SuggestSidecar(*hand);
  for (const char* key : {"approach_frame:", "fixed_part:", "fingers:", "closing:", "couplings:", "l_max:", "preshapes:",
                          "leader: j_prox"}) {
    EXPECT_NE(advice.find(key), std::string::npos) << key << "\n" << advice;
  }
}

}  // namespace
}  // namespace graspsynth
