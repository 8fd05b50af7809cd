// End to end: `graspsynth run` writes a grasp file, and every grasp it marks valid is re-checked
// from the file alone by the independent checker (its own URDF kinematics and distances; see
// independent_check.h): no obstacle penetration beyond the tolerance, contacts on the object's
// surface and on the links they name, every touching link with a contact, force closure by the
// qhull hull, the written ε.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>
#include <sstream>

#include "cli.h"
#include "util/test_util.h"
#include "validate/independent_check.h"

namespace graspsynth {
namespace {

int Cli(const std::vector<std::string>& args, std::string* out, std::string* err = nullptr) {
  std::ostringstream o, e;
  const int status = cli::Main(args, o, e);
  *out = o.str();
  if (err) *err = e.str();
  else *out += e.str();
  return status;
}

// A generated scene written into `dir`, its relative paths made absolute (the tests never write
// into the source tree).
std::filesystem::path GeneratedScene(const std::filesystem::path& dir, const std::string& object, int seed) {
  std::string text, err;
  EXPECT_EQ(Cli({"scene", "--object", object, "--seed", std::to_string(seed)}, &text, &err), 0) << err;
  const std::string scenes = (testing::SourceDir() / "scenes").string() + "/";
  for (const std::string relative : {"objects/", "../hands/"}) {
    for (size_t at = 0; (at = text.find(": " + relative, at)) != std::string::npos; at += 2 + scenes.size()) {
      text.replace(at + 2, 0, scenes);
    }
  }
  return testing::WriteText(dir / ("4" + object + "-seed" + std::to_string(seed) + ".yaml"), text);
}

void ExpectReasonsFromTheList(const std::filesystem::path& file) {
  const std::string text = testing::ReadText(file);
  const std::set<std::string> allowed = {"ok", "obstacle_collision", "not_force_closure", "too_few_contacts",
                                         "start_in_collision", "no_candidate"};
  int seen = 0;
  const nlohmann::json file_json = nlohmann::json::parse(text);
  for (const auto& grasp : file_json.at("grasps")) {
    const std::string reason = grasp["reason"];
    EXPECT_TRUE(allowed.count(reason)) << reason;
    ++seen;
  }
  EXPECT_GT(seen, 0);
}

TEST(EndToEnd, ACylinderAloneGetsValidGraspsThatPassTheIndependentCheck) {
  const auto dir = testing::FreshTempDir("e2e_cylinder");
  const auto scene = testing::WriteText(dir / "cylinder.yaml",
                                        "object:\n"
                                        "  primitive: {type: cylinder, radius: 0.03, length: 0.15}\n"
                                        "  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}\n"
                                        "obstacles: []\n"
                                        "hand: " + (testing::SourceDir() / "hands/barrett/barrett.yaml").string() + "\n"
                                        "preshape: bottle\n");
  std::string log;
  // Random sampling: its top 64 are varied (the GA's converge on a few poses, valid or not).
  ASSERT_EQ(Cli({"run", scene.string(), "--method", "random", "--validate", "64", "--out", (dir / "g.json").string()}, &log), 0)
      << log;
  ExpectReasonsFromTheList(dir / "g.json");
  const testing::RecheckReport report = testing::RecheckGraspFile(dir / "g.json");
  EXPECT_EQ(report.grasps, 64);
  EXPECT_GE(report.valid, 1) << log;
  for (const std::string& problem : report.problems) ADD_FAILURE() << problem;
  std::filesystem::remove_all(dir);
}

TEST(EndToEnd, TheBundledSceneGetsValidGraspsThatPassTheIndependentCheck) {
  const auto dir = testing::FreshTempDir("e2e_t");
  std::string log;
  // The bundled scene (4A-seed7, the demo's) with the GA's seed 1; generated scenes of B, D and A
  // in the next test.
  const std::vector<std::pair<std::filesystem::path, std::vector<int>>> cases = {
      {testing::SourceDir() / "scenes/4A-seed7.yaml", {1}}};
  for (const auto& [scene, seeds] : cases) {
    int valid = 0;
    for (int seed : seeds) {
      const auto file = dir / (scene.stem().string() + "-" + std::to_string(seed) + ".json");
      ASSERT_EQ(Cli({"run", scene.string(), "--seed", std::to_string(seed), "--threads", "2", "--out", file.string()}, &log), 0) << log;
      ExpectReasonsFromTheList(file);
      const testing::RecheckReport report = testing::RecheckGraspFile(file);
      EXPECT_EQ(report.grasps, 16);
      valid += report.valid;
      for (const std::string& problem : report.problems) ADD_FAILURE() << scene << " seed " << seed << ": " << problem;
    }
    EXPECT_GE(valid, 1) << scene;
  }
  std::filesystem::remove_all(dir);
}

TEST(EndToEnd, TheMugSceneAndTwoGeneratedScenesGetValidGraspsThatPassTheIndependentCheck) {
  const auto dir = testing::FreshTempDir("e2e_bundled");
  const std::filesystem::path generated = GeneratedScene(dir, "D", 11), generated_t = GeneratedScene(dir, "A", 4);
  std::string log;
  for (const std::filesystem::path& scene : {testing::SourceDir() / "scenes/4B-seed7.yaml", generated, generated_t}) {
    int valid = 0;
    for (const char* method : {"ga", "random"}) {
      const auto file = dir / (scene.stem().string() + "-" + method + ".json");
      const int status = Cli({"run", scene.string(), "--method", method, "--validate", "48", "--threads", "2",
                              "--out", file.string()}, &log);
      ASSERT_TRUE(status == 0 || status == 1) << log;
      ExpectReasonsFromTheList(file);
      const testing::RecheckReport report = testing::RecheckGraspFile(file);
      EXPECT_EQ(report.grasps, 48);
      for (const std::string& problem : report.problems) ADD_FAILURE() << scene << " " << method << ": " << problem;
      std::cout << scene.filename().string() << " " << method << ": " << report.valid << " of 48 valid\n";
      valid += report.valid;
    }
    // How many is the planner's quality (results/); that there are some is validation's.
    EXPECT_GE(valid, 1) << scene;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace graspsynth
