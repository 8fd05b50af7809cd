// The two-handed virtual gripper (paper §VI): the HRP-3-like hands load, the left is the exact
// mirror of the right, the pair joins them on two virtual prismatic joints with the palms facing
// across the preshape's width, the X term's two wrist cylinders sit at the hands, the controller
// drives both hands onto a box at the hand-computed separation before curling the fingers, and
// bad pair sidecars get located errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "hand/hand.h"
#include "util/test_util.h"
#include "util/world_util.h"
#include "validate/controller.h"

namespace graspsynth {
namespace {

std::optional<Hand> LoadHand(const std::string& relative) {
  Diagnostics d;
  auto hand = Hand::Load(testing::SourceDir() / relative, d);
  EXPECT_TRUE(hand.has_value()) << d.FormatAll();
  EXPECT_FALSE(d.HasErrors()) << d.FormatAll();
  return hand;
}

double Dof(const Hand& hand, const Eigen::VectorXd& q, const std::string& joint) {
  return q[hand.model().joints()[hand.model().JointIndex(joint)].dof];
}

TEST(HandPair, TheLeftHandIsTheRightOneReflectedInItsPalmsXPlane) {
  auto right = LoadHand("hands/hrp3/hrp3_right.yaml"), left = LoadHand("hands/hrp3/hrp3_left.yaml");
  ASSERT_TRUE(right && left);
  const KinematicModel &mr = right->model(), &ml = left->model();
  ASSERT_EQ(mr.num_dofs(), 9);
  ASSERT_EQ(right->ActuatedJoints().size(), 6u);  // 6 finger DOF per hand, as the paper says
  ASSERT_EQ(mr.links().size(), ml.links().size());
  Rng rng(5);
  const Eigen::Matrix3d M = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  for (int trial = 0; trial < 20; ++trial) {
    std::map<std::string, double> vr, vl;
    for (const std::string& joint : right->ActuatedJoints()) {
      const JointInfo& j = mr.joints()[mr.JointIndex(joint)];
      const double value = rng.Uniform(j.lower, j.upper);
      vr[joint] = value;
      vl["l_" + joint.substr(2)] = value;
    }
    const auto Xr = mr.LinkPoses(right->Configuration(vr)), Xl = ml.LinkPoses(left->Configuration(vl));
    for (size_t l = 0; l < mr.links().size(); ++l) {
      const int k = ml.LinkIndex("l_" + mr.links()[l].name.substr(2));
      ASSERT_GE(k, 0) << mr.links()[l].name;
      // Every collision box corner of the right hand, reflected, is one of the left hand's.
      for (const PosedPrimitive& p : mr.links()[l].collision.primitives) {
        const Eigen::Vector3d c = M * (Xr[l] * p.X_BP).translation();
        const Eigen::Vector3d cl = (Xl[k] * ml.links()[k].collision.primitives.front().X_BP).translation();
        EXPECT_LT((c - cl).norm(), 1e-9) << mr.links()[l].name;
        const Eigen::Matrix3d R = M * (Xr[l] * p.X_BP).linear() * M;
        const Eigen::Matrix3d Rl = (Xl[k] * ml.links()[k].collision.primitives.front().X_BP).linear();
        // Boxes are symmetric: the mirrored box's axes match up to sign.
        EXPECT_LT((R.cwiseAbs() - Rl.cwiseAbs()).norm(), 1e-9) << mr.links()[l].name;
      }
    }
  }
}

TEST(HandPair, JoinsBothHandsWithPalmsFacingAcrossThePreshapesWidth) {
  auto pair = LoadHand("hands/hrp3/hrp3_pair.yaml");
  ASSERT_TRUE(pair);
  ASSERT_TRUE(pair->is_pair());
  EXPECT_EQ(pair->model().num_dofs(), 2 + 9 + 9);
  EXPECT_EQ(pair->ActuatedJoints().size(), 2u + 6 + 6);
  // The two slides come first among the fingers, so the controller drives them first.
  ASSERT_GE(pair->sidecar().fingers.size(), 2u);
  EXPECT_EQ(pair->sidecar().fingers[0].joints, std::vector<std::string>{"virtual_left_slide"});
  EXPECT_EQ(pair->sidecar().fingers[1].joints, std::vector<std::string>{"virtual_right_slide"});
  for (const char* name : {"carton", "jug"}) {
    const Preshape* p = pair->FindPreshape(name);
    ASSERT_NE(p, nullptr) << name;
    const Eigen::VectorXd q = pair->Configuration(*p);
    const double width = std::string(name) == "carton" ? 0.32 : 0.42;
    EXPECT_NEAR(pair->PairWidth(q), width, 1e-12) << name;
    EXPECT_NEAR(Dof(*pair, q, "virtual_left_slide"), 0.5 * (0.80 - width), 1e-12);
    // The two wrist cylinders: at (-+width/2, 0, 0) in H, each facing the other (+z of C along
    // +x for the left hand, -x for the right), the hands' own cylinders.
    const std::vector<PlacedCylinder> c = pair->WristCylinders(q);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_LT((c[0].X_HC.translation() - Eigen::Vector3d(-0.5 * width, 0, 0)).norm(), 1e-12);
    EXPECT_LT((c[1].X_HC.translation() - Eigen::Vector3d(0.5 * width, 0, 0)).norm(), 1e-12);
    EXPECT_LT((c[0].X_HC.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
    EXPECT_LT((c[1].X_HC.linear().col(2) + Eigen::Vector3d::UnitX()).norm(), 1e-12);
    // Each hand's fingers point along the pair's approach (+z of H): forward: y.
    EXPECT_LT((c[0].X_HC.linear().col(1) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
    EXPECT_LT((c[1].X_HC.linear().col(1) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(c[0].cylinder.radius, 0.061);
    EXPECT_DOUBLE_EQ(c[0].cylinder.length, 0.030);
  }
  // One hand has one cylinder, at H.
  auto barrett = LoadHand("hands/barrett/barrett.yaml");
  ASSERT_TRUE(barrett);
  const auto one = barrett->WristCylinders(barrett->Configuration(barrett->preshapes().front()));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(one[0].X_HC.isApprox(Eigen::Isometry3d::Identity()));
}

// Both hands stop on a box of known width at the hand-computed separation, before any finger
// moves; then the fingers curl onto its sides.
TEST(HandPair, TheControllerDrivesBothHandsOntoABoxAtItsWidthThenCurlsTheFingers) {
  auto pair = LoadHand("hands/hrp3/hrp3_pair.yaml");
  ASSERT_TRUE(pair);
  // Straight fingers, thumbs in the palm's plane: every finger lies behind its palm's face (its
  // boxes are 0.018-0.020 thick on the palm's 0.030 mid-plane), so the palms touch first.
  std::map<std::string, double> values;
  for (const std::string& joint : pair->ActuatedJoints()) values[joint] = 0.0;
  values["virtual_left_slide"] = values["virtual_right_slide"] = 0.5 * (0.80 - 0.32);
  const Eigen::VectorXd q0 = pair->Configuration(values);
  // A box 0.26 wide along H's x, centred between the hands, larger than the palms otherwise.
  const double width = 0.26;
  const World world({{testing::PrimitiveBody(Primitive::Box({width, 0.20, 0.40})), testing::At(0, 0, 0.05), true}});
  ContactQuery query(world);
  const HandShapes shapes(*pair);
  const Params params;
  const Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  // the virtual wrist = H = the root
  const ControllerResult r = CloseHand(*pair, shapes, world, X_WR, q0, params.validation, query);
  // Each palm's face meets its side of the box: slide = (max separation - width) / 2, to the
  // bisection's 10 µm and Bullet's 0.1 mm contact margin.
  const double expected = 0.5 * (0.80 - width);
  EXPECT_NEAR(Dof(*pair, r.q, "virtual_left_slide"), expected, 2e-4);
  EXPECT_NEAR(Dof(*pair, r.q, "virtual_right_slide"), expected, 2e-4);
  EXPECT_NEAR(pair->PairWidth(r.q), width, 4e-4);
  // The path: the slides move first, with every finger still at its preshape value, until both
  // have stopped; only then does any finger joint move.
  ASSERT_GE(r.path.size(), 3u);
  size_t first_finger_motion = r.path.size();
  for (size_t k = 1; k < r.path.size(); ++k) {
    for (const std::string& joint : pair->ActuatedJoints()) {
      if (joint.rfind("virtual_", 0) == 0) continue;
      if (Dof(*pair, r.path[k], joint) != 0.0 && first_finger_motion == r.path.size()) first_finger_motion = k;
    }
  }
  ASSERT_LT(first_finger_motion, r.path.size()) << "no finger moved";
  EXPECT_NEAR(Dof(*pair, r.path[first_finger_motion - 1], "virtual_left_slide"), expected, 2e-4);
  EXPECT_NEAR(Dof(*pair, r.path[first_finger_motion - 1], "virtual_right_slide"), expected, 2e-4);
  // Both palms touch the box at the end, and the fingers curled (flexed) onto it.
  const KinematicModel& m = pair->model();
  for (const char* link : {"l_palm", "r_palm"}) {
    EXPECT_NE(std::find(r.touching_links.begin(), r.touching_links.end(), m.LinkIndex(link)), r.touching_links.end()) << link;
  }
  for (const char* joint : {"l_index_mcp", "r_index_mcp", "l_middle_mcp", "r_middle_mcp"}) {
    EXPECT_GT(Dof(*pair, r.q, joint), 0.0) << joint;
  }
}

// The committed HRP-3-like hands are exactly what their generator writes.
TEST(HandPair, TheHrp3FilesAreTheGeneratorsOutput) {
  const auto dir = testing::FreshTempDir("hrp3_hands");
  const std::string command =
      "python3 " + (testing::SourceDir() / "scripts/make_hrp3_hands.py").string() + " " + dir.string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(testing::ReadText(entry.path()), testing::ReadText(testing::SourceDir() / "hands/hrp3" / entry.path().filename()))
        << entry.path().filename();
  }
  EXPECT_EQ(files, 6);
  std::filesystem::remove_all(dir);
}

// Bad pair sidecars: each gets one located error (file:line), and no hand.
struct BadPair {
  std::string name, sidecar, preshapes, message;
};

class BadPairSidecar : public ::testing::TestWithParam<BadPair> {};

TEST_P(BadPairSidecar, IsALocatedError) {
  const BadPair& c = GetParam();
  const auto dir = testing::FreshTempDir("bad_pair_" + c.name);
  const std::filesystem::path hands = testing::SourceDir() / "hands/hrp3";
  std::string sidecar = c.sidecar;
  for (size_t at; (at = sidecar.find("HANDS")) != std::string::npos;) sidecar.replace(at, 5, hands.string());
  std::ofstream(dir / "pair.yaml") << sidecar;
  std::ofstream(dir / "pair_preshapes.yaml") << c.preshapes;
  Diagnostics d;
  auto hand = Hand::Load(dir / "pair.yaml", d);
  EXPECT_FALSE(hand.has_value());
  const std::string all = d.FormatAll();
  EXPECT_NE(all.find(c.message), std::string::npos) << all;
  // Located: the message names a file and a line.
  EXPECT_NE(all.find(".yaml:"), std::string::npos) << all;
  std::filesystem::remove_all(dir);
}

const char kGoodPreshapes[] =
    "hand: pair.yaml\n"
    "preshapes:\n"
    "  flat:\n"
    "    width: 0.32\n"
    "    left: {l_index_mcp: 0.2, l_index_pip: 0.2, l_middle_mcp: 0.2, l_middle_pip: 0.2, l_thumb_rot: 0, l_thumb_mcp: 0}\n"
    "    right: {r_index_mcp: 0.2, r_index_pip: 0.2, r_middle_mcp: 0.2, r_middle_pip: 0.2, r_thumb_rot: 0, r_thumb_mcp: 0}\n";

std::string Sidecar(const std::string& pair_body) {
  return "name: test_pair\npair:\n" + pair_body + "preshapes: pair_preshapes.yaml\n";
}
const std::string kBoth = "  left: HANDS/hrp3_left.yaml\n  right: HANDS/hrp3_right.yaml\n";
const std::string kRest = "  forward: y\n  max_separation: 0.8\n  min_separation: 0.02\n";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadPairSidecar,
    ::testing::Values(
        BadPair{"names_itself", Sidecar("  left: pair.yaml\n  right: HANDS/hrp3_right.yaml\n" + kRest), kGoodPreshapes,
                "is itself a pair (expected a one-hand sidecar)"},
        BadPair{"one_hand_missing", Sidecar("  left: HANDS/hrp3_left.yaml\n" + kRest), kGoodPreshapes,
                "missing required key 'right'"},
        BadPair{"unequal_fingers", Sidecar("  left: HANDS/hrp3_left.yaml\n  right: " +
                                           (testing::SourceDir() / "hands/shadow/shadow.yaml").string() + "\n" + kRest),
                kGoodPreshapes, "fingers and the left hand"},
        BadPair{"same_hand_twice", Sidecar("  left: HANDS/hrp3_left.yaml\n  right: HANDS/hrp3_left.yaml\n" + kRest),
                kGoodPreshapes, "expected distinct link and joint names"},
        BadPair{"negative_width", Sidecar(kBoth + kRest), Replace(kGoodPreshapes, "width: 0.32", "width: -0.1"),
                "expected a number in (0.02, 0.8]"},
        BadPair{"wider_than_the_slides", Sidecar(kBoth + kRest), Replace(kGoodPreshapes, "width: 0.32", "width: 0.95"),
                "expected a number in (0.02, 0.8]"},
        BadPair{"min_above_max", Sidecar(kBoth + "  forward: y\n  max_separation: 0.3\n  min_separation: 0.5\n"),
                kGoodPreshapes, "is not below max_separation"},
        BadPair{"bad_forward", Sidecar(kBoth + "  forward: z\n  max_separation: 0.8\n  min_separation: 0.02\n"),
                kGoodPreshapes, "forward"},
        BadPair{"hand_values_missing", Sidecar(kBoth + kRest),
                Replace(kGoodPreshapes, ", r_thumb_mcp: 0}", "}"), "does not set r_thumb_mcp"},
        BadPair{"unknown_joint", Sidecar(kBoth + kRest), Replace(kGoodPreshapes, "l_thumb_rot: 0", "l_thumb_spin: 0"),
                "l_thumb_spin"}),
    [](const ::testing::TestParamInfo<BadPair>& info) { return info.param.name; });

}  // namespace
}  // namespace graspsynth
