// End to end through the command line: the planner's valid grasps are confirmed by the
// independent verifier, from a grasp file and from a bench's raw rows; a grasp moved into the
// clutter, or one whose fingers would close through it, is not.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

#include "cli.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

int Cli(const std::vector<std::string>& args, std::string* out) {
  std::ostringstream o, e;
  const int status = cli::Main(args, o, e);
  *out = o.str() + e.str();
  return status;
}

TEST(VerifyEndToEnd, EveryValidGraspOfARunIsConfirmedAndATamperedOneIsNot) {
  const std::filesystem::path dir = testing::FreshTempDir("verify_e2e");
  const std::string scene = (testing::SourceDir() / "scenes" / "4B-seed7.yaml").string();
  std::string out;
  ASSERT_EQ(Cli({"run", scene, "--out", (dir / "g.json").string(), "--threads", "2"}, &out), 0) << out;
  nlohmann::json file = nlohmann::json::parse(testing::ReadText(dir / "g.json"));
  int valid = 0;
  for (const auto& g : file["grasps"]) valid += g["valid"].get<bool>();
  ASSERT_GT(valid, 0);
  ASSERT_EQ(Cli({"verify", scene, (dir / "g.json").string(), "--threads", "2"}, &out), 0) << out;
  EXPECT_NE(out.find("verify: " + std::to_string(valid) + " of " + std::to_string(valid) + " grasps said to be valid confirmed"),
            std::string::npos)
      << out;

  // The first valid grasp moved onto an obstacle (the hand frame placed at an obstacle's centre).
  nlohmann::json tampered = file;
  nlohmann::json kept = nlohmann::json::array();
  for (auto& g : tampered["grasps"])
    if (g["valid"].get<bool>() && kept.empty()) kept.push_back(g);
  ASSERT_EQ(kept.size(), 1u);
  const std::string text = testing::ReadText(scene);
  const size_t at = text.find("position: [", text.find("obstacles:"));
  ASSERT_NE(at, std::string::npos);
  std::istringstream position(text.substr(at + 11));
  double x, y, z;
  char comma;
  position >> x >> comma >> y >> comma >> z;
  kept[0]["root_pose"]["position"] = {x, y, z};
  tampered["grasps"] = kept;
  testing::WriteText(dir / "t.json", tampered.dump());
  EXPECT_EQ(Cli({"verify", scene, (dir / "t.json").string()}, &out), 1) << out;
  EXPECT_NE(out.find("clutter_at_start"), std::string::npos) << out;

  // A grasp file without the controller's path cannot be re-checked: said so, not confirmed.
  kept[0] = file["grasps"][0];
  for (auto& g : file["grasps"])
    if (g["valid"].get<bool>()) kept[0] = g;
  kept[0].erase("path");
  tampered["grasps"] = kept;
  testing::WriteText(dir / "p.json", tampered.dump());
  EXPECT_EQ(Cli({"verify", scene, (dir / "p.json").string()}, &out), 1) << out;
  EXPECT_NE(out.find("no controller path"), std::string::npos) << out;

  // The path names its joints: a writer that reorders JSON keys (this test's sorted json does)
  // loses nothing.
  for (auto& g : file["grasps"]) ASSERT_TRUE(!g["valid"].get<bool>() || g["path"]["joints"].size() == g["joints"].size());

  // Bad input: exit 2 with the file named.
  EXPECT_EQ(Cli({"verify", scene, (dir / "missing.json").string()}, &out), 2);
  EXPECT_NE(out.find("missing.json"), std::string::npos) << out;
}

TEST(VerifyEndToEnd, EveryValidGraspOfABenchsRawRowsIsConfirmed) {
  const std::filesystem::path dir = testing::FreshTempDir("verify_bench");
  std::string out;
  ASSERT_EQ(Cli({"bench", "--objects", "B", "--scenes", "1", "--runs", "1", "--table1-runs", "1", "--fig9-seeds", "0",
                 "--methods", "ga", "--no-handmade", "--threads", "2", "--out", (dir / "b").string()},
                &out),
            0)
      << out;
  ASSERT_EQ(Cli({"verify", "--bench", (dir / "b").string(), "--threads", "2", "--out", (dir / "v.csv").string()}, &out), 0) << out;
  EXPECT_NE(out.find("confirmed (100.00 %)"), std::string::npos) << out;
  const std::string csv = testing::ReadText(dir / "v.csv");
  EXPECT_EQ(csv.rfind("id,group,claimed_valid", 0), 0u);
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_FALSE(std::filesystem::exists(dir / "v.csv.partial"));

  // A run stopped part way: FILE.partial holds the first scene in full and the second scene's
  // first row cut off. --resume checks only the second scene again and ends with the same file.
  auto scene_of = [&](size_t line_start) {  // ids are experiment/scene/method/run/rank
    const size_t a = csv.find('/', line_start) + 1;
    return csv.substr(a, csv.find('/', a) - a);
  };
  size_t cut = csv.find('\n') + 1;
  const std::string first = scene_of(cut);
  int first_rows = 0;
  while (cut < csv.size() && scene_of(cut) == first) cut = csv.find('\n', cut) + 1, ++first_rows;
  ASSERT_GT(first_rows, 0);
  ASSERT_LT(cut + 20, csv.size());  // a second scene follows
  testing::WriteText(dir / "r.csv.partial", csv.substr(0, cut + 20));
  ASSERT_EQ(Cli({"verify", "--bench", (dir / "b").string(), "--threads", "2", "--out", (dir / "r.csv").string(), "--resume"}, &out), 0)
      << out;
  EXPECT_NE(out.find("resuming: " + std::to_string(first_rows) + " grasps of 1 scenes already checked"), std::string::npos) << out;
  EXPECT_NE(out.find("confirmed (100.00 %)"), std::string::npos) << out;
  EXPECT_EQ(testing::ReadText(dir / "r.csv"), csv);
  EXPECT_FALSE(std::filesystem::exists(dir / "r.csv.partial"));

  // A FILE.partial that is not the verifier's: bad input, named, and left as it was.
  testing::WriteText(dir / "x.csv.partial", "id,something else\n");
  EXPECT_EQ(Cli({"verify", "--bench", (dir / "b").string(), "--out", (dir / "x.csv").string(), "--resume"}, &out), 2) << out;
  EXPECT_NE(out.find("x.csv.partial:1: not a verify CSV"), std::string::npos) << out;
  EXPECT_EQ(testing::ReadText(dir / "x.csv.partial"), "id,something else\n");
  EXPECT_EQ(Cli({"verify", "--bench", (dir / "b").string(), "--resume"}, &out), 2) << out;
}

}  // namespace
}  // namespace graspsynth
