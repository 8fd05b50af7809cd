// Bad sidecars and preshape sets: each problem gets one message with file:line:column, the key
// path and what was expected. And the bundled preshapes' admissibility.
#include <gtest/gtest.h>

#include <optional>

#include "hand/hand.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

using testing::SourceDir;
using testing::WriteText;

// A minimal valid Barrett sidecar (line numbers matter to the tests below).
const char kSidecar[] =
    "name: barrett\n"                                                                   // 1
    "urdf: barrett.urdf\n"                                                              // 2
    "approach_frame:\n"                                                                 // 3
    "  link: palm\n"                                                                    // 4
    "  pose: {position: [0, 0, 0.080], orientation: [1, 0, 0, 0]}\n"                    // 5
    "fixed_part:\n"                                                                     // 6
    "  links: [palm]\n"                                                                 // 7
    "  cylinder: {radius: 0.067, length: 0.080}\n"                                      // 8
    "fingers:\n"                                                                        // 9
    "  - {name: f1, joints: [f1_spread, f1_prox, f1_dist], distal_links: [f1_distal]}\n"  // 10
    "  - {name: f2, joints: [f2_spread, f2_prox, f2_dist], distal_links: [f2_distal]}\n"  // 11
    "  - {name: f3, joints: [f3_prox, f3_dist], distal_links: [f3_distal]}\n"           // 12
    "closing: {f1_prox: 1, f2_prox: 1, f3_prox: 1, f1_dist: 1, f2_dist: 1, f3_dist: 1}\n"  // 13
    "couplings:\n"                                                                      // 14
    "  - {joint: f1_dist, leader: f1_prox, ratio: 0.3333333333, offset: 0.733, breakaway: true}\n"  // 15
    "  - {joint: f2_dist, leader: f2_prox, ratio: 0.3333333333, offset: 0.733, breakaway: true}\n"  // 16
    "  - {joint: f3_dist, leader: f3_prox, ratio: 0.3333333333, offset: 0.733, breakaway: true}\n"  // 17
    "  - {joint: f2_spread, leader: f1_spread, ratio: 1.0, offset: 0.0}\n"              // 18
    "l_max: 0.120\n"                                                                    // 19
    "preshapes: preshapes.yaml\n";                                                      // 20

const char kPreshapes[] =
    "hand: barrett.yaml\n"            // 1
    "preshapes:\n"                    // 2
    "  mug:\n"                        // 3
    "    f1_spread: 0.0\n"            // 4
    "    f1_prox: 0.05\n"             // 5
    "    f2_prox: 0.05\n"             // 6
    "    f3_prox: 0.05\n";            // 7

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Writes the hand folder and loads the sidecar; returns every diagnostic, one per line.
std::string LoadErrors(const std::string& sidecar, const std::string& preshapes, std::filesystem::path* dir_out = nullptr) {
  const auto dir = testing::FreshTempDir("sidecar");
  std::filesystem::copy_file(SourceDir() / "hands/barrett/barrett.urdf", dir / "barrett.urdf");
  WriteText(dir / "barrett.yaml", sidecar);
  WriteText(dir / "preshapes.yaml", preshapes);
  if (dir_out) *dir_out = dir;
  Diagnostics d;
  auto hand = Hand::Load(dir / "barrett.yaml", d);
  EXPECT_EQ(hand.has_value(), !d.HasErrors());
  return d.FormatAll();
}

TEST(Sidecar, TheMinimalSidecarIsValid) { EXPECT_EQ(LoadErrors(kSidecar, kPreshapes), ""); }

TEST(Sidecar, PreshapeNamesAJointTheUrdfLacks) {
  std::filesystem::path dir;
  const std::string errors = LoadErrors(kSidecar, Replace(kPreshapes, "    f3_prox: 0.05\n", "    f3_prox: 0.05\n    f4_prox: 0.1\n"), &dir);
  EXPECT_NE(errors.find((dir / "preshapes.yaml").string() +
                        ":8:14: error: at 'preshapes.mug.f4_prox': preshape 'mug' sets joint 'f4_prox', which the URDF "
                        "does not have (it has: f1_spread, f1_prox, f2_prox, f3_prox)"),
            std::string::npos)
      << errors;
}

TEST(Sidecar, PreshapeValueOutsideTheJointLimits) {
  const std::string errors = LoadErrors(kSidecar, Replace(kPreshapes, "f1_prox: 0.05", "f1_prox: 3.0"));
  EXPECT_NE(errors.find("preshapes.yaml:5:14: error: at 'preshapes.mug.f1_prox': expected a number in [0, 2.443], got 3"),
            std::string::npos)
      << errors;
}

TEST(Sidecar, PreshapeSetsACouplingFollower) {
  const std::string errors = LoadErrors(kSidecar, Replace(kPreshapes, "    f3_prox: 0.05\n", "    f3_prox: 0.05\n    f1_dist: 0.9\n"));
  EXPECT_NE(errors.find("at 'preshapes.mug.f1_dist': preshape 'mug' sets joint 'f1_dist', which follows 'f1_prox' through "
                        "a coupling (set 'f1_prox' instead)"),
            std::string::npos)
      << errors;
}

TEST(Sidecar, PreshapeMissesAnActuatedJoint) {
  const std::string errors = LoadErrors(kSidecar, Replace(kPreshapes, "    f3_prox: 0.05\n", ""));
  EXPECT_NE(errors.find("preshapes.yaml:4:5: error: at 'preshapes.mug': preshape 'mug' does not set f3_prox"), std::string::npos)
      << errors;
}

TEST(Sidecar, PreshapeNaNIsRejected) {
  const std::string errors = LoadErrors(kSidecar, Replace(kPreshapes, "f2_prox: 0.05", "f2_prox: .nan"));
  EXPECT_NE(errors.find("preshapes.yaml:6:14: error: at 'preshapes.mug.f2_prox': expected a finite number, got '.nan'"),
            std::string::npos)
      << errors;
}

TEST(Sidecar, UnknownLinkInTheApproachFrame) {
  const std::string errors = LoadErrors(Replace(kSidecar, "  link: palm", "  link: hand"), kPreshapes);
  EXPECT_NE(errors.find("barrett.yaml:4:9: error: at 'approach_frame.link': link 'hand' does not exist in the URDF (it has: "
                        "palm, "),
            std::string::npos)
      << errors;
}

TEST(Sidecar, UnknownJointInClosing) {
  const std::string errors = LoadErrors(Replace(kSidecar, "f3_dist: 1}", "f4_dist: 1}"), kPreshapes);
  EXPECT_NE(errors.find("at 'closing.f4_dist': joint 'f4_dist' does not exist in the URDF (it has: f1_spread, f1_prox, f1_dist,"),
            std::string::npos)
      << errors;
}

TEST(Sidecar, UnknownKeyNamesTheAllowedOnes) {
  const std::string errors = LoadErrors(Replace(kSidecar, "l_max: 0.120\n", "l_max: 0.120\nlmax: 0.1\n"), kPreshapes);
  EXPECT_NE(errors.find("barrett.yaml:20:1: error: at 'lmax': unknown key 'lmax' (did you mean 'l_max'? expected one of: "), std::string::npos) << errors;
}

TEST(Sidecar, CylinderThatDoesNotBoundThePalm) {
  const std::string errors = LoadErrors(Replace(kSidecar, "radius: 0.067", "radius: 0.050"), kPreshapes);
  EXPECT_NE(errors.find("barrett.yaml:8:13: error: at 'fixed_part.cylinder': radius 0.0500 does not bound the fixed part (its "
                        "geometry reaches 0.0663 m from the approach axis; expected radius >= 0.0663)"),
            std::string::npos)
      << errors;
}

TEST(Sidecar, FixedLinkMovedByAClosingJoint) {
  const std::string errors = LoadErrors(Replace(kSidecar, "links: [palm]", "links: [palm, f3_proximal]"), kPreshapes);
  EXPECT_NE(errors.find("at 'fixed_part.links': fixed link 'f3_proximal' is moved relative to the approach link by joint "
                        "'f3_prox'"),
            std::string::npos)
      << errors;
  // A spread joint (not a closing joint) moves the knuckle: not fixed either.
  const std::string spread = LoadErrors(Replace(kSidecar, "links: [palm]", "links: [palm, f1_knuckle]"), kPreshapes);
  EXPECT_NE(spread.find("fixed link 'f1_knuckle' is moved relative to the approach link by joint 'f1_spread'"), std::string::npos)
      << spread;
}

// fixed_part.held: more of the hand that stays still while the fingers close (a wrist, a forearm
// behind it), each with a cylinder in its own link's frame that must bound it; X tests them too.
TEST(Sidecar, HeldCylindersMustBoundTheirLinkAndStayStill) {
  const std::string held = "  cylinder: {radius: 0.067, length: 0.080}\n  held:\n    - {link: palm, radius: R, length: 0.080, pose: {position: [0, 0, 0.080], orientation: [1, 0, 0, 0]}}\n";
  auto with = [&](const std::string& radius, const std::string& link) {
    std::string h = Replace(held, "radius: R", "radius: " + radius);
    h = Replace(h, "link: palm", "link: " + link);
    return Replace(kSidecar, "  cylinder: {radius: 0.067, length: 0.080}\n", h);
  };
  EXPECT_EQ(LoadErrors(with("0.067", "palm"), kPreshapes), "");
  const std::string thin = LoadErrors(with("0.050", "palm"), kPreshapes);
  EXPECT_NE(thin.find("barrett.yaml:10:7: error: at 'fixed_part.held[0]': the cylinder (radius 0.0500, length 0.0800) does not "
                      "bound link 'palm' (its geometry reaches 0.0663 m from the axis"),
            std::string::npos)
      << thin;
  const std::string moving = LoadErrors(with("0.067", "f3_proximal"), kPreshapes);
  EXPECT_NE(moving.find("at 'fixed_part.held[0]': held link 'f3_proximal' is moved by the closing joint 'f3_prox' (expected a "
                        "link that stays still while the fingers close)"),
            std::string::npos)
      << moving;
  const std::string unknown = LoadErrors(with("0.067", "no_such_link"), kPreshapes);
  EXPECT_NE(unknown.find("no_such_link"), std::string::npos) << unknown;
}

// The Shadow hand's held wrist and forearm: their cylinders, placed at a preshape, contain the
// links' collision geometry there (so X is tested where the links are), after the palm's own.
TEST(Sidecar, ShadowWristCylindersHoldTheWristAndForearmAtAPreshape) {
  Diagnostics d;
  const auto hand = Hand::Load(SourceDir() / "hands/shadow/shadow.yaml", d);
  ASSERT_TRUE(hand) << d.FormatAll();
  ASSERT_EQ(hand->sidecar().held.size(), 2u);
  for (const Preshape& p : hand->preshapes()) {
    const Eigen::VectorXd q = hand->Configuration(p.values);
    const std::vector<PlacedCylinder> c = hand->WristCylinders(q);
    ASSERT_EQ(c.size(), 3u);
    EXPECT_TRUE(c[0].X_HC.isApprox(Eigen::Isometry3d::Identity()));
    const std::vector<Eigen::Isometry3d> X_HL = hand->LinkPosesInHand(q);
    for (size_t k = 0; k < 2; ++k) {
      const HeldCylinder& h = hand->sidecar().held[k];
      const int link = hand->model().LinkIndex(h.link);
      // Every collision vertex of the link, in H, lies in its placed cylinder.
      for (const PosedPrimitive& prim : hand->model().links()[link].collision.primitives) {
        for (const Eigen::Vector3d& v : Tessellate(prim.shape, 0.002).vertices) {
          const Eigen::Vector3d p_C = c[k + 1].X_HC.inverse() * (X_HL[link] * prim.X_BP * v);
          EXPECT_LE(std::hypot(p_C.x(), p_C.y()), c[k + 1].cylinder.radius + 1e-9) << p.name << " " << h.link;
          EXPECT_LE(p_C.z(), 1e-9) << p.name << " " << h.link;
          EXPECT_GE(p_C.z(), -c[k + 1].cylinder.length - 1e-9) << p.name << " " << h.link;
        }
      }
    }
  }
}

TEST(Sidecar, ZeroQuaternionIsAnErrorAndNonUnitIsNormalised) {
  const std::string zero = LoadErrors(Replace(kSidecar, "orientation: [1, 0, 0, 0]", "orientation: [0, 0, 0, 0]"), kPreshapes);
  EXPECT_NE(zero.find("barrett.yaml:5:48: error: at 'approach_frame.pose.orientation': expected a unit quaternion [w, x, y, z], "
                      "got the zero quaternion"),
            std::string::npos)
      << zero;
  const std::string scaled = LoadErrors(Replace(kSidecar, "orientation: [1, 0, 0, 0]", "orientation: [2, 0, 0, 0]"), kPreshapes);
  EXPECT_NE(scaled.find("warning: at 'approach_frame.pose.orientation': quaternion has norm 2, not 1; normalised"),
            std::string::npos)
      << scaled;
  EXPECT_EQ(scaled.find("error"), std::string::npos) << scaled;
}

TEST(Sidecar, CouplingCycle) {
  const std::string errors =
      LoadErrors(Replace(kSidecar, "  - {joint: f2_spread, leader: f1_spread, ratio: 1.0, offset: 0.0}\n",
                         "  - {joint: f2_spread, leader: f1_spread, ratio: 1.0, offset: 0.0}\n"
                         "  - {joint: f1_spread, leader: f2_spread, ratio: 1.0, offset: 0.0}\n"),
                 kPreshapes);
  EXPECT_NE(errors.find("couplings form a cycle"), std::string::npos) << errors;
}

TEST(Sidecar, MissingUrdfFile) {
  const std::string errors = LoadErrors(Replace(kSidecar, "urdf: barrett.urdf", "urdf: nothere.urdf"), kPreshapes);
  EXPECT_NE(errors.find("barrett.yaml:2:7: error: at 'urdf': file '"), std::string::npos) << errors;
  EXPECT_NE(errors.find("nothere.urdf' does not exist"), std::string::npos) << errors;
}

TEST(Sidecar, EveryProblemIsReportedNotJustTheFirst) {
  std::string sidecar = Replace(kSidecar, "  link: palm", "  link: hand");
  sidecar = Replace(sidecar, "l_max: 0.120", "l_max: -1");
  sidecar = Replace(sidecar, "f3_dist: 1}", "f9_dist: 1}");
  const std::string errors = LoadErrors(sidecar, kPreshapes);
  EXPECT_NE(errors.find("link 'hand'"), std::string::npos) << errors;
  EXPECT_NE(errors.find("at 'l_max': expected a number in (0, inf), got -1"), std::string::npos) << errors;
  EXPECT_NE(errors.find("joint 'f9_dist'"), std::string::npos) << errors;
}

Params DefaultParams() { return Params{}; }

TEST(Admissibility, EveryBundledPreshapeIsAdmissible) {
  for (const char* sidecar : {"barrett/barrett.yaml", "shadow/shadow.yaml"}) {
    Diagnostics d;
    auto hand = Hand::Load(SourceDir() / "hands" / sidecar, d);
    ASSERT_TRUE(hand.has_value()) << sidecar;
    ASSERT_GE(hand->preshapes().size(), 4u) << sidecar;
    for (const Preshape& p : hand->preshapes()) {
      const Admissibility a = CheckAdmissible(*hand, p, DefaultParams());
      EXPECT_TRUE(a.admissible) << sidecar << " " << p.name << ": " << a.explanation;
      EXPECT_GE(a.fingertip_points, 6) << sidecar << " " << p.name;
    }
  }
}

TEST(Admissibility, PaddleWithAllFingersSideBySideIsNot) {
  Diagnostics d;
  auto hand = Hand::Load(SourceDir() / "hands/barrett/barrett.yaml", d);
  ASSERT_TRUE(hand.has_value());
  const std::vector<Preshape> bad = LoadPreshapes(SourceDir() / "tests/data/barrett_preshapes_bad.yaml", *hand, d);
  ASSERT_EQ(bad.size(), 1u);
  const Admissibility a = CheckAdmissible(*hand, bad[0], DefaultParams());
  EXPECT_FALSE(a.admissible) << a.explanation;
  EXPECT_GE(a.fingertip_points, 6);
}

// The Barrett hand at its `mug` preshape, with the default parameters: its hand samples.
class BarrettAtMug : public ::testing::Test {
 protected:
  void SetUp() override {
    Diagnostics d;
    hand = Hand::Load(SourceDir() / "hands/barrett/barrett.yaml", d);
    ASSERT_TRUE(hand.has_value()) << d.FormatAll();
    q = hand->Configuration(*hand->FindPreshape("mug"));
  }
  std::optional<Hand> hand;
  Eigen::VectorXd q;
  const Params params;
};

TEST_F(BarrettAtMug, SpacingDirectionsAndDeterminism) {
  const HandSamples a = SampleHandSurface(*hand, q, params.sampling);
  const HandSamples b = SampleHandSurface(*hand, q, params.sampling);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i].p, b.points[i].p);
  // Palm samples lie on the palm's contact face and point along the approach axis.
  const int palm = hand->model().LinkIndex("palm");
  int on_palm = 0;
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_NEAR(a.points[i].n.norm(), 1.0, 1e-12);
    if (a.link[i] != palm) continue;
    ++on_palm;
    EXPECT_GT(a.points[i].n.z(), std::cos(params.sampling.hand_facing_angle) - 1e-12);
  }
  // The palm face (r = 0.045) at 10 mm spacing holds tens of samples, not hundreds.
  EXPECT_GT(on_palm, 20);
  EXPECT_LT(on_palm, 120);
  // Fingertip samples exist on every fingertip and face the closing side (-y for F1/F2 at spread 0).
  for (const char* tip : {"f1_distal", "f2_distal", "f3_distal"}) {
    const int link = hand->model().LinkIndex(tip);
    int count = 0;
    for (size_t i = 0; i < a.points.size(); ++i) {
      if (a.link[i] != link) continue;
      ++count;
      EXPECT_TRUE(a.distal[i]);
      const double sign = std::string(tip) == "f3_distal" ? 1.0 : -1.0;
      EXPECT_GT(sign * a.points[i].n.y(), 0.0) << tip;
    }
    EXPECT_GE(count, 3) << tip;
  }
}

TEST_F(BarrettAtMug, TheWholeSurfaceHoldsTheGraspingSideAndTheBackOfEveryLink) {
  const HandSamples grasping = SampleHandSurface(*hand, q, params.sampling);
  const HandSamples whole = SampleHandSurface(*hand, q, params.sampling, HandSide::kWhole);
  // The same draws, fewer dropped: the grasping side's points are the whole set's, in order.
  size_t k = 0;
  for (const DirectedPoint& w : whole.points) {
    if (k < grasping.points.size() && w.p == grasping.points[k].p) ++k;
  }
  EXPECT_EQ(k, grasping.points.size());
  EXPECT_GT(whole.points.size(), 2 * grasping.points.size());
  // The palm's back (normal against the approach) is in the whole set only.
  const int palm = hand->model().LinkIndex("palm");
  int back = 0;
  for (size_t i = 0; i < whole.points.size(); ++i) back += whole.link[i] == palm && whole.points[i].n.z() < -0.9;
  EXPECT_GT(back, 20);
  for (size_t i = 0; i < grasping.points.size(); ++i) EXPECT_FALSE(grasping.link[i] == palm && grasping.points[i].n.z() < -0.9);
}

}  // namespace
}  // namespace graspsynth
