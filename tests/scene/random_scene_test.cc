// Random clutter scenes: deterministic by seed, different across seeds, and no two bodies
// intersect, checked independently of the generator (which tests convex pieces with GJK): here
// dense points on every body's surface mesh must lie outside every other body's surface mesh,
// by ray parity against the meshes.
#include <gtest/gtest.h>

#include "geometry/sampling.h"
#include "scene/random_scene.h"
#include "scene/scene.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

using testing::SourceDir;

RandomSceneOptions Options(const std::string& object, uint64_t seed,
                           const std::filesystem::path& scene_dir = SourceDir() / "scenes") {
  RandomSceneOptions o;
  o.object = object;
  o.seed = seed;
  o.objects_dir = SourceDir() / "scenes/objects";
  o.scene_dir = scene_dir;
  o.hand = SourceDir() / "hands/barrett/barrett.yaml";
  return o;
}

// The independent check: is some point of body i's surface (4 mm samples) inside body j's
// surface mesh (ray parity against the mesh, not the convex pieces the generator uses)?
std::vector<Eigen::Vector3d> SurfacePoints(const World& world, int i, uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector3d> points;
  for (const DirectedPoint& dp : SampleSurface(world.body(i).geometry->surface, 0.004, rng)) {
    points.push_back(world.body(i).X_WB * dp.p);
  }
  return points;
}

bool Inside(const World& world, const std::vector<Eigen::Vector3d>& points, int j) {
  for (const Eigen::Vector3d& p : points)
    if (world.IsInsideBody(j, p)) return true;
  return false;
}

bool Intersects(const World& world, int i, int j, uint64_t seed) { return Inside(world, SurfacePoints(world, i, seed), j); }

TEST(RandomScene, TheIntersectionCheckSeesOverlaps) {
  // Two small mugs 3 cm apart overlap; 20 cm apart they do not.
  Diagnostics d;
  auto scene = LoadScene(SourceDir() / "scenes/4B-seed7.yaml", Params{}, d);
  ASSERT_TRUE(scene.has_value());
  auto mug = scene->object.geometry;
  Eigen::Isometry3d near = Eigen::Isometry3d::Identity(), far = Eigen::Isometry3d::Identity();
  near.translation().x() = 0.03;
  far.translation().x() = 0.2;
  EXPECT_TRUE(Intersects(World({{mug, Eigen::Isometry3d::Identity(), true}, {mug, near, false}}), 0, 1, 1));
  EXPECT_FALSE(Intersects(World({{mug, Eigen::Isometry3d::Identity(), true}, {mug, far, false}}), 0, 1, 1));
}

TEST(RandomScene, SameSeedSameBytesOtherSeedOtherScene) {
  const std::string a = RandomSceneYaml(Options("B", 7));
  EXPECT_EQ(a, RandomSceneYaml(Options("B", 7)));
  EXPECT_NE(a, RandomSceneYaml(Options("B", 8)));
  // The committed scenes 4A–4D (seed 7 each) are this generator's output.
  EXPECT_EQ(a, testing::ReadText(SourceDir() / "scenes/4B-seed7.yaml"));
  for (const char* object : {"A", "C", "D"}) {
    EXPECT_EQ(RandomSceneYaml(Options(object, 7)), testing::ReadText(SourceDir() / ("scenes/4" + std::string(object) + "-seed7.yaml")))
        << object;
  }
}

TEST(RandomScene, UnknownObject) { EXPECT_THROW(RandomSceneYaml(Options("E", 1)), std::invalid_argument); }

TEST(RandomScene, NoTwoBodiesIntersect) {
  const uint64_t base = testing::TestSeed(100);
  for (const char* object : {"A", "B", "C", "D"}) {
    for (uint64_t seed = base; seed < base + 2; ++seed) {
      const auto dir = testing::FreshTempDir("random");
      const auto path = testing::WriteText(dir / "scene.yaml", RandomSceneYaml(Options(object, seed, dir)));
      Diagnostics d;
      auto scene = LoadScene(path, Params{}, d);
      ASSERT_TRUE(scene.has_value()) << object << seed << ": " << (d.items().empty() ? "" : d.items().front().Format());
      ASSERT_EQ(scene->obstacles.size(), 9u);
      const std::unique_ptr<World> world = MakeWorld(*scene);
      // Obstacle centres in the 0.5 m cube.
      for (const SceneBody& b : scene->obstacles) {
        EXPECT_LE(b.X_WB.translation().cwiseAbs().maxCoeff(), 0.25 + 1e-9) << b.name;
      }
      for (int i = 0; i < world->num_bodies(); ++i) {
        const std::vector<Eigen::Vector3d> points = SurfacePoints(*world, i, seed * 31 + i);
        for (int j = 0; j < world->num_bodies(); ++j) {
          if (j != i) EXPECT_FALSE(Inside(*world, points, j)) << object << " seed " << seed << ": body " << i << " reaches into body " << j;
        }
      }
    }
  }
}

// A mesh of one's own as the object (`scene --object-mesh`): named by `mesh:` only, the scene
// loads, the obstacles stay out of the mesh (checked by ray parity against its triangles, not the
// hull the generator uses), and a preshape is required.
TEST(RandomScene, AMeshOfOnesOwnAsTheObject) {
  const auto dir = testing::FreshTempDir("own_mesh");
  // A 6 x 4 x 8 cm box as an OBJ of its own, in a folder apart from the scene.
  const auto mesh = testing::WriteText(dir / "meshes" / "my_box.obj",
                                       "v -0.03 -0.02 0\nv 0.03 -0.02 0\nv 0.03 0.02 0\nv -0.03 0.02 0\n"
                                       "v -0.03 -0.02 0.08\nv 0.03 -0.02 0.08\nv 0.03 0.02 0.08\nv -0.03 0.02 0.08\n"
                                       "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                                       "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  RandomSceneOptions o = Options("ignored", 3, dir / "scenes");
  o.object_mesh = mesh;
  EXPECT_THROW(RandomSceneYaml(o), std::invalid_argument);  // no preshape
  o.preshape = "box";
  const std::string text = RandomSceneYaml(o);
  EXPECT_EQ(text, RandomSceneYaml(o));
  EXPECT_NE(text.find("object:\n  mesh: ../meshes/my_box.obj\n  pose:"), std::string::npos) << text;
  EXPECT_NE(text.find("preshape: box\n"), std::string::npos);
  const auto path = testing::WriteText(dir / "scenes" / "scene.yaml", text);
  Diagnostics d;
  auto scene = LoadScene(path, Params{}, d);
  ASSERT_TRUE(scene.has_value()) << (d.items().empty() ? "" : d.items().front().Format());
  EXPECT_EQ(scene->obstacles.size(), 9u);
  EXPECT_TRUE(scene->object.collision.empty());
  const std::unique_ptr<World> world = MakeWorld(*scene);
  const std::vector<Eigen::Vector3d> object_points = SurfacePoints(*world, 0, 5);
  for (int j = 1; j < world->num_bodies(); ++j) {
    EXPECT_FALSE(Inside(*world, object_points, j)) << "the object reaches into body " << j;
    EXPECT_FALSE(Inside(*world, SurfacePoints(*world, j, 7 + j), 0)) << "body " << j << " reaches into the object";
  }
}

}  // namespace
}  // namespace graspsynth
