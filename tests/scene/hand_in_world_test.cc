// A hand posed by forward kinematics in a world: link contacts and penetration depths.
#include <gtest/gtest.h>

#include "hand/hand.h"
#include "util/test_util.h"
#include "world/world.h"

namespace graspsynth {
namespace {

TEST(HandInWorld, PalmPressedIntoATableByTwoMillimetres) {
  Diagnostics d;
  auto hand = Hand::Load(testing::SourceDir() / "hands/barrett/barrett.yaml", d);
  ASSERT_TRUE(hand.has_value());
  // A table whose top is z = 0; the hand's approach axis points down at it.
  auto table = std::make_shared<BodyGeometry>();
  table->name = "table";
  table->primitive = Primitive::Box({1.0, 1.0, 0.5});  // thick: the nearest exit is the top
  table->surface = Tessellate(*table->primitive);
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation().z() = -0.25;
  const World world({{table, X_WT, false}});
  ContactQuery query(world);

  // Spread 0, inner links vertical (proximal π/2), fingertips at their coupled bend.
  const Eigen::VectorXd q = hand->Configuration({{"f1_prox", M_PI / 2}, {"f2_prox", M_PI / 2}, {"f3_prox", M_PI / 2}});
  const std::vector<Eigen::Isometry3d> X_HL = hand->LinkPosesInHand(q);
  auto place = [&](double height) {
    // H's +z points down (-z world); H's origin `height` above the table.
    Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
    X_WH.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    X_WH.translation() = Eigen::Vector3d(0, 0, height);
    return X_WH;
  };
  const int palm = hand->model().LinkIndex("palm");
  const CollisionShape palm_shape(hand->model().links()[palm].collision);
  // The palm's contact face is H's xy-plane: 2 mm below the table top it penetrates 2 mm.
  EXPECT_NEAR(query.MaxPenetration(palm_shape, place(-0.002) * X_HL[palm], BodyFilter::kAll), 0.002, 2e-4);
  EXPECT_EQ(query.MaxPenetration(palm_shape, place(0.002) * X_HL[palm], BodyFilter::kAll), 0.0);
  // The fingertip centres stand at z = 0.0754 + 0.070 + 0.050 sin(π/2 + π/6 + 0.733) = 0.16085
  // (hands/NOTES.md's formula; the distal joint follows at prox/3 + 0.733), 0.08085 m in front of
  // the palm face: with H 0.05 m above the table they are 0.03085 m into it, the palm is clear.
  const int tip = hand->model().LinkIndex("f3_distal");
  const CollisionShape tip_shape(hand->model().links()[tip].collision);
  const double depth = query.MaxPenetration(tip_shape, place(0.05) * X_HL[tip], BodyFilter::kAll);
  const double tip_z = 0.0754 + 0.070 + 0.050 * std::sin(M_PI / 2 + M_PI / 6 + 0.733);
  EXPECT_NEAR(depth, tip_z + 0.0095 - 0.080 - 0.05, 2e-3);  // tip sphere radius 0.0095
  EXPECT_EQ(query.MaxPenetration(palm_shape, place(0.05) * X_HL[palm], BodyFilter::kAll), 0.0);
}

}  // namespace
}  // namespace graspsynth
