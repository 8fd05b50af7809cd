// The command line: check on the bundled files, corrupted copies, URDFs without a sidecar, the
// scene generator's determinism, usage errors and exit statuses.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

#include "cli.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

using testing::SourceDir;

struct Result {
  int status;
  std::string out, err;
};

Result Cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int status = cli::Main(args, out, err);
  return {status, out.str(), err.str()};
}

std::vector<std::string> BundledYaml() {
  std::vector<std::string> files;
  for (const char* dir : {"hands/barrett", "hands/shadow", "scenes", "configs"}) {
    for (const auto& entry : std::filesystem::directory_iterator(SourceDir() / dir)) {
      if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Check, EveryBundledFileIsValid) {
  const std::vector<std::string> files = BundledYaml();
  ASSERT_GE(files.size(), 6u);
  std::vector<std::string> args{"check"};
  args.insert(args.end(), files.begin(), files.end());
  const Result r = Cli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const std::string& f : files) EXPECT_NE(r.out.find(f + ": ok"), std::string::npos) << f;
}

TEST(Check, VerbosePrintsTheSceneSummary) {
  const Result r = Cli({"check", "-v", (SourceDir() / "scenes/4B-seed7.yaml").string()});
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* text : {"object samples O_dp:", "obstacles (9):", "hand barrett:", "preshape mug: admissible"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  }
}

// A scratch tree in which copies of the bundled files resolve their relative references: the
// hands and the object library are links to the source tree's.
std::filesystem::path ScratchTree() {
  const auto root = testing::FreshTempDir("cli");
  std::filesystem::create_directories(root / "scenes");
  std::filesystem::create_directory_symlink(SourceDir() / "scenes/objects", root / "scenes/objects");
  std::filesystem::create_directories(root / "hands");
  std::filesystem::create_directories(root / "configs");
  for (const char* hand : {"barrett", "shadow", "hrp3"}) {
    std::filesystem::create_directories(root / "hands" / hand);
    for (const auto& entry : std::filesystem::directory_iterator(SourceDir() / "hands" / hand)) {
      std::filesystem::copy_file(entry.path(), root / "hands" / hand / entry.path().filename());
    }
  }
  return root;
}

int LineCount(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

TEST(Check, ACorruptedCopyOfAnyBundledFileExitsTwoNamingFileAndLine) {
  const auto root = ScratchTree();
  for (const std::string& original : BundledYaml()) {
    const std::filesystem::path relative = std::filesystem::path(original).lexically_relative(SourceDir());
    const std::filesystem::path copy = root / relative;
    const std::string text = testing::ReadText(original);
    // An unknown key at the end of the file.
    testing::WriteText(copy, text + "bogus_key: 1\n");
    Result r = Cli({"check", copy.string()});
    EXPECT_EQ(r.status, 2) << relative;
    const std::string where = copy.string() + ":" + std::to_string(LineCount(text) + 1) + ":1: error: at 'bogus_key': unknown key";
    EXPECT_NE(r.err.find(where), std::string::npos) << relative << "\n" << r.err;
    EXPECT_NE(r.err.find(copy.string() + ": 1 error\n"), std::string::npos) << r.err;
    // A YAML syntax error on line 2.
    const size_t first_newline = text.find('\n');
    testing::WriteText(copy, text.substr(0, first_newline + 1) + "key: [unclosed\n" + text.substr(first_newline + 1));
    r = Cli({"check", copy.string()});
    EXPECT_EQ(r.status, 2) << relative;
    EXPECT_NE(r.err.find(copy.string() + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("YAML syntax error"), std::string::npos) << relative << "\n" << r.err;
    // Restore, so that later files that refer to this one still load.
    testing::WriteText(copy, text);
  }
}

// Each kind of bad input in a copy of a bundled file: exit 2 and one located message.
TEST(Check, EveryKindOfBadInputExitsTwoWithItsMessage) {
  struct Case {
    const char* file;
    const char* from;
    const char* to;
    const char* message;
  };
  const std::vector<Case> cases{
      {"scenes/4B-seed7.yaml", "mesh: objects/pitcher.obj", "mesh: objects/pitcher_missing.obj",
       "at 'obstacles[6].mesh': file '"},
      {"scenes/4B-seed7.yaml", "position: [0, 0, 0]", "position: [0, zero, 0]",
       "at 'object.pose.position[1]': expected a number, got 'zero'"},
      {"scenes/4B-seed7.yaml", "position: [0, 0, 0]", "position: [0, .inf, 0]",
       "at 'object.pose.position[1]': expected a finite number, got '.inf'"},
      {"scenes/4B-seed7.yaml", "orientation: [1, 0, 0, 0]", "orientation: [0, 0, 0, 0]",
       "at 'object.pose.orientation': expected a unit quaternion [w, x, y, z], got the zero quaternion"},
      {"scenes/4B-seed7.yaml", "preshape: mug", "preshape: teacup", "at 'preshape': preshape 'teacup' is not in '"},
      {"hands/barrett/preshapes.yaml", "    f1_prox: 1.5\n", "    f1_prox: 2.6\n",
       "at 'preshapes.mug.f1_prox': expected a number in [0, 2.443], got 2.6"},
      {"hands/barrett/preshapes.yaml", "    f1_prox: 1.5\n", "    f1_prox: 1.5\n    f4_prox: 0.05\n",
       "at 'preshapes.mug.f4_prox': preshape 'mug' sets joint 'f4_prox', which the URDF does not have"},
      {"hands/barrett/barrett.yaml", "l_max: 0.120", "l_max: -0.1", "at 'l_max': expected a number in (0, inf), got -0.1"},
      {"hands/shadow/shadow.yaml", "  FFJ3: 1\n", "  FFJ3: 1\n  FFJ9: 1\n", "at 'closing.FFJ9': joint 'FFJ9' does not exist"},
      {"configs/paper.yaml", "population: 160", "population: 0", "at 'ga.population': expected an integer in [2, 1000000], got 0"},
      {"configs/paper.yaml", "solver: ipopt", "solver: cplex", "at 'force_closure.solver': expected one of: ipopt, glpk; got 'cplex'"},
  };
  for (const Case& k : cases) {
    const auto root = ScratchTree();
    const std::filesystem::path copy = root / k.file;
    std::string text = testing::ReadText(SourceDir() / k.file);
    const size_t at = text.find(k.from);
    ASSERT_NE(at, std::string::npos) << k.file << ": " << k.from;
    text.replace(at, std::string(k.from).size(), k.to);
    testing::WriteText(copy, text);
    const Result r = Cli({"check", copy.string()});
    EXPECT_EQ(r.status, 2) << k.file << ": " << k.to;
    EXPECT_NE(r.err.find(copy.string() + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(k.message), std::string::npos) << k.file << ": " << k.to << "\n" << r.err;
  }
}

TEST(Check, AnInadmissiblePreshapeIsReported) {
  const Result r = Cli({"check", (SourceDir() / "tests/data/barrett_preshapes_bad.yaml").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("barrett_preshapes_bad.yaml:8:5: error: at 'preshapes.paddle': preshape 'paddle' is not admissible: "),
            std::string::npos)
      << r.err;
}

TEST(Check, AUrdfWithoutSidecarLoadsAndCheckSaysWhatTheSidecarNeeds) {
  const auto dir = testing::FreshTempDir("urdf");
  const auto urdf = testing::WriteText(dir / "gripper.urdf", R"(<?xml version="1.0"?>
<robot name="gripper">
  <link name="base"><collision><geometry><box size="0.06 0.04 0.03"/></geometry></collision></link>
  <link name="left"><collision><origin xyz="0 0 0.03"/><geometry><box size="0.01 0.02 0.06"/></geometry></collision></link>
  <link name="right"><collision><origin xyz="0 0 0.03"/><geometry><box size="0.01 0.02 0.06"/></geometry></collision></link>
  <joint name="left_slide" type="prismatic"><parent link="base"/><child link="left"/><origin xyz="0.02 0 0.015"/>
    <axis xyz="-1 0 0"/><limit lower="0" upper="0.02" effort="1" velocity="1"/></joint>
  <joint name="right_slide" type="prismatic"><parent link="base"/><child link="right"/><origin xyz="-0.02 0 0.015"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.02" effort="1" velocity="1"/><mimic joint="left_slide"/></joint>
</robot>
)");
  const Result r = Cli({"check", urdf.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(urdf.string() + ": ok (URDF without a sidecar)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("has no graspsynth sidecar"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 links, 2 joints with values"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("- {joint: right_slide, leader: left_slide, ratio: 1, offset: 0}"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("# actuated joints: left_slide"), std::string::npos) << r.out;
  // The preshape set to copy, as comments, with each actuated joint within its limits.
  EXPECT_NE(r.out.find("#   preshapes:\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("#       left_slide: 0   # limits [0, 0.02]"), std::string::npos) << r.out;
  // Saved as it is, the output is YAML: the verdict is a comment, and check reads it as a sidecar
  // (whose preshape file does not exist yet: the only problem it reports).
  EXPECT_EQ(r.out.rfind("# ", 0), 0u) << r.out;
  const auto saved = testing::WriteText(dir / "gripper.yaml", r.out);
  const Result again = Cli({"check", saved.string()});
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("preshapes.yaml"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("unknown key"), std::string::npos) << again.err;
}

TEST(Check, MissingFilesAndUsage) {
  Result r = Cli({"check", "/nonexistent/scene.yaml"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/scene.yaml: error: cannot open file"), std::string::npos) << r.err;
  r = Cli({"check"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no FILE given"), std::string::npos);
  r = Cli({"check", "--frobnicate", "x.yaml"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown option '--frobnicate'"), std::string::npos) << r.err;
  r = Cli({"check", "--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("usage: graspsynth check", 0), 0u);
}

TEST(SceneCommand, SameArgumentsSameBytes) {
  const Result a = Cli({"scene", "--object", "B", "--seed", "7"});
  const Result b = Cli({"scene", "--seed", "7", "--object", "B"});
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.out, testing::ReadText(SourceDir() / "scenes/4B-seed7.yaml"));
  const Result c = Cli({"scene", "--object", "D", "--seed", "7"});
  EXPECT_NE(c.out, a.out);
  EXPECT_NE(c.out.find("mesh: objects/dog_statue.obj"), std::string::npos);
  EXPECT_NE(c.out.find("preshape: statue"), std::string::npos);
}

TEST(SceneCommand, OutWritesAFileThatLoadsFromWhereItIsSaved) {
  // A scene saved outside scenes/ with --out names its meshes and hand relative to its own folder,
  // so it loads there; the same scene on stdout (paths relative to scenes/) saved there does not.
  const auto dir = testing::FreshTempDir("scene_out");
  const std::filesystem::path file = dir / "sub" / "mine.yaml";
  std::filesystem::create_directories(file.parent_path());
  const Result r = Cli({"scene", "--object", "B", "--seed", "7", "--out", file.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + file.string()), std::string::npos) << r.out;
  const Result check = Cli({"check", file.string()});
  EXPECT_EQ(check.status, 0) << check.err;
  testing::WriteText(dir / "sub" / "stdout.yaml", Cli({"scene", "--object", "B", "--seed", "7"}).out);
  const Result moved = Cli({"check", (dir / "sub" / "stdout.yaml").string()});
  EXPECT_EQ(moved.status, 2);
  EXPECT_NE(moved.err.find("needs --out FILE or --relative-to DIR"), std::string::npos) << moved.err;
  // Bad uses: both placements at once, a folder as the file; nothing written.
  const Result both = Cli({"scene", "--object", "B", "--seed", "7", "--out", file.string(), "--relative-to", dir.string()});
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("not both"), std::string::npos) << both.err;
  const Result folder = Cli({"scene", "--object", "B", "--seed", "7", "--out", dir.string()});
  EXPECT_EQ(folder.status, 2);
  EXPECT_NE(folder.err.find("must name a file"), std::string::npos) << folder.err;
  std::filesystem::remove_all(dir);
}

TEST(BenchCommand, QuickIsItsOwnProtocol) {
  const Result both = Cli({"bench", "--quick", "--protocol", (SourceDir() / "configs/golden.yaml").string(), "--out", "/nonexistent/x"});
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("give --quick or --protocol, not both"), std::string::npos) << both.err;
  // The quick protocol and its parameters are bundled and valid.
  for (const char* file : {"configs/quick.yaml", "configs/quick-params.yaml"}) {
    const Result r = Cli({"check", (SourceDir() / file).string()});
    EXPECT_EQ(r.status, 0) << file << ": " << r.err;
  }
}

TEST(Cli, VersionNamesTheToolItsCommitAndDependencies) {
  for (const char* flag : {"--version", "-V"}) {
    const Result r = Cli({flag});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("graspsynth ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("git "), std::string::npos) << r.out;
    for (const char* dep : {"Eigen ", "Bullet ", "Ipopt ", "GLPK 5.", "tinygltf "}) EXPECT_NE(r.out.find(dep), std::string::npos) << dep;
    EXPECT_EQ(r.err, "");
  }
}

TEST(SceneCommand, BadUsageExitsTwoAndWritesNothing) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"scene", "--object", "Z", "--seed", "1"}, {"scene", "--object", "B", "--seed", "-3"},
        {"scene", "--object", "B", "--seed", "7x"}, {"scene", "--object", "B"}, {"scene", "--seed", "1"},
        {"scene", "--object", "B", "--seed", "1", "--kind", "dishwasher"}, {"scene", "--bogus"}}) {
    const Result r = Cli(args);
    EXPECT_EQ(r.status, 2) << args.back();
    EXPECT_EQ(r.out, "") << args.back();
    EXPECT_NE(r.err.find("graspsynth scene: "), std::string::npos) << r.err;
  }
}

TEST(SceneCommand, BadObjectMeshUsageExitsTwoWithOneMessage) {
  const auto dir = testing::FreshTempDir("scene_mesh");
  const std::string mug = (SourceDir() / "scenes/objects/mug_small.obj").string();
  const std::string flat = testing::WriteText(dir / "flat.obj", "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0.1 0.1 0\nf 1 2 3\nf 2 4 3\n").string();
  const std::string junk = testing::WriteText(dir / "junk.obj", "this is not a mesh\n").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"scene", "--object", "B", "--object-mesh", mug, "--preshape", "mug", "--seed", "1"}, "exactly one of --object and --object-mesh"},
      {{"scene", "--object-mesh", mug, "--seed", "1"}, "--object-mesh needs --preshape"},
      {{"scene", "--object-mesh", (dir / "missing.ply").string(), "--preshape", "mug", "--seed", "1"}, "missing.ply: no such file"},
      {{"scene", "--object-mesh", flat, "--preshape", "mug", "--seed", "1"}, "flat or degenerate"},
      {{"scene", "--object-mesh", junk, "--preshape", "mug", "--seed", "1"}, "junk.obj"},
      {{"scene", "--object-mesh", mug, "--preshape", "mugg", "--seed", "1"}, "preshape 'mugg' is not in"},
      {{"scene", "--object", "B", "--preshape", "mugg", "--seed", "1"}, "(it has: mug, mug_wide, t_shape"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = Cli(args);
    EXPECT_EQ(r.status, 2) << message << ": " << r.err;
    EXPECT_EQ(r.out, "") << message;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  // The library's own mug as a mesh of one's own: a scene (it names the mesh only).
  const Result ok = Cli({"scene", "--object-mesh", mug, "--preshape", "mug", "--seed", "1", "--relative-to", dir.string()});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("preshape: mug"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Timing values replaced by a placeholder: everything else must match byte for byte.
std::string MaskTimings(const std::string& text) {
  std::string out;
  size_t at = 0;
  while (true) {
    const size_t key = text.find("_s\":", at);
    if (key == std::string::npos) break;
    const size_t value = key + (text.compare(key + 4, 1, " ") == 0 ? 5 : 4);
    size_t end = value;
    while (end < text.size() && text[end] != ',' && text[end] != '}') ++end;
    out += text.substr(at, value - at) + "T";
    at = end;
  }
  return out + text.substr(at);
}

TEST(RunCommand, SameSeedSameFileForOneAndTwoThreads) {
  const auto dir = testing::FreshTempDir("run");
  const std::string scene = (SourceDir() / "scenes/4B-seed7.yaml").string();
  const Result one = Cli({"run", scene, "--seed", "5", "--threads", "1", "--out", (dir / "one.json").string()});
  const Result two = Cli({"run", scene, "--seed", "5", "--threads", "2", "--out", (dir / "two.json").string()});
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  const std::string a = testing::ReadText(dir / "one.json"), b = testing::ReadText(dir / "two.json");
  EXPECT_EQ(MaskTimings(a), MaskTimings(b));
  EXPECT_NE(a.find("\"cylcm_s\":"), std::string::npos);
  EXPECT_NE(MaskTimings(a).find("\"cylcm_s\":T"), std::string::npos);
  // The file's fixed keys (SPEC §8), read as JSON by a reader of its own.
  const nlohmann::json j = nlohmann::json::parse(a);
  for (const char* key : {"scene", "hand", "urdf", "preshape", "method", "seed", "params", "object", "timings", "grasps"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["hand"], "barrett");
  EXPECT_EQ(j["preshape"], "mug");
  EXPECT_EQ(j["method"], "ga");
  EXPECT_EQ(j["seed"], 5);
  EXPECT_TRUE(j["object"].contains("centroid") && j["object"].contains("max_radius"));
  ASSERT_EQ(j["grasps"].size(), 16u);
  EXPECT_EQ(j["grasps"][15]["rank"], 16);
  for (const char* key : {"cost", "cost_terms", "hpo", "root_pose", "joints", "valid", "reason", "epsilon", "contacts"}) {
    EXPECT_TRUE(j["grasps"][0].contains(key)) << key;
  }
  EXPECT_TRUE(j["grasps"][0]["joints"].contains("f1_spread"));
  EXPECT_TRUE(j["grasps"][0]["cost_terms"].contains("F"));
  EXPECT_NE(one.out.find("search: 160 seeds"), std::string::npos) << one.out;
  // A different seed, a different file.
  const Result other = Cli({"run", scene, "--seed", "6", "--out", (dir / "other.json").string()});
  ASSERT_EQ(other.status, 0);
  EXPECT_NE(MaskTimings(testing::ReadText(dir / "other.json")), MaskTimings(a));
}

TEST(RunCommand, RandomSamplingToCsv) {
  const auto dir = testing::FreshTempDir("run");
  const Result r = Cli({"run", (SourceDir() / "scenes/4B-seed7.yaml").string(), "--method", "random", "--out",
                        (dir / "g.csv").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = testing::ReadText(dir / "g.csv");
  EXPECT_EQ(csv.rfind("rank,cost,F,S,X,set,px,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1008);  // the top 10 % of 10,080
  EXPECT_NE(r.out.find("search: 10080 seeds"), std::string::npos) << r.out;
}

TEST(RunCommand, BadInputWritesNothing) {
  const auto dir = testing::FreshTempDir("run");
  const auto out = dir / "g.json";
  const std::string scene = (SourceDir() / "scenes/4B-seed7.yaml").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", scene, "--method", "annealing", "--out", out.string()},
        {"run", scene, "--seed", "x", "--out", out.string()},
        {"run", scene, "--threads", "0", "--out", out.string()},
        {"run", scene, "--out", (dir / "g.txt").string()},
        {"run", scene, "--preshape", "cup", "--out", out.string()},
        {"run", "/nonexistent.yaml", "--out", out.string()},
        {"run", "--out", out.string()}}) {
    const Result r = Cli(args);
    EXPECT_EQ(r.status, 2) << args[2];
    EXPECT_FALSE(std::filesystem::exists(out)) << args[2];
    EXPECT_FALSE(std::filesystem::exists(dir / "g.txt"));
  }
}

TEST(Main, HelpAndUnknownCommands) {
  EXPECT_EQ(Cli({"--help"}).status, 0);
  EXPECT_EQ(Cli({}).status, 2);
  const Result r = Cli({"frobnicate"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos);
  EXPECT_EQ(Cli({"scene", "--help"}).status, 0);
}

}  // namespace
}  // namespace graspsynth
