// The baselines (SPEC §5): the shape-primitive rules give the counts computed by hand from the
// rules and aim at their primitives' surfaces; every grasp of a built table is in force closure
// by the other LP backend from its stored contacts; the table ranking prefers the open side of a
// walled-off object; tables are cached under a key that changes with their parameters.
#include <gtest/gtest.h>

#include <set>

#include "methods/grasp_table.h"
#include "methods/primitive_rules.h"
#include "run/run.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

PosedPrimitive Posed(const Primitive& p, const Eigen::Vector3d& at = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = at;
  return {p, X};
}

TEST(PrimitiveRules, CountsAreTheRulesCountedByHand) {
  BaselineParams p;  // A = 16 side angles, H = 5 heights, R = 8 cap rolls, S = 2 standoffs
  p.primitive_grasps = 0;  // the fixed counts
  const int A = p.primitive_side_angles, H = p.primitive_heights, R = p.primitive_cap_rolls, S = p.primitive_standoffs;
  ASSERT_EQ(A, 16);
  ASSERT_EQ(H, 5);
  ASSERT_EQ(R, 8);
  ASSERT_EQ(S, 2);
  const Primitive box = Primitive::Box({0.1, 0.06, 0.04}), cylinder = Primitive::Cylinder(0.03, 0.12),
                  sphere = Primitive::Sphere(0.04), cone = Primitive::Cone(0.04, 0.1);
  // Box: 6 faces × 2 spreads × 2 standoffs.
  EXPECT_EQ(PrimitiveRules({Posed(box)}, p, 1).size(), 24u);
  // Cylinder: 16 angles × 5 heights × (wrap, along) × 2 standoffs + 2 caps × 8 rolls × 2 standoffs.
  EXPECT_EQ(PrimitiveRules({Posed(cylinder)}, p, 1).size(), 16u * 5 * 2 * 2 + 2 * 8 * 2);
  // Sphere: 26 grid directions × 2 rolls × 2 standoffs.
  EXPECT_EQ(PrimitiveRules({Posed(sphere)}, p, 1).size(), 26u * 2 * 2);
  // Cone: 16 angles × (wrap, along) × 2 standoffs + the base × 8 rolls × 2 standoffs.
  EXPECT_EQ(PrimitiveRules({Posed(cone)}, p, 1).size(), 16u * 2 * 2 + 8 * 2);
  // A decomposition of two: the sum.
  EXPECT_EQ(PrimitiveRules({Posed(box), Posed(cylinder, {0.1, 0, 0})}, p, 1).size(), 24u + 352);
  // Other counts follow the parameters.
  p.primitive_side_angles = 3;
  p.primitive_heights = 2;
  p.primitive_cap_rolls = 4;
  p.primitive_standoffs = 1;
  EXPECT_EQ(PrimitiveRules({Posed(cylinder)}, p, 1).size(), 3u * 2 * 2 + 2 * 4);
}

TEST(PrimitiveRules, ThePapersCountComesFromOneSpacingAndASeededSubsample) {
  BaselineParams p;
  ASSERT_EQ(p.primitive_grasps, 300);  // the paper's "roughly 300" per object
  const Primitive box = Primitive::Box({0.1, 0.06, 0.04});
  // Asked for the fixed rules' count, the spacing is coarse enough for one target per face:
  // exactly the fixed rules of a box.
  BaselineParams fixed = p;
  fixed.primitive_grasps = 0;
  p.primitive_grasps = 24;
  const std::vector<PrimitiveRule> coarse = PrimitiveRules({Posed(box)}, p, 1);
  ASSERT_EQ(coarse.size(), 24u);
  const std::vector<PrimitiveRule> face_centres = PrimitiveRules({Posed(box)}, fixed, 1);
  for (size_t i = 0; i < coarse.size(); ++i) EXPECT_LT((coarse[i].target_O - face_centres[i].target_O).norm(), 1e-15);
  // 248 rules: the largest spacing that gives them is d = 0.1 / 4.5 (round(0.1/d) = 5 just
  // below it), where the x faces have 3 × 2 cells, the y faces 5 × 2, the z faces 5 × 3:
  // (6 + 10 + 15) × 2 faces × 2 spreads × 2 standoffs, no subsample.
  p.primitive_grasps = 248;
  const std::vector<PrimitiveRule> grid = PrimitiveRules({Posed(box)}, p, 1);
  ASSERT_EQ(grid.size(), 248u);
  std::set<std::pair<long, long>> top;  // the +z face's targets, in 0.1 mm
  for (const PrimitiveRule& r : grid) {
    if (r.target_O.z() > 0.0199) top.insert({std::lround(r.target_O.x() * 1e4), std::lround(r.target_O.y() * 1e4)});
  }
  EXPECT_EQ(top, (std::set<std::pair<long, long>>{{-400, -200}, {-400, 0}, {-400, 200}, {-200, -200}, {-200, 0},
                                                   {-200, 200}, {0, -200}, {0, 0}, {0, 200}, {200, -200},
                                                   {200, 0}, {200, 200}, {400, -200}, {400, 0}, {400, 200}}));
  // Decompositions like the paper's objects: exactly the count asked for, the same for a seed,
  // a subsample in order of the denser rule set (every rule text distinct).
  const std::vector<std::vector<PosedPrimitive>> objects = {
      {Posed(Primitive::Box({0.3, 0.05, 0.05}), {0, 0, 0.125}), Posed(Primitive::Box({0.05, 0.05, 0.25}))},  // the T
      {Posed(Primitive::Cylinder(0.04, 0.1)), Posed(Primitive::Box({0.01, 0.02, 0.06}), {0.05, 0, 0})},     // a mug
      {Posed(Primitive::Sphere(0.064)), Posed(Primitive::Cylinder(0.05, 0.13)), Posed(Primitive::Cone(0.012, 0.05)),
       Posed(Primitive::Capsule(0.015, 0.09))}};
  p.primitive_grasps = 300;
  int subsampled = 0;  // objects whose rule set at the chosen spacing had more than 300 (seed-dependent)
  for (const auto& object : objects) {
    const std::vector<PrimitiveRule> a = PrimitiveRules(object, p, 7), b = PrimitiveRules(object, p, 7),
                                     c = PrimitiveRules(object, p, 8);
    ASSERT_EQ(a.size(), 300u);
    ASSERT_EQ(c.size(), 300u);
    std::set<std::string> texts;
    bool differs = false;
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].rule, b[i].rule);
      differs |= a[i].rule != c[i].rule;
      texts.insert(a[i].rule);
    }
    EXPECT_EQ(texts.size(), 300u);
    subsampled += differs;
  }
  EXPECT_GE(subsampled, 2) << "another seed, another subsample (one set may come out at exactly 300)";
}

TEST(PrimitiveRules, EveryRuleAimsAtItsPrimitivesSurfaceFromOutside) {
  const Eigen::Vector3d at(0.02, -0.01, 0.03);
  BaselineParams fixed, spaced;
  fixed.primitive_grasps = 0;
  spaced.primitive_grasps = 400;
  for (const Primitive& shape : {Primitive::Box({0.1, 0.06, 0.04}), Primitive::Cylinder(0.03, 0.12), Primitive::Sphere(0.04),
                                 Primitive::Cone(0.04, 0.1), Primitive::Capsule(0.02, 0.08)}) {
    for (const BaselineParams& p : {fixed, spaced}) {
      for (const PrimitiveRule& r : PrimitiveRules({Posed(shape, at)}, p, 1)) {
        Eigen::Vector3d on, n;
        shape.ProjectToSurface(r.target_O - at, &on, &n);
        EXPECT_LT((on - (r.target_O - at)).norm(), 1e-12) << r.rule;
        EXPECT_LT(r.approach_O.dot(n), -0.5) << r.rule;  // moving into the surface
        EXPECT_NEAR(r.approach_O.norm(), 1.0, 1e-12);
        EXPECT_NEAR(r.spread_O.dot(r.approach_O), 0.0, 1e-12) << r.rule;
        EXPECT_FALSE(r.preshape.empty());
      }
    }
  }
}

std::filesystem::path WriteScene(const std::filesystem::path& dir, const std::string& object, const std::string& obstacles) {
  return testing::WriteText(dir / "scene.yaml", "object:\n  primitive: " + object +
                                                    "\n  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}\n"
                                                    "obstacles:" + obstacles + "\nhand: " +
                                                    (testing::SourceDir() / "hands/barrett/barrett.yaml").string() +
                                                    "\npreshape: box\n");
}

Params Glpk() {
  Params p;
  p.force_closure.solver = "glpk";
  p.baselines.table_size = 0;  // every grasp found (the subsample is tested on its own)
  return p;
}

TEST(GraspTable, EveryGraspIsInForceClosureByTheOtherBackendAndTheCacheFollowsItsKey) {
  const auto dir = testing::FreshTempDir("table");
  Diagnostics d;
  const Params params = Glpk();
  auto scene = LoadScene(WriteScene(dir, "{type: box, size: [0.05, 0.05, 0.05]}", " []"), params, d);
  ASSERT_TRUE(scene) << d.FormatAll();
  bool rebuilt = false;
  const GraspTable table = CachedGraspTable(*scene, scene->params, dir / "cache", 2, &rebuilt);
  EXPECT_TRUE(rebuilt);
  EXPECT_GT(table.tried, 1000);
  ASSERT_GE(table.grasps.size(), 5u);
  // Re-checked from the stored contacts alone, with Ipopt (the table was built with GLPK).
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // the cube's, in its own frame
  double radius = std::sqrt(3.0) * 0.025;
  ForceClosureOptions ipopt;
  ipopt.solver = LpSolver::kIpopt;
  for (const BaselineGrasp& g : table.grasps) {
    std::vector<ContactPoint> points;
    for (const GraspContact& c : g.contacts) points.push_back({c.position, -c.normal});
    EXPECT_TRUE(TestForceClosure(points, centroid, radius, ipopt).in_force_closure) << g.rule;
    EXPECT_GT(g.epsilon, 0.0) << g.rule;
  }
  // The file round-trips exactly, a second run reuses it, and the same build gives the same table.
  const GraspTable again = CachedGraspTable(*scene, scene->params, dir / "cache", 1, &rebuilt);
  EXPECT_FALSE(rebuilt);
  auto text = [&](const GraspTable& t) { return WriteGraspTableFile(ToTableFile(t, *scene->hand)); };
  EXPECT_EQ(text(again), text(table));
  EXPECT_EQ(text(BuildGraspTable(*scene, scene->params, 1)), text(table));
  // A parameter the table depends on changes its key: rebuilt.
  Params changed = scene->params;
  changed.baselines.table_rolls = 4;
  EXPECT_NE(GraspTableKey(*scene, changed), table.key);
  const GraspTable other = CachedGraspTable(*scene, changed, dir / "cache", 2, &rebuilt);
  EXPECT_TRUE(rebuilt);
  EXPECT_LT(other.tried, table.tried);
  // A smaller table_size keeps that many of the same grasps, in the order found.
  Params small = scene->params;
  small.baselines.table_size = 5;
  EXPECT_NE(GraspTableKey(*scene, small), table.key);
  const GraspTable five = BuildGraspTable(*scene, small, 2);
  ASSERT_EQ(five.grasps.size(), 5u);
  size_t at = 0;
  for (const BaselineGrasp& g : five.grasps) {
    while (at < table.grasps.size() && table.grasps[at].rule != g.rule) ++at;
    ASSERT_LT(at, table.grasps.size()) << g.rule << " is not in the full table, or out of its order";
    EXPECT_EQ(WriteGraspTableFile(ToTableFile({"", 0, {g}}, *scene->hand)),
              WriteGraspTableFile(ToTableFile({"", 0, {table.grasps[at]}}, *scene->hand)));
    ++at;
  }
  // One it does not depend on (the GA's) leaves the key alone.
  Params unrelated = scene->params;
  unrelated.ga.population = 20;
  EXPECT_EQ(GraspTableKey(*scene, unrelated), table.key);
  // The like-for-like table (table_own, built over the scene's preshape): with every grasp kept
  // (table_size 0, as here), exactly the full table's grasps of one preshape, in their order,
  // under a key of its own; an unknown preshape is an error. (The cube's own `box` preshape
  // finds none here, so another one is used.)
  const std::string only = table.grasps.front().preshape;
  const GraspTable own = CachedGraspTable(*scene, scene->params, dir / "cache", 2, &rebuilt, only);
  EXPECT_TRUE(rebuilt);
  EXPECT_NE(own.key, table.key);
  std::vector<std::string> expected, got;
  for (const BaselineGrasp& g : table.grasps)
    if (g.preshape == only) expected.push_back(g.rule);
  for (const BaselineGrasp& g : own.grasps) got.push_back(g.rule);
  ASSERT_FALSE(expected.empty());
  EXPECT_LT(expected.size(), table.grasps.size());
  EXPECT_EQ(got, expected);
  EXPECT_THROW(BuildGraspTable(*scene, scene->params, 1, "no_such_preshape"), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

TEST(GraspTable, TheRankingPrefersTheOpenSideOfAWalledOffObject) {
  const auto dir = testing::FreshTempDir("table_rank");
  Diagnostics d;
  // A 5 cm cube with a 4 cm plate 1 cm beyond its +x face (the ±y faces' cylinders, which start
  // at |y| = 0.025, pass beside it).
  auto scene = LoadScene(WriteScene(dir, "{type: box, size: [0.05, 0.05, 0.05]}",
                                    "\n  - name: wall\n    primitive: {type: box, size: [0.01, 0.04, 0.04]}\n"
                                    "    pose: {position: [0.04, 0, 0], orientation: [1, 0, 0, 0]}"),
                         Glpk(), d);
  ASSERT_TRUE(scene) << d.FormatAll();
  const SceneModels models = PrepareScene(*scene, 1);
  // A table of four grasps, one from each side in the x–y plane, 10 cm out, facing the cube.
  GraspTable table;
  const Eigen::Vector3d sides[4] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  for (const Eigen::Vector3d& side : sides) {
    BaselineGrasp g;
    const Eigen::Vector3d z = -side, y = Eigen::Vector3d::UnitZ();
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear().col(0) = y.cross(z);
    X.linear().col(1) = y;
    X.linear().col(2) = z;
    X.translation() = 0.1 * side;
    SetPose(&g, X);
    g.preshape = "box";
    table.grasps.push_back(g);
  }
  const auto ranked = RankTable(table, *models.world, scene->object.X_WB, models.samples.combined, models.maps.cylinder);
  ASSERT_EQ(ranked.size(), 4u);
  EXPECT_EQ(ranked.back().first, 0);  // the +x grasp, facing the wall, is last
  EXPECT_LT(ranked.back().second, 0.011);  // its sample sees the wall 1 cm away
  for (int k = 0; k < 3; ++k) EXPECT_GT(ranked[k].second, 0.1) << ranked[k].first;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace graspsynth
