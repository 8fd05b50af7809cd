// Clearance maps on analytic scenes, against the exact bisection references on the bundled
// scene, and across thread counts.
#include <gtest/gtest.h>

#include <cmath>

#include "clearance/clearance.h"
#include "scene/scene.h"
#include "util/test_util.h"
#include "util/world_util.h"

namespace graspsynth {
namespace {

using testing::At;
constexpr auto Prim = testing::PrimitiveBody;

constexpr double kRadius = 0.067, kLength = 0.080, kLMax = 0.120;

// A table whose top is z = 0 (the object), optionally a ceiling box whose bottom is at `ceiling`.
std::vector<WorldBody> Table() { return {{Prim(Primitive::Box({1, 1, 0.1})), At({0, 0, -0.05}), true}}; }

ClearanceMaps MapsAt(const World& world, const DirectedPoint& sample, const Params& params = {}) {
  return ComputeClearanceMaps(world, {sample}, kRadius, kLength, kLMax, params.clearance);
}

const DirectedPoint kOnTable{{0, 0, 0}, {0, 0, 1}};

TEST(Clearance, UnderABoxAtAKnownHeight) {
  std::vector<WorldBody> bodies = Table();
  bodies.push_back({Prim(Primitive::Box({0.6, 0.6, 0.05})), At({0.01, -0.02, 0.1 + 0.025}), false});
  const World world(std::move(bodies));
  const ClearanceMaps maps = MapsAt(world, kOnTable);
  EXPECT_NEAR(maps.cylinder[0], 0.1, 1e-9);
  EXPECT_NEAR(maps.cone[0], 0.1, 1e-9);  // every cone ray meets the ceiling at height 0.1
  EXPECT_EQ(maps.unsafe[0], 0);          // 0.1 >= beta = 0.05
}

TEST(Clearance, InTheOpenTheCapsApply) {
  const World world(Table());
  const ClearanceMaps maps = MapsAt(world, kOnTable);
  EXPECT_DOUBLE_EQ(maps.cylinder[0], kLMax + kLength);
  EXPECT_DOUBLE_EQ(maps.cone[0], kLMax);
}

TEST(Clearance, ALowCeilingMakesASampleUnsafe) {
  std::vector<WorldBody> bodies = Table();
  bodies.push_back({Prim(Primitive::Box({0.6, 0.6, 0.05})), At({0, 0, 0.03 + 0.025}), false});
  const World world(std::move(bodies));
  const ClearanceMaps maps = MapsAt(world, kOnTable);
  EXPECT_NEAR(maps.cone[0], 0.03, 1e-9);
  EXPECT_EQ(maps.unsafe[0], 1);
}

TEST(Clearance, AFourMillimetreRodAcrossTheCylinderShortensIt) {
  // Rods of 4 mm diameter crossing above the sample at 8 cm, at many offsets within the
  // cylinder's radius and directions: each must cut the CylCM to the rod's height.
  Rng rng(testing::TestSeed(4));
  for (int i = 0; i < 40; ++i) {
    const double offset = rng.Uniform(0, kRadius - 0.0025);
    const double angle = rng.Uniform(0, M_PI);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                              Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    // Horizontal, perpendicular to the rod's axis R·z = (cos a, sin a, 0).
    const Eigen::Vector3d across = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitY();
    std::vector<WorldBody> bodies = Table();
    bodies.push_back({Prim(Primitive::Cylinder(0.002, 0.5)), At(0.08 * Eigen::Vector3d::UnitZ() + offset * across, R), false});
    const World world(std::move(bodies));
    const double cylcm = MapsAt(world, kOnTable).cylinder[0];
    EXPECT_LE(cylcm, 0.08) << "rod at offset " << offset << ", angle " << angle;
    EXPECT_GE(cylcm, 0.078 - 1e-9);
  }
  // Just outside the radius it does not.
  std::vector<WorldBody> bodies = Table();
  bodies.push_back({Prim(Primitive::Cylinder(0.002, 0.5)),
                    At({0, kRadius + 0.003, 0.08}, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix()),
                    false});
  EXPECT_DOUBLE_EQ(MapsAt(World(std::move(bodies)), kOnTable).cylinder[0], kLMax + kLength);
}

TEST(Clearance, InsideTheMugLessThanOutside) {
  Diagnostics d;
  auto scene = LoadScene(testing::SourceDir() / "scenes/4B-seed7.yaml", Params{}, d);
  ASSERT_TRUE(scene.has_value());
  const World world({{scene->object.geometry, Eigen::Isometry3d::Identity(), true}});
  const DirectedPoint inside{{0, 0, -0.0545 + 0.008}, {0, 0, 1}};   // the inner bottom, looking up
  const DirectedPoint outside{{-0.053, 0, 0}, {-1, 0, 0}};          // the outer wall, looking out
  const ClearanceMaps maps = ComputeClearanceMaps(world, {inside, outside}, kRadius, kLength, kLMax, Params{}.clearance);
  EXPECT_LT(maps.cylinder[0], maps.cylinder[1]);
  EXPECT_LT(maps.cone[0], maps.cone[1]);
  EXPECT_DOUBLE_EQ(maps.cylinder[1], kLMax + kLength);
  // The cone inside meets the inner wall (radius 0.048) at about that height.
  EXPECT_NEAR(maps.cone[0], 0.048, 0.004);
  EXPECT_EQ(maps.unsafe[0], 1);
}

TEST(Clearance, AnOriginInsideABodyScoresZero) {
  std::vector<WorldBody> bodies = Table();
  bodies.push_back({Prim(Primitive::Sphere(0.03)), At({0, 0, 0}), false});  // engulfs the sample
  const World world(std::move(bodies));
  const ClearanceMaps maps = MapsAt(world, kOnTable);
  EXPECT_EQ(maps.cylinder[0], 0.0);
  EXPECT_EQ(maps.cone[0], 0.0);
}

std::shared_ptr<BodyGeometry> MeshOf(const Primitive& p) {
  auto g = std::make_shared<BodyGeometry>();
  g->name = "mesh_" + p.TypeName();
  g->surface = Tessellate(p, 0.01);
  return g;
}

TEST(Clearance, InsideALargeBodyScoresZeroWhateverTheReach) {
  // A sample deep inside a 2 m box (as a primitive and as a mesh): no ray leaves it within the
  // caps, yet both maps must be 0.
  for (bool mesh : {false, true}) {
    const Primitive big = Primitive::Box({2, 2, 2});
    std::vector<WorldBody> bodies = Table();
    bodies.push_back({mesh ? MeshOf(big) : Prim(big), At({0, 0, 0.5}), false});
    const ClearanceMaps maps = MapsAt(World(std::move(bodies)), kOnTable);
    EXPECT_EQ(maps.cylinder[0], 0.0) << (mesh ? "mesh" : "primitive");
    EXPECT_EQ(maps.cone[0], 0.0) << (mesh ? "mesh" : "primitive");
  }
}

TEST(Clearance, ABaseDiscPartlyInsideAThickSlabScoresZero) {
  // The sample looks sideways along a 1 m thick table top; half its base disc lies in the table.
  std::vector<WorldBody> bodies{{MeshOf(Primitive::Box({1, 1, 1})), At({0, 0, -0.5}), false}};
  const World world(std::move(bodies));
  const ClearanceMaps maps = MapsAt(world, {{0, 0, 0.001}, {1, 0, 0}});
  EXPECT_EQ(maps.cylinder[0], 0.0);
}

// On the bundled clutter scene the bundles can only miss obstacles, never invent them: each
// bundle value is at least the exact reference (bisection with contact tests against the
// surfaces the rays see), up to the reference's own resolution (Bullet's convex-triangle contacts
// report shallow, grazing penetrations late: up to 0.2 mm was seen); the gaps are printed.
TEST(Clearance, BundlesNeverUndercutTheExactReferences) {
  Diagnostics d;
  auto scene = LoadScene(testing::SourceDir() / "scenes/4B-seed7.yaml", Params{}, d);
  ASSERT_TRUE(scene.has_value());
  const std::unique_ptr<World> world = MakeWorld(*scene);
  // The reference world: the same bodies with their triangle surfaces as collision shapes.
  std::vector<WorldBody> surfaces;
  for (int i = 0; i < world->num_bodies(); ++i) {
    auto g = std::make_shared<BodyGeometry>(*world->body(i).geometry);
    g->convex_pieces.clear();
    surfaces.push_back({g, world->body(i).X_WB, world->body(i).is_object});
  }
  const World reference_world(std::move(surfaces));
  ContactQuery query(reference_world);
  const ObjectSamples samples = SampleSceneObject(*scene);
  const ClearanceParams& cp = scene->params.clearance;
  DirectedPoints subset;
  for (size_t i = 0; i < samples.combined.size(); i += 97) subset.push_back(samples.combined[i]);
  const ClearanceMaps maps = ComputeClearanceMaps(*world, subset, kRadius, kLength, kLMax, cp);
  double cyl_gap = 0, cone_gap = 0, cyl_max = 0, cone_max = 0;
  int close = 0;
  for (size_t i = 0; i < subset.size(); ++i) {
    const double cyl_ref = CylinderClearanceReference(query, subset[i], kRadius, kLMax + kLength, cp.ray_offset);
    close += maps.cylinder[i] - cyl_ref < 1e-3;
    const double cone_ref = ConeClearanceReference(query, subset[i], cp.cone_half_angle, kLMax, cp.ray_offset);
    const double resolution = 3e-4;
    EXPECT_GE(maps.cylinder[i], cyl_ref - resolution) << "sample " << i;
    EXPECT_GE(maps.cone[i], cone_ref - resolution) << "sample " << i;
    cyl_gap += maps.cylinder[i] - cyl_ref;
    cone_gap += maps.cone[i] - cone_ref;
    cyl_max = std::max(cyl_max, maps.cylinder[i] - cyl_ref);
    cone_max = std::max(cone_max, maps.cone[i] - cone_ref);
  }
  // And they do not miss much: most samples agree with the reference within a millimetre.
  EXPECT_GT(close, static_cast<int>(0.8 * subset.size()));
  std::printf("bundle - reference over %zu samples: CylCM mean %.5f max %.5f m; ConCM mean %.5f max %.5f m\n", subset.size(),
              cyl_gap / subset.size(), cyl_max, cone_gap / subset.size(), cone_max);
  RecordProperty("cylcm_mean_gap_m", std::to_string(cyl_gap / subset.size()));
  RecordProperty("concm_mean_gap_m", std::to_string(cone_gap / subset.size()));
}

TEST(Clearance, TheSameForAnyThreadCount) {
  Diagnostics d;
  auto scene = LoadScene(testing::SourceDir() / "scenes/4B-seed7.yaml", Params{}, d);
  ASSERT_TRUE(scene.has_value());
  const std::unique_ptr<World> world = MakeWorld(*scene);
  const ObjectSamples samples = SampleSceneObject(*scene);
  const ClearanceMaps one = ComputeClearanceMaps(*world, samples.combined, kRadius, kLength, kLMax, scene->params.clearance, 1);
  const ClearanceMaps two = ComputeClearanceMaps(*world, samples.combined, kRadius, kLength, kLMax, scene->params.clearance, 2);
  EXPECT_EQ(one.cylinder, two.cylinder);
  EXPECT_EQ(one.cone, two.cone);
  EXPECT_EQ(one.unsafe, two.unsafe);
  EXPECT_EQ(one.rays, two.rays);
}

}  // namespace
}  // namespace graspsynth
