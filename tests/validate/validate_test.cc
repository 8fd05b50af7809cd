// Validation of single grasps with known answers: the Barrett hand closing on a box and on a
// cylinder centred between its fingers, an obstacle in a finger's path, and refinement pulling
// an interpenetrating hand out of the object while keeping palm contact.
#include <gtest/gtest.h>

#include <cmath>

#include "util/test_util.h"
#include "util/world_util.h"
#include "validate/validate.h"

namespace graspsynth {
namespace {

using testing::At;
constexpr auto Body = testing::PrimitiveBody;

class BarrettValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    Diagnostics d;
    hand_ = Hand::Load(testing::SourceDir() / "hands/barrett/barrett.yaml", d);
    ASSERT_TRUE(hand_.has_value());
    params_.force_closure.solver = "glpk";
    q0_ = hand_->Configuration(*hand_->FindPreshape("box"));
    X_WH_ = hand_->ApproachFrame(q0_);  // the URDF root at the world origin
  }
  double Joint(const Eigen::VectorXd& q, const char* name) const {
    const KinematicModel& m = hand_->model();
    return q[m.joints()[m.JointIndex(name)].dof];
  }
  int Link(const char* name) const { return hand_->model().LinkIndex(name); }

  std::optional<Hand> hand_;
  Params params_;
  Eigen::VectorXd q0_;
  Eigen::Isometry3d X_WH_;
};

// The box of the controller test (0.10 × 0.06, from z = 0.081 to 0.12 in the root frame).
constexpr double kBoxBottom = 0.081, kBoxHeight = 0.039;

TEST_F(BarrettValidation, ABoxBetweenTheFingersIsValidWithContactsOnItsFaces) {
  const Primitive box = Primitive::Box({0.10, 0.06, kBoxHeight});
  const Eigen::Isometry3d X_WB = At(0, 0, kBoxBottom + kBoxHeight / 2);
  const World world({{Body(box), X_WB, true}});
  ContactQuery query(world);
  const Validator validator(*hand_, world, params_, X_WB.translation(), 0.06);
  const Validation v = validator.Validate(X_WH_, q0_, /*refine=*/true, query);
  EXPECT_TRUE(v.valid);
  EXPECT_EQ(v.reason, "ok");
  EXPECT_GT(v.epsilon, 0.0);
  // Every contact lies on the box's surface with an outward normal of the box there: the face's
  // inside a face, a direction of the edge's normal cone at an edge — within 0.1 mm of one, as
  // the witness point of a link face meeting an edge is (no component along an axis whose faces
  // the point is not near, none pointing inward).
  ASSERT_GE(v.contacts.size(), 3u);
  const Eigen::Vector3d half(0.05, 0.03, kBoxHeight / 2);
  for (const GraspContact& c : v.contacts) {
    Eigen::Vector3d on, n;
    const Eigen::Vector3d p_B = X_WB.inverse() * c.position;
    box.ProjectToSurface(p_B, &on, &n);
    EXPECT_LT((on - p_B).norm(), 1e-9);
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
    const Eigen::Vector3d n_B = X_WB.linear().transpose() * c.normal;
    int faces = 0;
    for (int i = 0; i < 3; ++i) {
      const bool on_face = std::abs(std::abs(p_B[i]) - half[i]) < 1e-4;
      faces += on_face;
      if (on_face) EXPECT_GE(n_B[i] * (p_B[i] > 0 ? 1 : -1), -1e-12) << c.position.transpose();
      else EXPECT_NEAR(n_B[i], 0.0, 1e-9) << c.position.transpose();
    }
    EXPECT_GE(faces, 1);
  }
  // The three proximal links meet the box's top edges on its side faces (y = ±0.03, the edge
  // FaceMeetsEdge of the controller test): F1 and F2 on +y, F3 on −y, pushing mostly along y.
  for (const char* link : {"f1_proximal", "f2_proximal", "f3_proximal"}) {
    bool found = false;
    for (const GraspContact& c : v.contacts) {
      if (c.link != Link(link)) continue;
      found = true;
      EXPECT_NEAR(std::abs(c.position.y()), 0.03, 1e-9) << link;
      EXPECT_GT(std::abs(c.normal.y()), 0.9) << link;
    }
    EXPECT_TRUE(found) << link;
  }
  // The same grasp through the other LP backend gives the same answer.
  Params ipopt = params_;
  ipopt.force_closure.solver = "ipopt";
  const Validator other(*hand_, world, ipopt, X_WB.translation(), 0.06);
  const Validation w = other.Validate(X_WH_, q0_, true, query);
  EXPECT_EQ(w.reason, v.reason);
  EXPECT_NEAR(w.epsilon, v.epsilon, 1e-12);
}

// The proximal angle at which the coupled fingertip (capsule r 0.0095 on the segment from the
// distal joint, 0.050 long) first touches a circle of radius r centred at (dy, dz) from the
// proximal joint, in the finger's plane with e = outward (for F1/F2 at spread 0: +y) and z up.
// Inner link along u(θ) = (cos θ, sin θ) (0 = flat, π/2 = vertical), distal joint D = 0.070·u(θ),
// fingertip along u(φ), φ = θ + θ/3 + 0.733. With the inner link vertical the fingertip is bent
// 72° inward, so it (not the inner link's face) meets a circle centred between the fingers: the
// contact is where the circle centre's perpendicular distance from the fingertip's axis,
// |(c − D) × u(φ)|, equals r + 0.0095 (the foot of the perpendicular lying on the segment).
// Solved by bisection from vertical (π/2, clear).
double FingertipTangentToCircle(double dy, double dz, double r, double* foot) {
  auto gap = [&](double t) {
    const double phi = t + t / 3 + 0.733;
    const double ex = dy - 0.070 * std::cos(t), ez = dz - 0.070 * std::sin(t);  // c − D
    *foot = ex * std::cos(phi) + ez * std::sin(phi);
    return std::abs(ex * std::sin(phi) - ez * std::cos(phi)) - (r + 0.0095);
  };
  double lo = M_PI / 2, hi = M_PI / 2 + 0.6;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) > 0 ? lo : hi) = mid;
  }
  gap(lo);
  return lo;
}

TEST_F(BarrettValidation, TheControllerClosesOnACylinderAtTheHandComputedAngle) {
  // A cylinder of radius 0.02 along x, centred at z = 0.11 between the fingers.
  const double r = 0.02, zc = 0.11;
  Eigen::Isometry3d X_WB = At(0, 0, zc);
  X_WB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const World world({{Body(Primitive::Cylinder(r, 0.10)), X_WB, true}});
  ContactQuery query(world);
  const HandShapes shapes(*hand_);
  const ControllerResult result = CloseHand(*hand_, shapes, world, Eigen::Isometry3d::Identity(), q0_,
                                            params_.validation, query);
  // Every proximal joint sits at y = ±0.05, z = 0.0754 in the root frame (hands/NOTES.md): the
  // centre is at dy = −0.05 (inward), dz = 0.0346 in each finger's plane.
  double foot = 0;
  const double expected = FingertipTangentToCircle(-0.05, zc - 0.0754, r, &foot);
  // By hand at θ = π/2 + 0.3025 = 1.8733: φ = 3.2308; D = (−0.02082, 0.06683); c − D =
  // (−0.02918, −0.03223); foot = 0.02918·0.99607 + 0.03223·0.08854 = 0.03192 (on the segment);
  // distance = |−0.02918·(−0.08854) + 0.03223·(−0.99607)|... = 0.02952 ≈ r + 0.0095 = 0.0295.
  EXPECT_NEAR(expected, M_PI / 2 + 0.3025, 1e-3);
  EXPECT_GT(foot, 0.0);
  EXPECT_LT(foot, 0.050);
  // The inner link's face is still clear there (the old, vertical-zero model's contact):
  // n·c − 0.010 − r with n = (−sin θ, cos θ) is 0.05·sin θ + 0.0346·cos θ − 0.030 > 0.
  EXPECT_GT(0.05 * std::sin(expected) + 0.0346 * std::cos(expected) - 0.030, 0.005);
  // Within one step: 1 mm at the finger's farthest point (inner link + fingertip + its radius).
  const double step = params_.validation.finger_step / (0.070 + 0.050 + 0.0095);
  for (const char* joint : {"f1_prox", "f2_prox", "f3_prox"}) EXPECT_NEAR(Joint(result.q, joint), expected, step) << joint;
  for (const char* link : {"f1_distal", "f2_distal", "f3_distal"}) {
    EXPECT_NE(std::find(result.touching_links.begin(), result.touching_links.end(), Link(link)),
              result.touching_links.end()) << link;
  }
  EXPECT_TRUE(result.obstacle_touches.empty());
}

TEST_F(BarrettValidation, AnObstacleInAFingersPathIsAnObstacleCollision) {
  const Primitive box = Primitive::Box({0.10, 0.06, kBoxHeight});
  const Eigen::Isometry3d X_WB = At(0, 0, kBoxBottom + kBoxHeight / 2);
  // A 4 mm plate between F3's inner face (y = −0.040 when open) and the box's face (y = −0.030).
  const World world({{Body(box), X_WB, true}, {Body(Primitive::Box({0.02, 0.004, 0.02})), At(0, -0.035, 0.11), false}});
  ContactQuery query(world);
  const Validator validator(*hand_, world, params_, X_WB.translation(), 0.06);
  const Validation v = validator.Validate(X_WH_, q0_, true, query);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.reason, "obstacle_collision");
  ASSERT_FALSE(v.obstacle_touches.empty());
  EXPECT_EQ(v.obstacle_touches.front().body, 1);
  const int link = v.obstacle_touches.front().link;
  EXPECT_TRUE(link == Link("f3_proximal") || link == Link("f3_distal")) << hand_->model().links()[link].name;
  // Without the plate the same grasp is valid (the test above): the plate alone made it fail.
}

TEST_F(BarrettValidation, RefinementMovesAnInterpenetratingHandOutAndKeepsPalmContact) {
  const Primitive box = Primitive::Box({0.10, 0.06, kBoxHeight});
  const Eigen::Isometry3d X_WB = At(0, 0, kBoxBottom + kBoxHeight / 2);
  const World world({{Body(box), X_WB, true}});
  ContactQuery query(world);
  const Validator validator(*hand_, world, params_, X_WB.translation(), 0.06);
  // The hand pushed 12 mm into the box along its approach.
  Eigen::Isometry3d X_in = X_WH_;
  X_in.translation() += 0.012 * X_WH_.linear().col(2);
  const Validation v = validator.Validate(X_in, q0_, /*refine=*/true, query);
  // Backed out by the 12 mm it was pushed in plus how far the knuckles (the highest part below
  // the fingers) already reached into the box at the start: the top of their collision boxes
  // above the box's bottom face.
  const std::vector<Eigen::Isometry3d> X_RL0 = hand_->model().LinkPoses(q0_);
  double knuckle_top = -1;
  for (const char* link : {"f1_knuckle", "f2_knuckle"}) {
    for (const PosedPrimitive& p : hand_->model().links()[Link(link)].collision.primitives) {
      for (const Eigen::Vector3d& v : Tessellate(p.shape).vertices) knuckle_top = std::max(knuckle_top, (X_RL0[Link(link)] * p.X_BP * v).z());
    }
  }
  ASSERT_GT(knuckle_top, kBoxBottom);  // the knuckles are what the box meets first
  EXPECT_NEAR(v.backoff, 0.012 + (knuckle_top - kBoxBottom), 1e-4);
  EXPECT_EQ(v.reason, "ok");
  // Nothing of the refined and closed hand is deeper in the object than the tolerance...
  const HandShapes& shapes = validator.shapes();
  const std::vector<Eigen::Isometry3d> X_RL = hand_->model().LinkPoses(v.q);
  for (int l = 0; l < shapes.size(); ++l) {
    if (shapes.link(l)) EXPECT_LE(query.MaxPenetration(*shapes.link(l), v.X_WR * X_RL[l], BodyFilter::kObject),
                                  params_.validation.penetration_tolerance) << hand_->model().links()[l].name;
  }
  // ... and the hand's fixed side still touches it: contacts on the knuckles (moved by no closing joint).
  int knuckle_contacts = 0;
  for (const GraspContact& c : v.contacts) knuckle_contacts += c.link == Link("f1_knuckle") || c.link == Link("f2_knuckle");
  EXPECT_GE(knuckle_contacts, 1);
  // Without refinement (the baselines' replay) the hand stays where it was put, deep in the box.
  const Validation raw = validator.Validate(X_in, q0_, /*refine=*/false, query);
  const std::vector<Eigen::Isometry3d> X_RL_raw = hand_->model().LinkPoses(raw.q);
  double deepest = 0;
  for (int l = 0; l < shapes.size(); ++l) {
    if (shapes.link(l)) deepest = std::max(deepest, query.MaxPenetration(*shapes.link(l), raw.X_WR * X_RL_raw[l], BodyFilter::kObject));
  }
  EXPECT_GT(deepest, 0.010);
}

// Refinement (b) for fingers that start inside a body and never come free of it on the way to
// their opening limits: a box round everything above the palm holds every finger link at every
// opening angle (the hand too: the palm does not move in (b)). "open" leaves each finger at its limits (proximal joints at 0), "stay" (the
// paper's letter: in collision at once) leaves the configuration as it was.
TEST_F(BarrettValidation, AFingerThatNeverComesFreeEndsAtItsLimitsOrStaysAtItsStart) {
  const Primitive box = Primitive::Box({0.6, 0.6, 0.6});
  const World world({{Body(box), At(0, 0, 0.1), true}});
  ContactQuery query(world);
  const Validator validator(*hand_, world, params_, Eigen::Vector3d(0, 0, 0.1), 0.3);
  const Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  // Every finger link is inside the box at the start.
  const std::vector<Eigen::Isometry3d> X_RL0 = hand_->model().LinkPoses(q0_);
  for (const char* link : {"f1_proximal", "f1_distal", "f2_proximal", "f2_distal", "f3_proximal", "f3_distal"}) {
    const int l = Link(link);
    ASSERT_NE(validator.shapes().link(l), nullptr) << link;
    ASSERT_GT(query.MaxPenetration(*validator.shapes().link(l), X_RL0[l], BodyFilter::kObject), 0.005) << link;
  }
  ValidationParams open = params_.validation;
  open.stuck_fingers = "open";
  const Eigen::VectorXd q_open = OpenFingersHalfway(*hand_, validator.shapes(), world, X_WR, q0_, open, query);
  for (const char* joint : {"f1_prox", "f2_prox", "f3_prox"}) {
    ASSERT_GT(Joint(q0_, joint), 0.1) << joint;
    EXPECT_EQ(Joint(q_open, joint), 0.0) << joint;  // the opening limit
  }
  ValidationParams stay = params_.validation;
  stay.stuck_fingers = "stay";
  const Eigen::VectorXd q_stay = OpenFingersHalfway(*hand_, validator.shapes(), world, X_WR, q0_, stay, query);
  EXPECT_EQ(q_stay, q0_);
  // A finger that starts clear is opened halfway to where it touches, either way: with the box
  // far above, each proximal joint goes halfway to its limit.
  const World far({{Body(box), At(0, 0, 2.0), true}});
  ContactQuery far_query(far);
  for (const ValidationParams& p : {open, stay}) {
    const Eigen::VectorXd q = OpenFingersHalfway(*hand_, validator.shapes(), far, X_WR, q0_, p, far_query);
    for (const char* joint : {"f1_prox", "f2_prox", "f3_prox"}) EXPECT_DOUBLE_EQ(Joint(q, joint), 0.5 * Joint(q0_, joint)) << joint;
  }
}

// The straight approach for motion planners: the open hand slid along +x at palm height toward a
// plate across its path touches it when the palm cylinder (radius 45 mm about the root's z axis,
// z 0 to 80 mm) reaches the plate's near face: from x = -0.30 with the face at x = -0.155, after
// 0.100 m. The plate spans z 5 to 45 mm, below every finger link.
TEST_F(BarrettValidation, AStraightApproachIsBlockedWhereThePalmMeetsAPlate) {
  const Primitive plate = Primitive::Box({0.01, 0.4, 0.04});
  const Primitive object = Primitive::Box({0.02, 0.02, 0.02});
  const Eigen::Isometry3d from = At(-0.30, 0, 0), to = At(0, 0, 0);
  {
    const World world({{Body(object), At(0.5, 0.5, 0.5), true}, {Body(plate), At(-0.15, 0, 0.025), false}});
    const ApproachCheck c = CheckStraightApproach(*hand_, world, from, to, q0_, 0.001, 0.001);
    EXPECT_FALSE(c.clear);
    EXPECT_NEAR(c.blocked_at, 0.100, 0.0015);
    EXPECT_EQ(c.link, Link("palm"));
    EXPECT_EQ(c.body, 1);
  }
  {
    // The plate moved aside: clear, every millimetre checked.
    const World world({{Body(object), At(0.5, 0.5, 0.5), true}, {Body(plate), At(-0.15, 0.5, 0.025), false}});
    const ApproachCheck c = CheckStraightApproach(*hand_, world, from, to, q0_, 0.001, 0.001);
    EXPECT_TRUE(c.clear);
    EXPECT_EQ(c.steps, 301);
  }
}

}  // namespace
}  // namespace graspsynth
