// The independent verifier: its surface queries against the planner's (a different
// implementation), its force-closure test against known contact sets and the planner's qhull ε,
// its kinematics against lib/hand's, its replay of a path that sweeps through an obstacle, its
// bad-input answers, and that its sources include nothing of the planner.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>

#include "core/diagnostics.h"
#include "forceclosure/force_closure.h"
#include "geometry/mesh_index.h"
#include "geometry/mesh_io.h"
#include "geometry/primitive.h"
#include "hand/hand.h"
#include "util/test_util.h"
#include "verify/surface.h"
#include "verify/verify.h"

namespace graspsynth {
namespace {

using testing::SourceDir;

Mesh LoadTestMesh(const std::string& name) {
  Diagnostics d;
  const std::filesystem::path path = SourceDir() / "scenes" / "objects" / name;
  std::optional<Mesh> mesh = LoadMesh(path, 1.0, MeshSource{}, d);
  EXPECT_TRUE(mesh.has_value()) << d.FormatAll();
  return mesh ? *mesh : Mesh{};
}

TEST(VerifySurface, ClosestPointsNearAMugAgreeWithThePlannersMeshIndex) {
  const Mesh mug = LoadTestMesh("mug_small.obj");
  const double band = 2e-4;
  const verify::TriangleSurface surface(mug.vertices, mug.triangles, band, 0.002);
  const MeshIndex index(mug);
  std::mt19937_64 rng(testing::TestSeed(7));
  std::uniform_real_distribution<double> unit(-1, 1), offset(-1.5 * band, 1.5 * band);
  int near = 0;
  for (int i = 0; i < 3000; ++i) {
    // A point of a random triangle, pushed off the surface by up to 1.5 bands in a random direction.
    const Eigen::Vector3i& t = mug.triangles[rng() % mug.triangles.size()];
    double a = std::abs(unit(rng)), b = std::abs(unit(rng));
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Eigen::Vector3d on = mug.vertices[t[0]] + a * (mug.vertices[t[1]] - mug.vertices[t[0]]) + b * (mug.vertices[t[2]] - mug.vertices[t[0]]);
    const Eigen::Vector3d p = on + offset(rng) * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    const double truth = (index.ClosestPoint(p).point - p).norm();
    const verify::TriangleSurface::Closest c = surface.ClosestNear(p);
    if (truth <= band - 1e-12) {
      ASSERT_TRUE(c.near) << "a point " << truth << " m from the surface is not seen";
      EXPECT_NEAR(c.distance, truth, 1e-12);
      EXPECT_NEAR((c.point - p).norm(), truth, 1e-12);
      EXPECT_NEAR(c.normal.norm(), 1.0, 1e-9);
      ++near;
    } else if (c.near) {
      EXPECT_LE(c.distance, band);
      EXPECT_NEAR(c.distance, truth, 1e-12);
    }
  }
  EXPECT_GT(near, 1000);
}

TEST(VerifySurface, InsideTestAndNormalsOfABoxAreExact) {
  const Mesh box = Tessellate(Primitive::Box({0.04, 0.06, 0.02}));
  const verify::TriangleSurface surface(box.vertices, box.triangles, 2e-4, 0.002);
  std::mt19937_64 rng(testing::TestSeed(3));
  std::uniform_real_distribution<double> u(-0.04, 0.04);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const bool inside = std::abs(p.x()) < 0.02 && std::abs(p.y()) < 0.03 && std::abs(p.z()) < 0.01;
    EXPECT_EQ(surface.Inside(p), inside) << p.transpose();
  }
  // On a face: the face's normal; at an edge from outside along the diagonal: the diagonal.
  const auto face = surface.ClosestNear(Eigen::Vector3d(0.005, 0.01, 0.01 + 1e-4));
  ASSERT_TRUE(face.near);
  EXPECT_TRUE(face.on_face);
  EXPECT_NEAR((face.normal - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  const auto edge = surface.ClosestNear(Eigen::Vector3d(0.02 + 1e-4, 0.0, 0.01 + 1e-4));
  ASSERT_TRUE(edge.near);
  EXPECT_FALSE(edge.on_face);
  EXPECT_NEAR((edge.normal - Eigen::Vector3d(1, 0, 1).normalized()).norm(), 0, 1e-9);
  EXPECT_NEAR(edge.distance, std::sqrt(2.0) * 1e-4, 1e-12);
  const auto inside = surface.ClosestNear(Eigen::Vector3d(0.005, 0.01, 0.01 - 5e-5));
  ASSERT_TRUE(inside.near);
  EXPECT_TRUE(inside.inside);
}

// The wrench matrix of frictional contacts (outward normals n) as the planner builds it.
Eigen::MatrixXd Wrenches(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& contacts, double mu) {
  std::vector<ContactPoint> points;
  for (const auto& [p, n] : contacts) points.push_back({p, -n});
  ForceClosureOptions o;
  o.friction = mu;
  return WrenchMatrix(points, Eigen::Vector3d::Zero(), 0.05, o);
}

TEST(VerifyForceClosure, KnownContactSets) {
  const double r = 0.05;
  auto on_sphere = [&](const Eigen::Vector3d& d) { return std::make_pair(Eigen::Vector3d(r * d.normalized()), Eigen::Vector3d(d.normalized())); };
  // Two antipodal frictional contacts cannot resist a torque about the line through them.
  EXPECT_EQ(verify::ConeQuality(Wrenches({on_sphere({1, 0, 0}), on_sphere({-1, 0, 0})}, 0.75)), 0.0);
  // Three contacts at 120° on the equator with friction hold the sphere.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> three;
  for (int k = 0; k < 3; ++k) three.push_back(on_sphere({std::cos(2 * M_PI * k / 3), std::sin(2 * M_PI * k / 3), 0}));
  EXPECT_GT(verify::ConeQuality(Wrenches(three, 0.75)), 1e-3);
  // ... and without friction they do not (frictionless force closure needs at least seven).
  EXPECT_EQ(verify::ConeQuality(Wrenches(three, 0.0)), 0.0);
  // Frictionless contacts at the six face centres of a cube: every force, but no torque.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> six;
  for (int a = 0; a < 3; ++a)
    for (int s : {-1, 1}) six.push_back({s * r * Eigen::Vector3d::Unit(a), s * Eigen::Vector3d::Unit(a)});
  EXPECT_EQ(verify::ConeQuality(Wrenches(six, 0.0)), 0.0);
}

TEST(VerifyForceClosure, TheQualityBoundsThePlannersHullEpsilon) {
  // q / √6 <= ε <= q on random contact sets on a sphere, ε from the planner's qhull hull.
  std::mt19937_64 rng(testing::TestSeed(11));
  std::normal_distribution<double> g;
  int closed = 0, open = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> contacts;
    const int k = 2 + static_cast<int>(rng() % 5);
    for (int i = 0; i < k; ++i) {
      const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      contacts.push_back({0.05 * d, d});
    }
    const Eigen::MatrixXd W = Wrenches(contacts, 0.5);
    const double q = verify::ConeQuality(W), eps = WrenchHullTest(W).epsilon;
    if (eps < 1e-6 && q < 1e-6) {
      ++open;
      continue;
    }
    ++closed;
    EXPECT_GT(q, 0) << "trial " << trial << ": the hull holds the origin (ε " << eps << "), the LPs do not";
    EXPECT_GE(eps, q / std::sqrt(6.0) - 1e-9) << "trial " << trial;
    EXPECT_LE(eps, q + 1e-9) << "trial " << trial;
  }
  EXPECT_GT(closed, 50);
  EXPECT_GT(open, 20);
}

std::shared_ptr<const verify::Model> BarrettIn(const std::filesystem::path& scene) {
  return verify::LoadModel(scene, SourceDir() / "hands" / "barrett" / "barrett.yaml", verify::Settings{});
}

// A scene file with the small mug far away (so the hand never reaches it) and the given obstacles.
std::filesystem::path SceneWith(const std::filesystem::path& dir, const std::string& obstacles) {
  const std::string objects = (SourceDir() / "scenes" / "objects").string();
  return testing::WriteText(dir / "scene.yaml", "object:\n  mesh: " + objects + "/mug_small.obj\n"
                                                "  pose: {position: [1, 0, 0], orientation: [1, 0, 0, 0]}\n" + obstacles);
}

TEST(VerifyKinematics, LinkPosesAgreeWithThePlannersForwardKinematics) {
  const std::filesystem::path dir = testing::FreshTempDir("verify_fk");
  const auto model = BarrettIn(SceneWith(dir, ""));
  Diagnostics d;
  const std::optional<Hand> hand = Hand::Load(SourceDir() / "hands" / "barrett" / "barrett.yaml", d);
  ASSERT_TRUE(hand) << d.FormatAll();
  const KinematicModel& km = hand->model();
  const std::vector<std::string> names = km.DofNames();
  std::mt19937_64 rng(testing::TestSeed(5));
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(km.num_dofs());
    std::vector<double> values;
    for (int k = 0; k < km.num_dofs(); ++k) {
      const JointInfo& j = km.dof_joint(k);
      q[k] = j.lower + (j.upper - j.lower) * std::uniform_real_distribution<double>(0, 1)(rng);
      values.push_back(q[k]);
    }
    const std::vector<Eigen::Isometry3d> X = km.LinkPoses(q);
    for (size_t l = 0; l < km.links().size(); ++l) {
      const Eigen::Isometry3d mine = verify::LinkPose(*model, km.links()[l].name, names, values);
      EXPECT_LT((mine.matrix() - X[l].matrix()).cwiseAbs().maxCoeff(), 1e-12) << km.links()[l].name;
    }
  }
}

// The Barrett's f1 finger closing from flat open (0) to fully closed, nothing else moving.
verify::Grasp Closing(const verify::Model& model, double from, double to) {
  verify::Grasp g;
  g.id = "closing";
  g.root_given = true;
  g.joint_names = verify::MovableJoints(model);
  std::vector<double> open(g.joint_names.size(), 0.0), closed;
  for (size_t k = 0; k < g.joint_names.size(); ++k) {
    if (g.joint_names[k].find("_dist") != std::string::npos) open[k] = 0.733;  // the distal joints' lower limit
  }
  closed = open;
  for (size_t k = 0; k < g.joint_names.size(); ++k) {
    if (g.joint_names[k] == "f1_prox") open[k] = from, closed[k] = to;
  }
  g.path = {open, closed};
  g.joints = closed;
  return g;
}

TEST(VerifyPath, AFingerSweepingThroughAnObstacleBetweenItsEndsTouchesIt) {
  const std::filesystem::path dir = testing::FreshTempDir("verify_path");
  // Where f1's fingertip is halfway through the closing: an obstacle there, clear of both ends.
  const auto bare = BarrettIn(SceneWith(dir, ""));
  const verify::Grasp probe = Closing(*bare, 0.0, 1.2);
  const Eigen::Vector3d tip_mid = (verify::LinkPose(*bare, "f1_distal", probe.joint_names, probe.joints) * Eigen::Vector3d(0, 0, 0.025));
  verify::Grasp sweep = Closing(*bare, 0.0, 2.4);
  const Eigen::Vector3d tip_start = verify::LinkPose(*bare, "f1_distal", sweep.joint_names, sweep.path[0]) * Eigen::Vector3d(0, 0, 0.025);
  const Eigen::Vector3d tip_end = verify::LinkPose(*bare, "f1_distal", sweep.joint_names, sweep.joints) * Eigen::Vector3d(0, 0, 0.025);
  ASSERT_GT((tip_mid - tip_start).norm(), 0.05);
  ASSERT_GT((tip_mid - tip_end).norm(), 0.05);
  std::ostringstream box;
  box << "obstacles:\n  - name: block\n    primitive: {type: box, size: [0.01, 0.01, 0.01]}\n    pose: {position: [" << tip_mid.x() << ", "
      << tip_mid.y() << ", " << tip_mid.z() << "], orientation: [1, 0, 0, 0]}\n";
  const auto blocked = BarrettIn(SceneWith(dir, box.str()));
  const verify::Verdict v = verify::Check(*blocked, sweep);
  EXPECT_EQ(v.reason, "clutter_on_path") << v.detail;
  EXPECT_NE(v.detail.find("block"), std::string::npos) << v.detail;
  // Without the obstacle the same motion is free; it touches nothing, so it holds nothing.
  const verify::Verdict free = verify::Check(*bare, sweep);
  EXPECT_EQ(free.reason, "too_few_contacts") << free.detail;
  EXPECT_GT(free.min_clearance, 0.01);
  EXPECT_EQ(free.clearance_body, "");  // nothing within 2 cm
  // Starting inside it is caught at the start.
  const verify::Verdict start = verify::Check(*blocked, Closing(*bare, 1.2, 2.4));
  EXPECT_EQ(start.reason, "clutter_at_start") << start.detail;
}

TEST(VerifyPath, ASupportPlaneIsAHalfSpaceAndIsCheckedAlongThePath) {
  const std::filesystem::path dir = testing::FreshTempDir("verify_plane");
  const auto bare = BarrettIn(SceneWith(dir, ""));
  const verify::Grasp sweep = Closing(*bare, 0.0, 2.4);
  // f1's fingertip is a capsule (radius 9.5 mm, centres 0 and 50 mm along its z): its highest
  // point at each step of the closing, at the two ends and at the peak in between.
  auto highest = [&](double prox) {
    const verify::Grasp at = Closing(*bare, 0.0, prox);
    const Eigen::Isometry3d X = verify::LinkPose(*bare, "f1_distal", at.joint_names, at.joints);
    return std::max((X * Eigen::Vector3d(0, 0, 0)).z(), (X * Eigen::Vector3d(0, 0, 0.05)).z()) + 0.0095;
  };
  const double ends = std::max(highest(0.0), highest(2.4));
  double peak = 0;
  for (int i = 0; i <= 2400; ++i) peak = std::max(peak, highest(2.4 * i / 2400));
  ASSERT_GT(peak - ends, 0.01);
  // Solid above z = c (the plane's normal points down, out of the solid).
  auto ceiling = [&](double c) {
    return BarrettIn(SceneWith(dir, "support_plane: {point: [0, 0, " + std::to_string(c) + "], normal: [0, 0, -1]}\n"));
  };
  EXPECT_EQ(verify::Check(*ceiling(peak + 0.001), sweep).reason, "too_few_contacts");
  const verify::Verdict through = verify::Check(*ceiling(0.5 * (ends + peak)), sweep);
  EXPECT_EQ(through.reason, "clutter_on_path") << through.detail;
  EXPECT_NE(through.detail.find("support_plane"), std::string::npos) << through.detail;
  const verify::Verdict near = verify::Check(*ceiling(peak + 0.001), sweep);
  EXPECT_EQ(near.clearance_body, "support_plane");
  EXPECT_NEAR(near.min_clearance, 0.001, 2e-4);  // the path's highest point passes 1 mm below it
}

TEST(VerifyBadInput, MalformedGraspsAreReportedNotChecked) {
  const std::filesystem::path dir = testing::FreshTempDir("verify_bad");
  const auto model = BarrettIn(SceneWith(dir, ""));
  verify::Grasp g = Closing(*model, 0.0, 1.0);
  verify::Grasp unknown = g;
  unknown.joint_names[0] = "no_such_joint";
  EXPECT_EQ(verify::Check(*model, unknown).reason, "bad_grasp");
  verify::Grasp beyond = g;
  for (size_t k = 0; k < beyond.joint_names.size(); ++k)
    if (beyond.joint_names[k] == "f1_prox") beyond.joints[k] = beyond.path.back()[k] = 3.5;
  const verify::Verdict v = verify::Check(*model, beyond);
  EXPECT_EQ(v.reason, "bad_grasp");
  EXPECT_NE(v.detail.find("outside its limits"), std::string::npos) << v.detail;
  verify::Grasp mismatch = g;
  mismatch.path.pop_back();
  EXPECT_EQ(verify::Check(*model, mismatch).reason, "bad_grasp");
  verify::Grasp no_path = g;
  no_path.path.clear();
  EXPECT_EQ(verify::Check(*model, no_path).reason, "bad_grasp");
}

TEST(VerifyBadInput, FilesGiveLocatedMessages) {
  const std::filesystem::path dir = testing::FreshTempDir("verify_files");
  const std::filesystem::path params = testing::WriteText(dir / "p.yaml", "force_closure:\n  friction: 0.5\n  pyramid_edges: 2.5\n");
  try {
    verify::ReadSettings(params);
    FAIL() << "a fractional pyramid_edges was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml:3"), std::string::npos) << e.what();
  }
  const verify::Settings s = verify::ReadSettings(testing::WriteText(dir / "q.yaml", "force_closure: {friction: 0.4, pyramid_edges: 6}\n"));
  EXPECT_EQ(s.friction, 0.4);
  EXPECT_EQ(s.pyramid_edges, 6);
  const std::filesystem::path scene = testing::WriteText(dir / "s.yaml", "object:\n  mesh: missing.obj\n  pose: {position: [0, 0, 0]}\n");
  try {
    BarrettIn(scene);
    FAIL() << "a missing mesh was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing.obj"), std::string::npos) << e.what();
  }
}

TEST(VerifyBadInput, TheScenesHandIsFoundRelativeToTheScene) {
  EXPECT_EQ(verify::SceneHand(SourceDir() / "scenes" / "4B-seed7.yaml"),
            std::filesystem::canonical(SourceDir() / "hands" / "barrett" / "barrett.yaml"));
  const std::filesystem::path dir = testing::FreshTempDir("verify_hand");
  EXPECT_TRUE(verify::SceneHand(SceneWith(dir, "")).empty());
  const std::filesystem::path missing = testing::WriteText(dir / "h.yaml", "object: {}\nhand: nowhere.yaml\n");
  EXPECT_THROW(verify::SceneHand(missing), std::runtime_error);
}

TEST(VerifyIndependence, ItsSourcesIncludeNothingOfThePlanner) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SourceDir() / "lib" / "verify")) {
    ++files;
    const std::string text = testing::ReadText(entry.path());
    const std::regex include("#include \"([^\"]+)\"");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), include); it != std::sregex_iterator(); ++it)
      EXPECT_EQ((*it)[1].str().rfind("verify/", 0), 0u) << entry.path() << " includes " << (*it)[1];
  }
  EXPECT_GE(files, 4);
}

}  // namespace
}  // namespace graspsynth
