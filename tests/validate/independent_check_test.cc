// Tests of the independent re-checker itself: hand-made grasp files around one consistent grasp
// (a Barrett hand holding a box between its three proximal links), each broken in one way, and
// the checker's geometry against the library's as an oracle.
#include "validate/independent_check.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <sstream>

#include "core/diagnostics.h"
#include "forceclosure/force_closure.h"
#include "hand/urdf_model.h"
#include "scene/scene.h"
#include "util/test_util.h"

namespace graspsynth::testing {
namespace {

std::string N(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  return buffer;
}
std::string V(const Eigen::Vector3d& v) { return "[" + N(v.x()) + ", " + N(v.y()) + ", " + N(v.z()) + "]"; }

std::string Problems(const RecheckReport& r) {
  std::string out;
  for (const std::string& p : r.problems) out += "  " + p + "\n";
  return out;
}

// The number (in mm) right after `prefix` in the first problem that has it; NaN if none does.
double MillimetresAfter(const RecheckReport& r, const std::string& prefix) {
  for (const std::string& p : r.problems) {
    if (const size_t at = p.find(prefix); at != std::string::npos) return std::stod(p.substr(at + prefix.size()));
  }
  return std::nan("");
}

bool Mentions(const RecheckReport& r, const std::vector<std::string>& words) {
  for (const std::string& p : r.problems) {
    bool all = true;
    for (const std::string& w : words) all = all && p.find(w) != std::string::npos;
    if (all) return true;
  }
  return false;
}

// The fixture's geometry (hands/NOTES.md, barrett.urdf). At spread 0 and proximal joints π/2
// (0 is flat-open; the distal values 0.733 are written explicitly, not the coupled π/6 + 0.733) the
// proximal links are upright boxes 25 x 20 x 80 mm: F1 at x 12.5..37.5 mm and F2 at
// x -37.5..-12.5 mm, both at y 40..60 mm; F3 at x ±12.5 mm, y -60..-40 mm; all at z 70.4..150.4 mm.
// The object box spans y ±40.1 mm, so each proximal link presses 0.1 mm into it, and z 100..140
// mm, clear of the knuckles (top 85.4 mm) and of the fingertips (1.8 mm away at the distal
// joints at 0.733 rad).
const Eigen::Vector3d kBoxSize(0.06, 0.0802, 0.04);
const Eigen::Vector3d kBoxCentre(0, 0, 0.12);

struct WrittenContact {
  Eigen::Vector3d p, n;
  std::string link;
};

struct WrittenGrasp {
  bool valid{true};
  std::string reason{"ok"};
  std::optional<Eigen::Isometry3d> root_pose{Eigen::Isometry3d::Identity()};
  std::map<std::string, double> joints{{"f1_spread", 0}, {"f1_prox", M_PI / 2}, {"f1_dist", 0.733}, {"f2_spread", 0},
                                       {"f2_prox", M_PI / 2}, {"f2_dist", 0.733}, {"f3_prox", M_PI / 2}, {"f3_dist", 0.733}};
  std::vector<WrittenContact> contacts{{{0.02, 0.0401, 0.12}, {0, 1, 0}, "f1_proximal"},
                                       {{-0.02, 0.0401, 0.12}, {0, 1, 0}, "f2_proximal"},
                                       {{0, -0.0401, 0.12}, {0, -1, 0}, "f3_proximal"}};
  std::optional<double> epsilon;  ///< unset: the hull test's value for the contacts
};

double MaxRadius() { return 0.5 * kBoxSize.norm(); }

double HullEpsilon(const std::vector<WrittenContact>& contacts, double friction) {
  std::vector<ContactPoint> points;
  for (const WrittenContact& c : contacts) points.push_back({c.p, -c.n.normalized()});
  ForceClosureOptions options;
  options.friction = friction;
  return WrenchHullTest(WrenchMatrix(points, kBoxCentre, MaxRadius(), options)).epsilon;
}

class RecheckTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = FreshTempDir("recheck"); }

  // A scene: the box object, a far-away wall, and any extra obstacles (YAML list items).
  std::filesystem::path Scene(const std::string& extra_obstacles = "") {
    std::ostringstream s;
    s << "object:\n  primitive: {type: box, size: " << V(kBoxSize) << "}\n"
      << "  pose: {position: " << V(kBoxCentre) << ", orientation: [1, 0, 0, 0]}\n"
      << "obstacles:\n"
      << "  - name: wall\n    primitive: {type: box, size: [0.1, 0.1, 0.1]}\n"
      << "    pose: {position: [0.5, 0, 0], orientation: [1, 0, 0, 0]}\n"
      << extra_obstacles << "hand: " << (SourceDir() / "hands/barrett/barrett.yaml").string() << "\npreshape: mug\n";
    return WriteText(dir_ / ("scene" + std::to_string(files_++) + ".yaml"), s.str());
  }

  // A grasp file in SPEC §8's shape with the keys the checker reads. The URDF path is relative,
  // to the source tree, as `graspsynth run` writes it when run from there.
  std::filesystem::path File(const std::filesystem::path& scene, const std::vector<WrittenGrasp>& grasps,
                             double friction = 0.75) {
    std::ostringstream s;
    s << "{\"schema\": \"graspsynth.grasps/1\", \"scene\": \"" << scene.string() << "\", \"hand\": \"barrett\", "
      << "\"urdf\": \"hands/barrett/barrett.urdf\",\n"
      << " \"params\": {\"force_closure.friction\": " << N(friction) << ", \"force_closure.pyramid_edges\": 8, "
      << "\"validation.penetration_tolerance\": 0.001},\n"
      << " \"object\": {\"centroid\": " << V(kBoxCentre) << ", \"max_radius\": " << N(MaxRadius()) << "},\n"
      << " \"grasps\": [";
    for (size_t i = 0; i < grasps.size(); ++i) {
      const WrittenGrasp& g = grasps[i];
      s << (i ? ",\n" : "\n") << "  {\"rank\": " << i + 1 << ", \"valid\": " << (g.valid ? "true" : "false")
        << ", \"reason\": \"" << g.reason << "\", \"epsilon\": "
        << N(g.epsilon.value_or(g.contacts.empty() ? 0.0 : HullEpsilon(g.contacts, friction))) << ",\n   \"root_pose\": ";
      if (g.root_pose) {
        const Eigen::Quaterniond q(g.root_pose->linear());
        s << "{\"position\": " << V(g.root_pose->translation()) << ", \"orientation\": [" << N(q.w()) << ", " << N(q.x())
          << ", " << N(q.y()) << ", " << N(q.z()) << "]}";
      } else {
        s << "null";
      }
      s << ",\n   \"joints\": {";
      bool first = true;
      for (const auto& [name, value] : g.joints) {
        s << (first ? "" : ", ") << "\"" << name << "\": " << N(value);
        first = false;
      }
      s << "},\n   \"contacts\": [";
      for (size_t k = 0; k < g.contacts.size(); ++k) {
        const WrittenContact& c = g.contacts[k];
        s << (k ? ", " : "") << "{\"position\": " << V(c.p) << ", \"normal\": " << V(c.n) << ", \"link\": \"" << c.link
          << "\"}";
      }
      s << "]}";
    }
    s << "\n ]\n}\n";
    return WriteText(dir_ / ("grasps" + std::to_string(files_++) + ".json"), s.str());
  }

  std::filesystem::path dir_;
  int files_{0};
};

TEST_F(RecheckTest, ConsistentGraspPasses) {
  const WrittenGrasp g;
  ASSERT_GT(HullEpsilon(g.contacts, 0.75), 0) << "the fixture's contacts should be in force closure";
  const RecheckReport r = RecheckGraspFile(File(Scene(), {g}));
  EXPECT_EQ(r.grasps, 1);
  EXPECT_EQ(r.valid, 1);
  EXPECT_TRUE(r.problems.empty()) << Problems(r);
}

TEST_F(RecheckTest, GraspsMarkedInvalidAreNotChecked) {
  // The hand inside the wall, no contacts: everything wrong, but not claimed valid.
  WrittenGrasp in_wall;
  in_wall.valid = false;
  in_wall.reason = "obstacle_collision";
  in_wall.root_pose->translation() = Eigen::Vector3d(0.5, 0, -0.04);
  in_wall.contacts.clear();
  WrittenGrasp none = in_wall;
  none.reason = "no_candidate";
  none.root_pose.reset();
  const std::filesystem::path scene = Scene();
  const RecheckReport r = RecheckGraspFile(File(scene, {in_wall, none}));
  EXPECT_EQ(r.grasps, 2);
  EXPECT_EQ(r.valid, 0);
  EXPECT_TRUE(r.problems.empty()) << Problems(r);

  // The same hand claimed valid is reported.
  in_wall.valid = true;
  in_wall.reason = "ok";
  const RecheckReport claimed = RecheckGraspFile(File(scene, {in_wall}));
  EXPECT_EQ(claimed.valid, 1);
  EXPECT_TRUE(Mentions(claimed, {"palm", "penetrates obstacle 'wall'"})) << Problems(claimed);
  EXPECT_TRUE(Mentions(claimed, {"not in force closure"})) << Problems(claimed);
  EXPECT_FALSE(Mentions(claimed, {"reason"})) << Problems(claimed);
}

TEST_F(RecheckTest, FingerInsideAnObstacleIsReported) {
  // A pin (sphere r 8 mm) at the centre of F1's fingertip capsule: the distal joint at
  // (0.025, 0.05, 0.1454), the capsule's axis at 0.733 rad from +z toward -y, its centre 25 mm up.
  const Eigen::Vector3d centre(0.025, 0.05 - 0.025 * std::sin(0.733), 0.1454 + 0.025 * std::cos(0.733));
  const std::string pin = "  - name: pin\n    primitive: {type: sphere, radius: 0.008}\n    pose: {position: " +
                          V(centre) + ", orientation: [1, 0, 0, 0]}\n";
  const RecheckReport r = RecheckGraspFile(File(Scene(pin), {WrittenGrasp{}}));
  ASSERT_EQ(r.problems.size(), 1u) << Problems(r);
  // Bullet's depth between a sphere and a cylinder is good to a few hundredths of a mm.
  EXPECT_NEAR(MillimetresAfter(r, "link 'f1_distal' penetrates obstacle 'pin' by "), 17.5, 0.05) << Problems(r);
}

TEST_F(RecheckTest, PenetrationWithinTheToleranceIsAccepted) {
  // The pin moved to touch F1's fingertip 0.5 mm deep along +x: within the 1 mm of the file's
  // params; with the tolerance overridden to 0.2 mm it is reported.
  const Eigen::Vector3d centre(0.025 + 0.0095 + 0.008 - 0.0005, 0.05 - 0.025 * std::sin(0.733),
                               0.1454 + 0.025 * std::cos(0.733));
  const std::string pin = "  - name: pin\n    primitive: {type: sphere, radius: 0.008}\n    pose: {position: " +
                          V(centre) + ", orientation: [1, 0, 0, 0]}\n";
  const std::filesystem::path file = File(Scene(pin), {WrittenGrasp{}});
  const RecheckReport r = RecheckGraspFile(file);
  EXPECT_TRUE(r.problems.empty()) << Problems(r);
  RecheckOptions strict;
  strict.penetration_tolerance = 0.0002;
  const RecheckReport s = RecheckGraspFile(file, strict);
  ASSERT_EQ(s.problems.size(), 1u) << Problems(s);
  EXPECT_NEAR(MillimetresAfter(s, "link 'f1_distal' penetrates obstacle 'pin' by "), 0.5, 0.02) << Problems(s);
}

TEST_F(RecheckTest, ContactOffTheSurfaceIsReported) {
  WrittenGrasp g;
  g.contacts[0].p.y() += 0.005;  // 5 mm out of the object, still inside F1's link (y 40..60 mm)
  const RecheckReport r = RecheckGraspFile(File(Scene(), {g}));
  ASSERT_EQ(r.problems.size(), 1u) << Problems(r);
  EXPECT_TRUE(Mentions(r, {"contact 0 (link 'f1_proximal') is 5.000 mm from the object's surface"})) << Problems(r);
}

TEST_F(RecheckTest, ContactAwayFromItsLinkIsReported) {
  // On the object's surface, but F2's point credited to F1.
  WrittenGrasp g;
  g.contacts[1].link = "f1_proximal";
  const RecheckReport r = RecheckGraspFile(File(Scene(), {g}));
  EXPECT_TRUE(Mentions(r, {"contact 1 (link 'f1_proximal') is 32.500 mm from that link's collision geometry"}))
      << Problems(r);
  // F2's link touches the object and no contact names it any more.
  EXPECT_TRUE(Mentions(r, {"link 'f2_proximal' touches the object", "no contact names it"})) << Problems(r);
  EXPECT_FALSE(Mentions(r, {"object's surface"})) << Problems(r);
}

TEST_F(RecheckTest, TouchingLinkWithoutAContactIsReported) {
  WrittenGrasp g;
  g.contacts.erase(g.contacts.begin() + 1);  // F2 touches, nothing says so
  const RecheckReport r = RecheckGraspFile(File(Scene(), {g}));
  EXPECT_TRUE(Mentions(r, {"link 'f2_proximal' touches the object (signed distance -0.1", "no contact names it"}))
      << Problems(r);
  EXPECT_FALSE(Mentions(r, {"'f1_proximal' touches"})) << Problems(r);
}

TEST_F(RecheckTest, ContactsNotInForceClosureAreReported) {
  // Frictionless, three contacts along ±y cannot resist a push along x.
  WrittenGrasp g;
  g.epsilon = 0;
  const RecheckReport r = RecheckGraspFile(File(Scene(), {g}, 0.0));
  ASSERT_EQ(r.problems.size(), 1u) << Problems(r);
  EXPECT_TRUE(Mentions(r, {"3 contacts are not in force closure by the hull test"})) << Problems(r);
}

TEST_F(RecheckTest, WrongEpsilonIsReported) {
  WrittenGrasp g;
  g.epsilon = HullEpsilon(g.contacts, 0.75) * (1 + 1e-4);
  const RecheckReport r = RecheckGraspFile(File(Scene(), {g}));
  ASSERT_EQ(r.problems.size(), 1u) << Problems(r);
  EXPECT_TRUE(Mentions(r, {"written epsilon"})) << Problems(r);
  // Within the relative 1e-6 it is accepted.
  g.epsilon = HullEpsilon(g.contacts, 0.75) * (1 + 1e-8);
  EXPECT_TRUE(RecheckGraspFile(File(Scene(), {g})).problems.empty());
}

TEST_F(RecheckTest, BadNormalsAreReported) {
  WrittenGrasp inward;
  inward.contacts[2].n = Eigen::Vector3d(0, 1, 0);
  const RecheckReport r = RecheckGraspFile(File(Scene(), {inward}));
  EXPECT_TRUE(Mentions(r, {"contact 2", "180 deg", "points into the object"})) << Problems(r);

  WrittenGrasp sideways;
  sideways.contacts[2].n = Eigen::Vector3d(1, 0, 0);
  EXPECT_TRUE(Mentions(RecheckGraspFile(File(Scene(), {sideways})), {"contact 2", "90 deg"}));

  WrittenGrasp long_normal;
  long_normal.contacts[0].n = Eigen::Vector3d(0, 1.01, 0);
  const RecheckReport l = RecheckGraspFile(File(Scene(), {long_normal}));
  EXPECT_TRUE(Mentions(l, {"contact 0", "length 1.01, not unit"})) << Problems(l);
  EXPECT_FALSE(Mentions(l, {"deg"})) << Problems(l);
}

TEST_F(RecheckTest, EdgeContactAcceptsEitherFaceNormal) {
  // A contact on the box's top edge above F1's link may carry the side's or the top's normal.
  WrittenGrasp g;
  g.contacts[0].p = Eigen::Vector3d(0.02, 0.0401, 0.14);
  for (const Eigen::Vector3d& n : {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)}) {
    g.contacts[0].n = n;
    const RecheckReport r = RecheckGraspFile(File(Scene(), {g}));
    EXPECT_FALSE(Mentions(r, {"deg"})) << Problems(r);
  }
}

TEST_F(RecheckTest, JointProblemsAreReported) {
  WrittenGrasp missing;
  missing.joints.erase("f3_dist");
  const RecheckReport m = RecheckGraspFile(File(Scene(), {missing}));
  ASSERT_EQ(m.problems.size(), 1u) << Problems(m);
  EXPECT_TRUE(Mentions(m, {"no value for URDF joint 'f3_dist'"}));

  WrittenGrasp extra;
  extra.joints["f4_prox"] = 0;
  extra.joints["f1_tip_fixed"] = 0;
  extra.joints["f1_prox"] = -0.01;
  extra.reason = "not_force_closure";
  const RecheckReport e = RecheckGraspFile(File(Scene(), {extra}));
  EXPECT_TRUE(Mentions(e, {"'f4_prox', which is not a non-fixed joint"})) << Problems(e);
  EXPECT_TRUE(Mentions(e, {"'f1_tip_fixed', which is not a non-fixed joint"})) << Problems(e);
  EXPECT_TRUE(Mentions(e, {"'f1_prox' = -0.01 is outside its limits [0, 2.443]"})) << Problems(e);
  EXPECT_TRUE(Mentions(e, {"reason is 'not_force_closure'"})) << Problems(e);
}

TEST_F(RecheckTest, UnreadableInputsAreOneProblem) {
  const RecheckReport bad = RecheckGraspFile(WriteText(dir_ / "bad.json", "{\"grasps\": [}"));
  ASSERT_EQ(bad.problems.size(), 1u);
  EXPECT_TRUE(Mentions(bad, {"cannot be read"})) << Problems(bad);
  const RecheckReport no_scene = RecheckGraspFile(File(dir_ / "nowhere.yaml", {WrittenGrasp{}}));
  ASSERT_EQ(no_scene.problems.size(), 1u);
  EXPECT_TRUE(Mentions(no_scene, {"scene '", "nowhere.yaml' not found"})) << Problems(no_scene);
}

TEST_F(RecheckTest, ContactsOnAMeshObjectAreMeasuredOnItsTriangles) {
  // The bundled clutter scene, named relative to the source tree as `graspsynth run` writes it
  // from there; the mug's largest triangle carries one contact (the hand far away: the contact is
  // not at its link, and one contact is not force closure, but it is on the surface, outward).
  Diagnostics diagnostics;
  const std::optional<graspsynth::Scene> scene = LoadScene(SourceDir() / "scenes/4B-seed7.yaml", Params{}, diagnostics);
  ASSERT_TRUE(scene) << diagnostics.FormatAll();
  const Mesh& mesh = scene->object.geometry->surface;
  size_t largest = 0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.TriangleArea(t) > mesh.TriangleArea(largest)) largest = t;
  }
  const Eigen::Vector3i& tri = mesh.triangles[largest];
  const Eigen::Isometry3d& X_WO = scene->object.X_WB;
  const Eigen::Vector3d p_W = X_WO * ((mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3);
  const Eigen::Vector3d n_W = X_WO.linear() * mesh.TriangleNormal(largest);
  WrittenGrasp g;
  g.root_pose->translation() = Eigen::Vector3d(1, 1, 1);
  g.contacts = {{p_W, n_W, "f1_distal"}};
  const std::string prefix = "contact 0 (link 'f1_distal') is ";
  const RecheckReport on = RecheckGraspFile(File("scenes/4B-seed7.yaml", {g}));
  EXPECT_TRUE(Mentions(on, {prefix, "from that link's collision geometry"})) << Problems(on);
  EXPECT_TRUE(Mentions(on, {"1 contacts are not in force closure"})) << Problems(on);
  EXPECT_FALSE(Mentions(on, {"object's surface"})) << Problems(on);
  EXPECT_FALSE(Mentions(on, {"deg"})) << Problems(on);

  // 5 mm out along the normal: at most 5 mm from the surface (another part may be nearer).
  g.contacts[0].p += 0.005 * n_W;
  const RecheckReport off = RecheckGraspFile(File("scenes/4B-seed7.yaml", {g}));
  ASSERT_TRUE(Mentions(off, {prefix, "from the object's surface"})) << Problems(off);
  const double mm = MillimetresAfter(off, prefix);
  EXPECT_GT(mm, 1.0);
  EXPECT_LE(mm, 5.0005);

  // Flipped: into the object.
  g.contacts[0] = {p_W, -n_W, "f1_distal"};
  EXPECT_TRUE(Mentions(RecheckGraspFile(File("scenes/4B-seed7.yaml", {g})), {"contact 0", "points into the object"}));
}

// The checker's kinematics against lib/hand's (the oracle here, never used by the checker).
TEST(RecheckHandTest, ForwardKinematicsMatchesTheHandLibrary) {
  for (const char* urdf : {"hands/barrett/barrett.urdf", "hands/shadow/shadow.urdf"}) {
    const std::filesystem::path path = SourceDir() / urdf;
    if (!std::filesystem::exists(path)) continue;
    std::string error;
    const std::optional<RecheckHand> hand = LoadRecheckHand(path, &error);
    ASSERT_TRUE(hand) << error;
    Diagnostics diagnostics;
    const std::optional<KinematicModel> model = KinematicModel::Load(path, diagnostics);
    ASSERT_TRUE(model) << diagnostics.FormatAll();
    EXPECT_EQ(hand->root, model->links()[model->root_link()].name);
    std::mt19937_64 rng(TestSeed(7));
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q(model->num_dofs());
      std::map<std::string, double> named;
      for (int d = 0; d < model->num_dofs(); ++d) {
        const JointInfo& j = model->dof_joint(d);
        const double lo = std::isfinite(j.lower) ? j.lower : -M_PI, hi = std::isfinite(j.upper) ? j.upper : M_PI;
        q[d] = std::uniform_real_distribution<double>(lo, hi)(rng);
        named[j.name] = q[d];
      }
      Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
      X_WR.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
      X_WR.translation() = Eigen::Vector3d::Random();
      const std::map<std::string, Eigen::Isometry3d> mine = PoseRecheckHand(*hand, X_WR, named);
      const std::vector<Eigen::Isometry3d> theirs = model->LinkPoses(q);
      ASSERT_EQ(mine.size(), model->links().size());
      for (size_t l = 0; l < model->links().size(); ++l) {
        const Eigen::Isometry3d expected = X_WR * theirs[l];
        const Eigen::Isometry3d& got = mine.at(model->links()[l].name);
        EXPECT_TRUE(got.matrix().isApprox(expected.matrix(), 1e-12)) << urdf << " link " << model->links()[l].name;
      }
    }
    // Same collision pieces per link.
    for (const LinkInfo& link : model->links()) {
      const CollisionGeometry& g = hand->collision.at(link.name);
      EXPECT_EQ(g.primitives.size(), link.collision.primitives.size()) << link.name;
      EXPECT_EQ(g.convex_meshes.size(), link.collision.convex_meshes.size()) << link.name;
    }
  }
}

TEST(RecheckHandTest, BarrettProximalLinkSitsWhereTheNotesSay) {
  std::string error;
  const std::optional<RecheckHand> hand = LoadRecheckHand(SourceDir() / "hands/barrett/barrett.urdf", &error);
  ASSERT_TRUE(hand) << error;
  // F1's proximal joint at (0.025, 0.05, 0.0754). At 0 the hand is open flat: the inner link points
  // outward along +y; at π/2 it stands vertical along +z.
  for (const auto& [angle, along] : {std::pair{0.0, Eigen::Vector3d(0, 1, 0)}, std::pair{M_PI / 2, Eigen::Vector3d(0, 0, 1)}}) {
    const auto X = PoseRecheckHand(*hand, Eigen::Isometry3d::Identity(), {{"f1_prox", angle}});
    EXPECT_TRUE(X.at("f1_proximal").translation().isApprox(Eigen::Vector3d(0.025, 0.05, 0.0754), 1e-12));
    EXPECT_TRUE((X.at("f1_proximal").linear() * Eigen::Vector3d::UnitZ()).isApprox(along, 1e-12)) << angle;
  }
  const auto X = PoseRecheckHand(*hand, Eigen::Isometry3d::Identity(), {{"f1_prox", 0.0}});
  // A point 1 mm beside the link's box face (y = -0.0125 in the link, +x side) is 1 mm away.
  const Eigen::Vector3d p_W = X.at("f1_proximal") * Eigen::Vector3d(0.0125 + 0.001, 0, 0.035);
  EXPECT_NEAR(DistanceToLinkGeometry(hand->collision.at("f1_proximal"), X.at("f1_proximal"), p_W), 0.001, 1e-12);
  EXPECT_EQ(DistanceToLinkGeometry(hand->collision.at("f1_proximal"), X.at("f1_proximal"), X.at("f1_proximal") * Eigen::Vector3d(0, 0, 0.035)), 0);
}

TEST(RecheckHandTest, MeshCollisionIsItsScaledHull) {
  const std::filesystem::path dir = FreshTempDir("recheck_mesh");
  // A 20 mm cube, scaled 2× along x in the URDF, 10 mm up from its link.
  WriteText(dir / "meshes/cube.obj",
            "v -0.01 -0.01 -0.01\nv 0.01 -0.01 -0.01\nv 0.01 0.01 -0.01\nv -0.01 0.01 -0.01\n"
            "v -0.01 -0.01 0.01\nv 0.01 -0.01 0.01\nv 0.01 0.01 0.01\nv -0.01 0.01 0.01\n"
            "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  const std::filesystem::path urdf = WriteText(
      dir / "cube.urdf",
      "<robot name=\"r\"><link name=\"base\"/>\n"
      "<joint name=\"slide\" type=\"prismatic\"><parent link=\"base\"/><child link=\"cube\"/>"
      "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "<link name=\"cube\"><collision><origin xyz=\"0 0 0.01\" rpy=\"0 0 0\"/>"
      "<geometry><mesh filename=\"meshes/cube.obj\" scale=\"2 1 1\"/></geometry></collision></link></robot>\n");
  std::string error;
  const std::optional<RecheckHand> hand = LoadRecheckHand(urdf, &error);
  ASSERT_TRUE(hand) << error;
  ASSERT_EQ(hand->collision.at("cube").convex_meshes.size(), 1u);
  const auto X = PoseRecheckHand(*hand, Eigen::Isometry3d::Identity(), {{"slide", 0.1}});
  EXPECT_TRUE(X.at("cube").translation().isApprox(Eigen::Vector3d(0, 0.1, 0), 1e-15));
  const CollisionGeometry& g = hand->collision.at("cube");
  EXPECT_NEAR(DistanceToLinkGeometry(g, X.at("cube"), {0.03, 0.1, 0.01}), 0.01, 1e-9);  // x face at 0.02 (assimp reads floats)
  EXPECT_NEAR(DistanceToLinkGeometry(g, X.at("cube"), {0, 0.1, 0.025}), 0.005, 1e-9);    // top at 0.02
  EXPECT_EQ(DistanceToLinkGeometry(g, X.at("cube"), {0.015, 0.1, 0.01}), 0);             // inside
  EXPECT_TRUE(std::isinf(DistanceToLinkGeometry(hand->collision.at("base"), X.at("base"), {0, 0, 0})));
}

// The analytic distances against lib/geometry's projection (a separate implementation).
TEST(RecheckGeometryTest, PrimitiveDistancesMatchTheProjection) {
  std::mt19937_64 rng(TestSeed(11));
  std::uniform_real_distribution<double> u(-0.06, 0.06);
  for (const Primitive& p : {Primitive::Box({0.04, 0.06, 0.02}), Primitive::Cylinder(0.02, 0.05), Primitive::Sphere(0.03)}) {
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d x(u(rng), u(rng), u(rng));
      Eigen::Vector3d surface, n;
      p.ProjectToSurface(x, &surface, &n);
      const SurfaceDistance s = PrimitiveSurfaceDistance(p, x, 1e-9);
      ASSERT_NEAR(s.distance, (x - surface).norm(), 1e-12) << p.TypeName() << " at " << x.transpose();
      ASSERT_EQ(s.inside, p.Contains(x)) << p.TypeName() << " at " << x.transpose();
      // One closest face: its normal is the projection's. Several (an edge, a corner; the
      // projection then gives the diagonal outside): each is within 90 degrees of it.
      ASSERT_FALSE(s.normals.empty());
      for (const Eigen::Vector3d& m : s.normals) {
        if (s.normals.size() == 1) ASSERT_GT(m.dot(n), 1 - 1e-9) << p.TypeName() << " at " << x.transpose();
        ASSERT_GT(m.dot(n), -1e-9) << p.TypeName() << " at " << x.transpose();
      }
    }
  }
}

TEST(RecheckGeometryTest, MeshDistancesMatchBruteForceOfTheLibrary) {
  std::mt19937_64 rng(TestSeed(13));
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  const Mesh mesh = Tessellate(Primitive::Sphere(0.03), 0.01);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    const SurfaceDistance s = MeshSurfaceDistance(mesh, x, 0);
    ASSERT_NEAR(s.distance, DistanceToMesh(mesh, x), 1e-12);
    ASSERT_EQ(s.normals.size() >= 1, true);
  }
  // Behind every face plane of a convex mesh is inside.
  EXPECT_TRUE(MeshSurfaceDistance(mesh, {0.01, 0, 0}, 0).inside);
  EXPECT_FALSE(MeshSurfaceDistance(mesh, {0.04, 0, 0}, 0).inside);
}

}  // namespace
}  // namespace graspsynth::testing
