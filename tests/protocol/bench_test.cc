// The bench harness: a small bench gives byte-identical tables (timing columns aside) with 1 and
// 2 threads and as 1 shard or 3 merged; a bench killed with SIGKILL part way and resumed gives
// the uninterrupted tables and no duplicated raw rows; an independent script recomputes the
// tables from the raw rows.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "protocol/bench.h"
#include "cli.h"
#include "core/diagnostics.h"
#include "scene/random_scene.h"
#include "scene/scene.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

int Cli(std::vector<std::string> args) {
  std::ostringstream out, err;
  const int status = cli::Main(args, out, err);
  if (status != 0) ADD_FAILURE() << err.str();
  return status;
}

// A bench small enough for CI: object A's Table I scene (2 GA runs, random sampling), two
// generated scenes (2 GA runs, primitives), 40 Fig. 9 seeds; GLPK.
std::vector<std::string> SmallBench(const std::filesystem::path& out, const std::filesystem::path& params) {
  return {"bench",         "--scenes",      "2",  "--runs", "2", "--objects", "A", "--methods", "ga,random,primitives",
          "--table1-runs", "2", "--random-runs", "1", "--fig9-seeds", "40", "--no-handmade", "--params", params.string(), "--out", out.string()};
}

std::map<std::string, std::string> Tables(const std::vector<std::filesystem::path>& dirs, bool with_timings = false) {
  std::map<std::string, std::string> out;
  for (const auto& [name, text] : MakeTables(dirs))
    if (with_timings || name != "table4_runtimes.csv") out[name] = text;
  return out;
}

class Bench : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = testing::FreshTempDir("bench");
    params_ = testing::WriteText(dir_ / "glpk.yaml", "force_closure:\n  solver: glpk\n");
    auto args = SmallBench(dir_ / "one", params_);
    ASSERT_EQ(Cli(args), 0);
    reference_ = Tables({dir_ / "one"});
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::filesystem::path dir_, params_;
  static std::map<std::string, std::string> reference_;
};
std::filesystem::path Bench::dir_, Bench::params_;
std::map<std::string, std::string> Bench::reference_;

TEST_F(Bench, TablesAreTheSameForAnyThreadCountAndSharding) {
  ASSERT_EQ(reference_.size(), 7u);  // five tables (timings aside), tables.md, bench.yaml
  EXPECT_NE(reference_.at("table1_ga_vs_random.csv").find("barrett,A,random,1008,"), std::string::npos);
  EXPECT_NE(reference_.at("table3_baselines.csv").find("barrett,4A,primitives,"), std::string::npos);
  auto two = SmallBench(dir_ / "two-threads", params_);
  two.insert(two.end(), {"--threads", "2"});
  ASSERT_EQ(Cli(two), 0);
  EXPECT_EQ(Tables({dir_ / "two-threads"}), reference_);
  std::vector<std::filesystem::path> shards;
  for (int k = 1; k <= 3; ++k) {
    auto args = SmallBench(dir_ / ("shard" + std::to_string(k)), params_);
    args.insert(args.end(), {"--shard", std::to_string(k) + "/3"});
    ASSERT_EQ(Cli(args), 0);
    shards.push_back(dir_ / ("shard" + std::to_string(k)));
  }
  EXPECT_EQ(Tables(shards), reference_);
  // The bench's context goes beside the tables, their notes to tables.md; each CSV is its header
  // line and rows only, as any CSV reader (pandas.read_csv) wants it.
  EXPECT_NE(reference_.at("bench.yaml").find("git: "), std::string::npos);
  EXPECT_NE(reference_.at("bench.yaml").find("  ga.convergence_top: 16"), std::string::npos);
  EXPECT_NE(reference_.at("tables.md").find("## table2_scenes.csv\n\npercent: mean over scenes"), std::string::npos)
      << reference_.at("tables.md");
  EXPECT_NE(reference_.at("tables.md").find("Jobs that failed (reason `error`, left out of Tables I-III): 0."), std::string::npos);
  for (const auto& [name, text] : reference_) {
    if (name.size() < 4 || name.substr(name.size() - 4) != ".csv") continue;
    EXPECT_EQ(text.find('#'), std::string::npos) << name;
    EXPECT_EQ(text.rfind("hand,", 0), 0u) << name << ": " << text.substr(0, 80);
  }
}

TEST_F(Bench, AKilledBenchResumesToTheSameTablesWithoutDuplicates) {
  const auto out = dir_ / "killed";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::ostringstream o, e;
    ::_exit(cli::Main(SmallBench(out, params_), o, e));
  }
  // Kill it once some runs are on disk but before it is done.
  const auto raw = out / "raw-1-of-1.csv";
  bool killed = false;
  for (int i = 0; i < 6000 && !killed; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (std::filesystem::exists(raw) && std::filesystem::file_size(raw) > 4000) {
      ::kill(child, SIGKILL);
      killed = true;
    }
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(killed && WIFSIGNALED(status)) << "the bench finished before it could be killed";
  const size_t rows_before = ReadRawRows(raw).size();
  EXPECT_LT(rows_before, ReadRawRows(dir_ / "one" / "raw-1-of-1.csv").size());  // part way
  // Without --resume the directory is refused; with it the bench completes.
  {
    std::ostringstream o, e;
    EXPECT_EQ(cli::Main(SmallBench(out, params_), o, e), 2);
  }
  auto resume = SmallBench(out, params_);
  resume.push_back("--resume");
  ASSERT_EQ(Cli(resume), 0);
  EXPECT_EQ(Tables({out}), reference_);
  std::set<std::string> keys;
  for (const RawRow& r : ReadRawRows(raw)) {
    const std::string key = r.experiment + "|" + r.scene + "|" + r.method + "|" + std::to_string(r.run) + "|" + std::to_string(r.rank);
    EXPECT_TRUE(keys.insert(key).second) << "duplicated row " << key;
  }
}

TEST_F(Bench, AnIndependentScriptRecomputesTheTablesFromTheRawRows) {
  const auto written = dir_ / "tables";
  ASSERT_EQ(Cli({"tables", (dir_ / "one").string(), "--out", written.string()}), 0);
  const std::string command = "python3 " + (testing::SourceDir() / "tests/protocol/recompute_tables.py").string() + " " +
                              written.string() + " " + (dir_ / "one").string();
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

// A protocol of one's own, run with --protocol: its counts are what runs, and the test split's
// Table I scene is generated from the split's seed (not the dev split's committed file); the
// context records the split and the protocol as run.
TEST(Progress, TheWorkLeftIsCountedByKindOfJobNotByRuns) {
  // Two random-sampling runs left at 100 s each weigh more than ten GA runs at 2 s; a kind not
  // timed yet counts at the mean of all timed jobs ((100 + 2 + 2) / 3 s); preparing a scene took
  // 3 s on average and 4 scenes are left.
  std::map<std::string, WorkKind> kinds;
  kinds["table1/random"] = {2, 1, 100.0};
  kinds["table2/ga"] = {10, 2, 4.0};
  kinds["fig9/seed"] = {5, 0, 0.0};
  EXPECT_NEAR(WorkLeftSeconds(kinds, 4, 2, 6.0), 2 * 100.0 + 10 * 2.0 + 5 * (104.0 / 3) + 4 * 3.0, 1e-9);
  EXPECT_LT(WorkLeftSeconds({{"table2/ga", {3, 0, 0.0}}}, 1, 0, 0.0), 0);  // nothing timed yet: unknown
}

TEST(Protocol, ACustomProtocolRunsWhatItSaysOnTheTestSplit) {
  const auto dir = testing::FreshTempDir("protocol");
  const auto params = testing::WriteText(dir / "glpk.yaml", "force_closure:\n  solver: glpk\n");
  std::string text = testing::ReadText(testing::SourceDir() / "configs/protocol.yaml");
  text.replace(text.find("objects: [A, B, C, D]"), 21, "objects: [A]");
  text.replace(text.find("{ga: 63, random: 10}"), 20, "{ga: 1}");
  text.replace(text.find("generated: 100"), 14, "generated: 0");
  text.replace(text.find("seeds: 20000"), 12, "seeds: 0");
  const auto protocol = testing::WriteText(dir / "mine.yaml", text);
  ASSERT_EQ(Cli({"bench", "--protocol", protocol.string(), "--split", "test", "--no-handmade", "--params", params.string(),
                 "--out", (dir / "out").string()}),
            0);
  const std::vector<RawRow> rows = ReadRawRows(dir / "out" / "raw-1-of-1.csv");
  ASSERT_EQ(rows.size(), 16u);  // one GA run of Table I, its top 16
  for (const RawRow& r : rows) {
    EXPECT_EQ(r.experiment, "table1");
    EXPECT_EQ(r.scene, "4A-t1");
    EXPECT_EQ(r.scene_seed, DerivedSceneSeed(2, "table1/A", 0));
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "scenes" / "4A-t1.yaml"));
  const std::string context = testing::ReadText(dir / "out" / "bench.yaml");
  EXPECT_NE(context.find("seed: 2\nsplit: test\n"), std::string::npos) << context;
  EXPECT_NE(context.find("methods: {ga: 1}"), std::string::npos) << context;
  EXPECT_NE(context.find("handmade: []"), std::string::npos) << context;
  // A split and a contradicting seed, an unknown split, a broken protocol: usage errors.
  std::ostringstream out, err;
  EXPECT_EQ(cli::Main({"bench", "--protocol", protocol.string(), "--split", "test", "--seed", "1", "--out", (dir / "x").string()}, out, err), 2);
  EXPECT_NE(err.str().find("--split test runs seed 2, not --seed 1"), std::string::npos) << err.str();
  EXPECT_EQ(cli::Main({"bench", "--protocol", protocol.string(), "--split", "nosuch", "--out", (dir / "x").string()}, out, err), 2);
  // A run count for a method that does not run (this protocol's Table I has no random sampling;
  // --methods leaves out the GA) is a usage error, not silently ignored.
  std::ostringstream out3, err3;
  EXPECT_EQ(cli::Main({"bench", "--protocol", protocol.string(), "--random-runs", "3", "--out", (dir / "x").string()}, out3, err3), 2);
  EXPECT_NE(err3.str().find("--random-runs: random sampling does not run in Table I here"), std::string::npos) << err3.str();
  EXPECT_EQ(cli::Main({"bench", "--protocol", protocol.string(), "--methods", "table", "--table1-runs", "3", "--out",
                       (dir / "x").string()},
                      out3, err3),
            2);
  EXPECT_NE(err3.str().find("--table1-runs: the GA does not run in Table I here"), std::string::npos) << err3.str();
  text.replace(text.find("{ga: 1}"), 7, "{gaa: 1}");
  const auto broken = testing::WriteText(dir / "broken.yaml", text);
  std::ostringstream out2, err2;
  EXPECT_EQ(cli::Main({"bench", "--protocol", broken.string(), "--out", (dir / "x").string()}, out2, err2), 2);
  EXPECT_NE(err2.str().find("broken.yaml:18:"), std::string::npos) << err2.str();
  EXPECT_NE(err2.str().find("unknown method 'gaa'"), std::string::npos) << err2.str();
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
  std::filesystem::remove_all(dir);
}

// The generated scenes committed beside the raw rows of results/ name their meshes and hand by
// paths relative to their own folder: each must point at a file of this tree (they are written
// where the bench ran; a run made elsewhere and copied in must have its paths rewritten). Every
// scene's paths are checked from its YAML (loading all ~420 would take minutes), and one scene
// per folder is loaded by LoadScene itself.
TEST(CommittedResults, EveryScenePointsAtFilesOfTheTree) {
  namespace fs = std::filesystem;
  int scenes = 0;
  std::map<fs::path, fs::path> one_per_folder;
  for (const auto& entry : fs::recursive_directory_iterator(testing::SourceDir() / "results")) {
    const fs::path& file = entry.path();
    if (file.extension() != ".yaml" || file.parent_path().filename() != "scenes") continue;
    ++scenes;
    one_per_folder.emplace(file.parent_path(), file);
    const YAML::Node scene = YAML::LoadFile(file.string());
    std::vector<std::string> paths{scene["hand"].as<std::string>()};
    std::vector<YAML::Node> bodies{scene["object"]};
    for (const YAML::Node& obstacle : scene["obstacles"]) bodies.push_back(obstacle);
    for (const YAML::Node& body : bodies)
      for (const char* key : {"mesh", "collision", "decomposition"})
        if (body[key]) paths.push_back(body[key].as<std::string>());
    for (const std::string& path : paths)
      EXPECT_TRUE(fs::is_regular_file(file.parent_path() / path)) << file << ": " << path;
  }
  EXPECT_GT(scenes, 0);
  for (const auto& [folder, file] : one_per_folder) {
    Diagnostics diagnostics;
    EXPECT_TRUE(LoadScene(file, Params{}, diagnostics).has_value()) << diagnostics.FormatAll();
  }
}

// The rows of a written table (its '#' context lines skipped) as column name → value.
std::vector<std::map<std::string, std::string>> TableRows(const std::filesystem::path& file) {
  std::istringstream in(testing::ReadText(file));
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < header.size() && k < cells.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(row);
  }
  return rows;
}

// Every cell of the committed Tables I-III (results/full) has a floor in results/ci_thresholds.yaml
// (written by scripts/ci_thresholds.py) and is at or above it. This guards the committed data, not
// the code (the golden rows do that): committing lower success rates, or tables with cells the
// floors do not cover, needs a visible change of the floors.
TEST(CommittedResults, EveryTableCellIsAtOrAboveItsFloor) {
  const auto results = testing::SourceDir() / "results";
  const YAML::Node floors = YAML::LoadFile((results / "ci_thresholds.yaml").string());
  int cells = 0;
  auto check = [&](const YAML::Node& node, const std::map<std::string, std::string>& row, const std::string& what) {
    ++cells;
    ASSERT_TRUE(node && node["floor"]) << what << ": no floor in results/ci_thresholds.yaml (run scripts/ci_thresholds.py)";
    EXPECT_GE(std::stod(row.at("percent")), node["floor"].as<double>()) << what << " fell below its floor";
  };
  for (const auto& row : TableRows(results / "full/table1_ga_vs_random.csv")) {
    check(floors[row.at("hand")]["table1"][row.at("object")][row.at("method")], row,
          "Table I, " + row.at("object") + ", " + row.at("method"));
  }
  for (const auto& row : TableRows(results / "full/table2_scenes.csv")) {
    check(floors[row.at("hand")]["table2"][row.at("scene")], row, "Table II, scene " + row.at("scene"));
  }
  for (const auto& row : TableRows(results / "full/table3_baselines.csv")) {
    if (row.at("method") == "ga") continue;  // Table II's
    check(floors[row.at("hand")]["table3"][row.at("scene")][row.at("method")], row,
          "Table III, scene " + row.at("scene") + ", " + row.at("method"));
  }
  EXPECT_EQ(cells, 8 + 7 + 21);  // Table I: 4 objects x 2 methods; II: 7 scenes; III: 7 x 3 baselines
}

// `graspsynth tables` on the committed raw rows of results/reduced writes the committed tables byte
// for byte (the full run's raw rows are xz-compressed; results/README.md says how to check those).
TEST(CommittedResults, TheReducedRunsTablesAreWhatTablesWritesFromItsRawRows) {
  const auto results = testing::SourceDir() / "results/reduced";
  for (const auto& [name, text] : MakeTables({results / "bench"})) {
    EXPECT_EQ(text, testing::ReadText(results / name)) << name << " differs from what tables writes (rerun graspsynth tables)";
  }
}

}  // namespace
}  // namespace graspsynth
