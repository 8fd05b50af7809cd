// The CI regression: a reduced bench (configs/regression.yaml: Table I for objects A and D, and
// the grasp tables in scenes 1-3 and five generated scenes of each; ~4 minutes) must not fall below
// the floors of results/ci_thresholds.yaml, derived by scripts/ci_thresholds.py from the
// committed results, and the GA must still beat random sampling where the committed results
// show it ahead.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <sstream>

#include "protocol/bench.h"
#include "cli.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

// percent per (table file, key columns joined by '|') from a written table.
std::map<std::string, double> Percents(const std::string& text, int key_columns, int percent_column) {
  std::map<std::string, double> out;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    std::string key;
    for (int k = 0; k < key_columns; ++k) key += (k ? "|" : "") + f[k];
    out[key] = std::stod(f[percent_column]);
  }
  return out;
}

TEST(Regression, SuccessRatesStayAboveTheirFloors) {
  const auto dir = testing::FreshTempDir("regression");
  const auto params = testing::WriteText(dir / "glpk.yaml", "force_closure:\n  solver: glpk\n");
  const YAML::Node floors = YAML::LoadFile((testing::SourceDir() / "results/ci_thresholds.yaml").string());
  std::ostringstream out, err;
  ASSERT_EQ(cli::Main({"bench", "--protocol", (testing::SourceDir() / "configs/regression.yaml").string(), "--threads", "2",
                       "--params", params.string(), "--out", (dir / "bench").string()},
                      out, err),
            0)
      << err.str();
  std::map<std::string, std::string> tables;
  for (const auto& [name, text] : MakeTables({dir / "bench"})) tables[name] = text;

  const auto table1 = Percents(tables.at("table1_ga_vs_random.csv"), 3, 5);  // hand|object|method
  for (const auto& object : floors["table1"]) {
    const std::string o = object.first.as<std::string>();
    const double ga = table1.at("barrett|" + o + "|ga"), random = table1.at("barrett|" + o + "|random");
    EXPECT_GE(ga, object.second["ga"]["floor"].as<double>()) << "Table I, " << o << ", GA";
    EXPECT_GE(random, object.second["random"]["floor"].as<double>()) << "Table I, " << o << ", random sampling";
    if (object.second["ga_beats_random"].as<bool>()) EXPECT_GT(ga, random) << "Table I, " << o;
    std::printf("Table I %s: GA %.2f %% (committed %.2f), random %.2f %% (committed %.2f)\n", o.c_str(), ga,
                object.second["ga"]["committed"].as<double>(), random, object.second["random"]["committed"].as<double>());
  }
  const auto table3 = Percents(tables.at("table3_baselines.csv"), 3, 5);  // hand|scene|method
  for (const auto& scene : floors["table3_table"]) {
    const std::string s = scene.first.as<std::string>();
    const double percent = table3.at("barrett|" + s + "|table");
    EXPECT_GE(percent, scene.second["floor"].as<double>()) << "Table III, scene " << s << ", grasp tables";
    std::printf("Table III %s, grasp tables: %.2f %% (committed %.2f)\n", s.c_str(), percent, scene.second["committed"].as<double>());
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace graspsynth
