// Scenes: loading the bundled one, bad input with locations, primitives and the support plane.
#include <gtest/gtest.h>

#include "scene/scene.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

using testing::SourceDir;
using testing::WriteText;

// Loads scene text written into scenes/ of a temporary copy of the source tree's references.
struct Loaded {
  std::optional<Scene> scene;
  std::string messages;
  std::filesystem::path path;
};

Loaded LoadText(const std::string& text) {
  // The scene sits in the source tree's scenes/ folder so its relative paths resolve; a unique
  // name keeps parallel runs apart.
  const auto dir = testing::FreshTempDir("scene");
  const auto path = dir / "scene.yaml";
  WriteText(path, text);
  Loaded out;
  out.path = path;
  Diagnostics d;
  out.scene = LoadScene(path, Params{}, d);
  out.messages = d.FormatAll();
  return out;
}

std::string Objects() { return (SourceDir() / "scenes/objects").string(); }
std::string BarrettHand() { return (SourceDir() / "hands/barrett/barrett.yaml").string(); }

std::string MugScene(const std::string& object_extra = "", const std::string& tail = "") {
  return "object:\n"                                                 // 1
         "  mesh: " + Objects() + "/mug_small.obj\n"                 // 2
         "  collision: " + Objects() + "/mug_small_pieces.obj\n"     // 3
         "  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}\n" +  // 4
         object_extra +
         "obstacles:\n"
         "  - name: shelf\n"
         "    primitive: {type: box, size: [0.6, 0.3, 0.02]}\n"
         "    pose: {position: [0, 0, 0.25], orientation: [1, 0, 0, 0]}\n"
         "hand: " + BarrettHand() + "\n"
         "preshape: mug\n" + tail;
}

TEST(Scene, TheBundledSceneLoads) {
  Diagnostics d;
  auto scene = LoadScene(SourceDir() / "scenes/4B-seed7.yaml", Params{}, d);
  ASSERT_TRUE(scene.has_value()) << (d.items().empty() ? "" : d.items().front().Format());
  EXPECT_TRUE(d.items().empty()) << d.FormatWarnings();
  EXPECT_EQ(scene->obstacles.size(), 9u);
  EXPECT_EQ(scene->preshape, "mug");
  EXPECT_EQ(scene->hand->name(), "barrett");
  EXPECT_FALSE(scene->object.geometry->convex_pieces.empty());
  EXPECT_EQ(scene->object.decomposition.size(), 2u);
  // Bodies that share files share geometry.
  EXPECT_EQ(scene->obstacles[0].geometry, scene->object.geometry);
  const std::unique_ptr<World> world = MakeWorld(*scene);
  EXPECT_EQ(world->num_bodies(), 10);
  EXPECT_EQ(world->object_index(), 0);
  const std::string summary = SceneSummary(*scene);
  EXPECT_NE(summary.find("object samples O_dp"), std::string::npos) << summary;
}

TEST(Scene, TheDigestNamesTheBodiesTheirPosesAndMeshes) {
  Diagnostics d;
  auto b = LoadScene(SourceDir() / "scenes/4B-seed7.yaml", Params{}, d);
  auto b_again = LoadScene(SourceDir() / "scenes/4B-seed7.yaml", Params{}, d);
  auto alone = LoadScene(SourceDir() / "scenes/mug_small_alone.yaml", Params{}, d);
  ASSERT_TRUE(b && b_again && alone);
  const std::string digest = SceneDigest(*b);
  EXPECT_EQ(digest.size(), 16u);
  EXPECT_EQ(SceneDigest(*b_again), digest);
  // The same object at the same pose without its clutter is another scene.
  EXPECT_NE(SceneDigest(*alone), digest);
  // So is an obstacle moved by a micrometre, or renamed.
  Scene moved = *b;
  moved.obstacles[3].X_WB.translation().x() += 1e-6;
  EXPECT_NE(SceneDigest(moved), digest);
  Scene renamed = *b;
  renamed.obstacles[0].name += "_x";
  EXPECT_NE(SceneDigest(renamed), digest);
}

TEST(Scene, AMinimalSceneWithAPrimitiveObstacle) {
  const Loaded l = LoadText(MugScene());
  ASSERT_TRUE(l.scene.has_value()) << l.messages;
  EXPECT_EQ(l.messages, "");
  const std::unique_ptr<World> world = MakeWorld(*l.scene);
  // Straight up from the mug's rim into the shelf's underside at z = 0.24.
  const RayHit hit = world->CastRay({0, 0, 0.06}, Eigen::Vector3d::UnitZ(), 1.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.body, 1);
  EXPECT_NEAR(hit.distance, 0.18, 1e-9);
}

TEST(Scene, ASupportPlaneBecomesAnObstacle) {
  const Loaded l = LoadText(MugScene("", "support_plane: {point: [0, 0, -0.0545], normal: [0, 0, 1]}\n"));
  ASSERT_TRUE(l.scene.has_value()) << l.messages;
  ASSERT_EQ(l.scene->obstacles.size(), 2u);
  const std::unique_ptr<World> world = MakeWorld(*l.scene);
  const RayHit hit = world->CastRay({0.2, 0.2, 0.1}, -Eigen::Vector3d::UnitZ(), 1.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.p_W.z(), -0.0545, 1e-9);
}

TEST(Scene, MissingMeshFileNamesTheKeyAndTheFile) {
  std::string text = MugScene();
  text.replace(text.find("mug_small.obj"), 13, "no_such_mug.obj");
  const Loaded l = LoadText(text);
  EXPECT_FALSE(l.scene.has_value());
  EXPECT_NE(l.messages.find(l.path.string() + ":2:9: error: at 'object.mesh': file '"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("no_such_mug.obj' does not exist"), std::string::npos) << l.messages;
}

TEST(Scene, MeshAndPrimitiveTogetherIsAnError) {
  const Loaded l = LoadText(MugScene("  primitive: {type: sphere, radius: 0.05}\n"));
  EXPECT_FALSE(l.scene.has_value());
  EXPECT_NE(l.messages.find(":2:3: error: at 'object': both 'mesh' and 'primitive' are given (expected exactly one of them)"),
            std::string::npos)
      << l.messages;
}

TEST(Scene, BadPrimitiveValues) {
  std::string text = MugScene();
  text.replace(text.find("size: [0.6, 0.3, 0.02]"), 22, "size: [0.6, -0.3, 0.02]");
  const Loaded l = LoadText(text);
  EXPECT_FALSE(l.scene.has_value());
  EXPECT_NE(l.messages.find("at 'obstacles[0].primitive.size[1]': expected a number in (0, inf), got -0.3"), std::string::npos)
      << l.messages;
}

TEST(Scene, NaNPositionAndUnknownKeys) {
  std::string text = MugScene("  colour: red\n");
  text.replace(text.find("position: [0, 0, 0.25]"), 22, "position: [0, .nan, 0.25]");
  const Loaded l = LoadText(text);
  EXPECT_FALSE(l.scene.has_value());
  EXPECT_NE(l.messages.find(":5:3: error: at 'object.colour': unknown key 'colour' (expected one of: "), std::string::npos)
      << l.messages;
  EXPECT_NE(l.messages.find("at 'obstacles[0].pose.position[1]': expected a finite number, got '.nan'"), std::string::npos)
      << l.messages;
}

TEST(Scene, UnknownPreshapeListsTheAvailableOnes) {
  std::string text = MugScene();
  text.replace(text.find("preshape: mug"), 13, "preshape: cup");
  const Loaded l = LoadText(text);
  EXPECT_FALSE(l.scene.has_value());
  EXPECT_NE(l.messages.find("at 'preshape': preshape 'cup' is not in '"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("(it has: mug, mug_wide, t_shape, statue, box, bottle, dev_s00_p130, dev_s00_p100, dev_s60_p120, dev_s90_p100, dev_s90_p080, dev_s90_p120)"), std::string::npos) << l.messages;
}

TEST(Scene, ParamsOverridesAreStrict) {
  const Loaded ok = LoadText(MugScene("", "params: {cost: {match_radius: 0.03}}\n"));
  ASSERT_TRUE(ok.scene.has_value()) << ok.messages;
  EXPECT_EQ(ok.scene->params.cost.match_radius, 0.03);
  const Loaded bad = LoadText(MugScene("", "params: {cost: {match_radius: 0.03, gama: 1}}\n"));
  EXPECT_FALSE(bad.scene.has_value());
  EXPECT_NE(bad.messages.find("at 'params.cost.gama': unknown key 'gama' (expected one of: approach_check, direction_weight, fit_at, fit_set, hull_matches, match_radius, penetration_tolerance, penetration_weight, safety_set, safety_weight)"), std::string::npos)
      << bad.messages;
}

TEST(Scene, AMeshWithoutPiecesWarnsOnce) {
  std::string text = MugScene();
  text.erase(text.find("  collision:"), text.find("  pose:") - text.find("  collision:"));
  const Loaded l = LoadText(text);
  ASSERT_TRUE(l.scene.has_value()) << l.messages;
  EXPECT_NE(l.messages.find("warning: at 'object.mesh': no convex pieces given ('collision' key): contacts use the triangle mesh"),
            std::string::npos)
      << l.messages;
  EXPECT_TRUE(l.scene->object.geometry->convex_pieces.empty());
}

}  // namespace
}  // namespace graspsynth
