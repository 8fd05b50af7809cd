// The hand-made scenes 1–3 (SPEC §6): each loads, no two bodies touch, and each meets the
// difficulty criterion fixed before any method runs: at most 20 % of the object's samples have a
// CylCM above the fixed cylinder's length. Scene 1 yields valid GA grasps; scenes 2 and 3 do not
// yet (measured and printed here, asserted when they do; see docs/design.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "run/run.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

std::optional<Scene> Load(const std::string& name, Params params = {}) {
  Diagnostics d;
  auto scene = LoadScene(testing::SourceDir() / "scenes" / name, params, d);
  EXPECT_TRUE(scene.has_value()) << d.FormatAll();
  return scene;
}

std::unique_ptr<CollisionShape> ShapeOf(const BodyGeometry& g) {
  CollisionGeometry c;
  if (g.primitive) c.primitives.push_back({*g.primitive, Eigen::Isometry3d::Identity()});
  for (const Mesh& piece : g.convex_pieces) c.convex_meshes.emplace_back(Eigen::Isometry3d::Identity(), piece);
  if (c.empty()) c.convex_meshes.emplace_back(Eigen::Isometry3d::Identity(), g.surface);
  return std::make_unique<CollisionShape>(c);
}

// Every pair of the scene's bodies (collision pieces, primitives) is apart.
void ExpectNoTwoBodiesTouch(const Scene& scene) {
  const std::unique_ptr<World> world = MakeWorld(scene);
  ContactQuery query(*world);
  std::vector<std::unique_ptr<CollisionShape>> shapes;
  for (int i = 0; i < world->num_bodies(); ++i) shapes.push_back(ShapeOf(*world->body(i).geometry));
  for (int i = 0; i < world->num_bodies(); ++i) {
    for (int j = i + 1; j < world->num_bodies(); ++j) {
      for (const Contact& c : query.PairContacts(*shapes[i], world->body(i).X_WB, *shapes[j], world->body(j).X_WB, 0.0)) {
        EXPECT_GT(c.distance, 0.0) << world->body(i).geometry->name << " and " << world->body(j).geometry->name;
      }
    }
  }
}

class PaperScene : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperScene, LoadsWithNoTwoBodiesTouchingAndMeetsTheDifficultyCriterion) {
  auto scene = Load(GetParam());
  ASSERT_TRUE(scene.has_value());
  ExpectNoTwoBodiesTouch(*scene);
  const SceneModels models = PrepareScene(*scene, 2);
  int clear = 0;
  for (double c : models.maps.cylinder) clear += c > scene->hand->sidecar().cylinder.length;
  const double fraction = static_cast<double>(clear) / models.maps.cylinder.size();
  std::printf("%s: %d of %zu object samples (%.1f %%) clear the fixed part\n", GetParam().c_str(), clear,
              models.maps.cylinder.size(), 100 * fraction);
  EXPECT_LE(fraction, 0.20);
  EXPECT_GT(clear, 0);  // but not closed off entirely
}

INSTANTIATE_TEST_SUITE_P(Scenes, PaperScene, ::testing::Values(std::string("1-dish-rack.yaml"), std::string("2-table-of-mugs.yaml"), std::string("3-shelf.yaml")));
// Their dev versions (scripts/dev_handmade_scenes.py), on which the T's preshape is chosen, are
// held to the same: no touching bodies, as hard by the same criterion.
std::vector<std::string> DevScenes() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(testing::SourceDir() / "scenes" / "dev"))
    if (entry.path().extension() == ".yaml") names.push_back("dev/" + entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}
INSTANTIATE_TEST_SUITE_P(DevScenes, PaperScene, ::testing::ValuesIn(DevScenes()));
// The committed dev scenes are exactly what their generator writes (so the scenes a choice was
// made on can be made again from the script and its seed).
TEST(PaperScenes, TheDevScenesAreTheGeneratorsOutput) {
  const auto dir = testing::FreshTempDir("dev_scenes");
  const std::string command = "python3 " + (testing::SourceDir() / "scripts/dev_handmade_scenes.py").string() +
                              " --out " + (dir / "dev").string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::vector<std::string> written;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "dev")) written.push_back("dev/" + entry.path().filename().string());
  std::sort(written.begin(), written.end());
  EXPECT_EQ(written, DevScenes());
  for (const std::string& name : written) {
    EXPECT_EQ(testing::ReadText(dir / name), testing::ReadText(testing::SourceDir() / "scenes" / name)) << name;
  }
  std::filesystem::remove_all(dir);
}

// The two-handed scenes 5 and 6 (paper Fig. 12) and their dev variants: each loads with the pair,
// no two bodies touch, and the pair's seeds exist (sample pairs with opposing normals at the
// preshape's width whose CylCM clear the wrists), as the scenes' written criteria require.
class TwoHandedScene : public ::testing::TestWithParam<std::string> {};

TEST_P(TwoHandedScene, LoadsWithThePairNoTwoBodiesTouchingAndPairSeedsToDraw) {
  auto scene = Load(GetParam());
  ASSERT_TRUE(scene.has_value());
  ASSERT_TRUE(scene->hand->is_pair());
  ExpectNoTwoBodiesTouch(*scene);
  const SceneModels models = PrepareScene(*scene, 2);
  Rng rng(1);
  long long pairs = 0;
  const std::vector<Hpo> seeds = PairSeeds(*scene, models, 10, rng, &pairs);
  std::printf("%s: %lld sample pairs fit the preshape\n", GetParam().c_str(), pairs);
  EXPECT_GT(pairs, 0);
  EXPECT_EQ(seeds.size(), 10u);
}

std::vector<std::string> TwoHandedScenes() {
  std::vector<std::string> names{"5-carton.yaml", "6-jug-at-wall.yaml"};
  std::vector<std::string> dev;
  for (const auto& entry : std::filesystem::directory_iterator(testing::SourceDir() / "scenes" / "dev-two-handed"))
    if (entry.path().extension() == ".yaml") dev.push_back("dev-two-handed/" + entry.path().filename().string());
  std::sort(dev.begin(), dev.end());
  names.insert(names.end(), dev.begin(), dev.end());
  return names;
}
INSTANTIATE_TEST_SUITE_P(Scenes, TwoHandedScene, ::testing::ValuesIn(TwoHandedScenes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param.substr(0, info.param.size() - 5);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(PaperScenes, TheTwoHandedDevScenesAreTheGeneratorsOutput) {
  const auto dir = testing::FreshTempDir("dev_two_handed");
  const std::string command = "python3 " + (testing::SourceDir() / "scripts/dev_two_handed_scenes.py").string() +
                              " --out " + (dir / "dev").string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  size_t written = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "dev")) {
    ++written;
    EXPECT_EQ(testing::ReadText(entry.path()),
              testing::ReadText(testing::SourceDir() / "scenes" / "dev-two-handed" / entry.path().filename()))
        << entry.path().filename();
  }
  EXPECT_EQ(written, TwoHandedScenes().size() - 2);
  std::filesystem::remove_all(dir);
}

TEST(PaperScenes, TheGaFindsValidGraspsInEachScene) {
  Params params;
  params.force_closure.solver = "glpk";
  for (const char* name : {"1-dish-rack.yaml", "2-table-of-mugs.yaml", "3-shelf.yaml"}) {
    auto scene = Load(name, params);
    ASSERT_TRUE(scene.has_value());
    // Runs succeed or fail nearly as a whole (the top-16 rule converges the population), so the
    // count is over four seeds.
    int valid = 0, validated = 0;
    for (uint64_t seed = 1; seed <= 4; ++seed) {
      RunOptions options;
      options.seed = seed;
      const RunResult r = RunMethod(*scene, options);
      for (const Validation& v : r.validations) valid += v.valid;
      validated += r.proposal.to_validate;
    }
    std::printf("%s, GA seeds 1-4: %d of %d valid\n", name, valid, validated);
    EXPECT_GE(valid, 1) << name;
  }
}

}  // namespace
}  // namespace graspsynth
