// The grasping controller closing the Barrett hand on a box of known size between its fingers:
// each proximal joint stops at the angle computed by hand, within one step; the fingertips then
// close on alone (breakaway); a 2 mm plate in a finger's path is not stepped through.
#include <gtest/gtest.h>

#include <cmath>

#include "util/test_util.h"
#include "util/world_util.h"
#include "validate/controller.h"

namespace graspsynth {
namespace {

using testing::At;
std::shared_ptr<BodyGeometry> BoxBody(const Eigen::Vector3d& size) { return testing::PrimitiveBody(Primitive::Box(size)); }

// The proximal angle at which the inner face of a proximal link (box 0.020 thick, so its inner
// face lies 0.010 from the joint axis) reaches the box's top edge at c = (de, dz) relative to the
// proximal joint, in the finger's plane with e = radially outward and z = the palm normal. The
// link points along (cos θ, sin θ) (θ = 0 flat outward, π/2 vertical) and its inner (closing-side)
// face normal is n(θ) = (−sin θ, cos θ): contact when n(θ)·c = 0.010. Solved by bisection on the
// closed form between vertical (π/2, where n·c > 0.010) and π/2 + 1.
double FaceMeetsEdge(double de, double dz) {
  auto f = [&](double t) { return -de * std::sin(t) + dz * std::cos(t) - 0.010; };
  double lo = M_PI / 2, hi = M_PI / 2 + 1.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? lo : hi) = mid;
  }
  return lo;
}

TEST(Controller, BarrettClosesOnABoxAtTheHandComputedAngle) {
  Diagnostics d;
  auto hand = Hand::Load(testing::SourceDir() / "hands/barrett/barrett.yaml", d);
  ASSERT_TRUE(hand.has_value());
  // A box 0.10 (x) × 0.06 (y) between the fingers, from just above the palm (z = 0.081) to
  // z = 0.12, in the root (mount-face) frame.
  const World world({{BoxBody({0.10, 0.06, 0.039}), At(0, 0, 0.081 + 0.0195), true}});
  ContactQuery query(world);
  const HandShapes shapes(*hand);
  const Params params;
  const Eigen::VectorXd q0 = hand->Configuration(*hand->FindPreshape("box"));
  const ControllerResult r = CloseHand(*hand, shapes, world, Eigen::Isometry3d::Identity(), q0, params.validation, query);

  // F1/F2: proximal joint at y = +0.05, z = 0.0754; the box's top edge at y = +0.03, z = 0.12,
  // i.e. de = 0.03 − 0.05 = −0.02 along the outward e = +y (F3 mirrored), dz = 0.0446. With
  // θ = π/2 + t the contact condition reads 0.02 cos t − 0.0446 sin t = 0.010, so
  // t = acos(0.010 / hypot(0.02, 0.0446)) − atan2(0.0446, 0.02) = 1.36440 − 1.14890 = 0.2155.
  const double expected = FaceMeetsEdge(-0.02, 0.12 - 0.0754);
  EXPECT_NEAR(expected, M_PI / 2 + 0.2155, 2e-3);  // 1.7863
  const KinematicModel& m = hand->model();
  auto value = [&](const char* joint) { return r.q[m.joints()[m.JointIndex(joint)].dof]; };
  // Within one step: the step is 1 mm at the finger's farthest point from the proximal axis, at
  // most the inner link + the fingertip + its radius away (so this bounds the controller's step).
  const double lever = 0.070 + 0.050 + 0.0095;
  const double step = params.validation.finger_step / lever;
  for (const char* joint : {"f1_prox", "f2_prox", "f3_prox"}) {
    EXPECT_NEAR(value(joint), expected, step) << joint;
  }
  // Breakaway: the fingertips went on closing after their proximal links stopped.
  for (const char* joint : {"f1_dist", "f2_dist", "f3_dist"}) {
    EXPECT_GT(value(joint), expected / 3 + 0.733 + 0.05) << joint;
  }
  // Every proximal link ends touching the box, and nothing penetrates it by more than a step's bisection.
  for (const char* link : {"f1_proximal", "f2_proximal", "f3_proximal"}) {
    const int l = m.LinkIndex(link);
    EXPECT_NE(std::find(r.touching_links.begin(), r.touching_links.end(), l), r.touching_links.end()) << link;
  }
  EXPECT_EQ(r.max_obstacle_penetration, 0.0);  // no obstacles in this world
}

TEST(Controller, AThinPlateInAFingersPathIsNotSteppedThrough) {
  Diagnostics d;
  auto hand = Hand::Load(testing::SourceDir() / "hands/barrett/barrett.yaml", d);
  ASSERT_TRUE(hand.has_value());
  // A 2 mm plate (y from -0.030 to -0.028, |x| < 0.008, z from 0.09 to 0.23) across F3's sweep.
  // From the mug_wide preshape (proximal 0.8) F3's fingertip centre goes from y -0.087, z 0.174
  // to y -0.002, z 0.161 by the time the inner link is vertical (hands/NOTES.md's formula), while
  // the inner link stays at y < -0.04: the fingertip swings through the plate, which rises above
  // it so that it cannot pass over the top edge.
  const World world({{BoxBody({0.016, 0.002, 0.14}), At(0, -0.029, 0.16), false}});
  ContactQuery query(world);
  const HandShapes shapes(*hand);
  const Params params;
  const Eigen::VectorXd q0 = hand->Configuration(*hand->FindPreshape("mug_wide"));
  const ControllerResult r = CloseHand(*hand, shapes, world, Eigen::Isometry3d::Identity(), q0, params.validation, query);
  // F3 stops on the plate's near face: no point of it in the plate's x–z window beyond y = -0.030.
  const KinematicModel& m = hand->model();
  const std::vector<Eigen::Isometry3d> X = m.LinkPoses(r.q);
  for (const char* link : {"f3_proximal", "f3_distal"}) {
    const int l = m.LinkIndex(link);
    for (const PosedPrimitive& p : m.links()[l].collision.primitives) {
      Mesh mesh = Tessellate(p.shape, 0.002);
      mesh.Transform(X[l] * p.X_BP);
      for (const Eigen::Vector3d& v : mesh.vertices) {
        if (std::abs(v.x()) < 0.008 && v.z() > 0.09 && v.z() < 0.23) EXPECT_LT(v.y(), -0.030 + 5e-4) << link;
      }
    }
  }
  // It touched the plate and stopped there: the plate is an obstacle, penetrated by no more than the bisection's reach.
  EXPECT_LT(r.max_obstacle_penetration, 1e-4);
  const int tip = m.LinkIndex("f3_distal");
  EXPECT_NE(std::find(r.touching_links.begin(), r.touching_links.end(), tip), r.touching_links.end());
}

}  // namespace
}  // namespace graspsynth
