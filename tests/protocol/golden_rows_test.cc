// The regression: the golden slice of the protocol (configs/golden.yaml on the dev split, with
// configs/golden-params.yaml: Table I's GA and random sampling, the GA, grasp tables and primitives
// in scenes 1-3 and two generated scenes per object, Fig. 9 seeds; ~2,200 validated grasps) must
// give the committed raw rows (tests/data/golden/raw-rows.csv) row by row: the same jobs, and for
// every grasp the same valid, reason, reason_detail, fit set and colliding link and obstacle. Cost
// (and the hull-match share), ε and contact counts may move within the stated tolerances
// (reported); beyond them they fail too. A change meant to move results regenerates
// the rows with scripts/golden_rows.sh in the same commit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <tuple>

#include "cli.h"
#include "io/raw_rows.h"
#include "protocol/bench.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

// Tolerances for the values a different compiler or libm may move in their last digits.
constexpr double kCostRelative = 1e-9;
constexpr double kEpsilonAbsolute = 1e-6;
constexpr int kContacts = 1;

using Key = std::tuple<std::string, std::string, std::string, std::string, int, int>;

std::map<Key, RawRow> ByKey(const std::vector<RawRow>& rows) {
  std::map<Key, RawRow> out;
  for (const RawRow& r : rows) out[{r.hand, r.experiment, r.scene, r.method, r.run, r.rank}] = r;
  return out;
}

std::string Name(const Key& k) {
  return std::get<0>(k) + "/" + std::get<1>(k) + "/" + std::get<2>(k) + "/" + std::get<3>(k) + " run " +
         std::to_string(std::get<4>(k)) + " rank " + std::to_string(std::get<5>(k));
}

bool SameCost(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= kCostRelative * std::max(std::abs(a), std::abs(b));
}

TEST(GoldenRows, TheGoldenSliceGivesTheCommittedRows) {
  const auto dir = testing::FreshTempDir("golden");
  std::ostringstream out, err;
  ASSERT_EQ(cli::Main({"bench", "--protocol", (testing::SourceDir() / "configs/golden.yaml").string(), "--params",
                       (testing::SourceDir() / "configs/golden-params.yaml").string(), "--threads", "2", "--out",
                       (dir / "bench").string()},
                      out, err),
            0)
      << err.str();
  const std::vector<RawRow> golden_rows = ReadRawRows(testing::SourceDir() / "tests/data/golden/raw-rows.csv");
  const std::vector<RawRow> now_rows = ReadRawRows(dir / "bench" / "raw-1-of-1.csv");
  const auto golden = ByKey(golden_rows);
  const auto now = ByKey(now_rows);
  ASSERT_GT(golden.size(), 1000u);
  EXPECT_EQ(golden.size(), golden_rows.size()) << "the golden rows repeat a key";
  EXPECT_EQ(now.size(), now_rows.size()) << "the bench wrote a row twice";
  EXPECT_EQ(now_rows.size(), golden_rows.size());

  std::vector<std::string> failures, within;
  for (const auto& [key, g] : golden) {
    const auto it = now.find(key);
    if (it == now.end()) {
      failures.push_back(Name(key) + ": missing");
      continue;
    }
    const RawRow& r = it->second;
    if (r.valid != g.valid || r.reason != g.reason || r.object != g.object || r.scene_seed != g.scene_seed ||
        r.rows_in_run != g.rows_in_run || r.error != g.error || r.reason_detail != g.reason_detail || r.split != g.split ||
        r.fit_set != g.fit_set || r.touch_link != g.touch_link || r.touch_body != g.touch_body) {
      failures.push_back(Name(key) + ": " + (g.valid ? "valid" : "invalid") + " " + g.reason + "/" + g.reason_detail + " -> " +
                         (r.valid ? "valid" : "invalid") + " " + r.reason + "/" + r.reason_detail +
                         (r.error.empty() ? "" : " (" + r.error + ")") + (r.touch_body == g.touch_body ? "" : ", touch " + r.touch_body) +
                         (r.fit_set == g.fit_set ? "" : ", fit set " + r.fit_set));
      continue;
    }
    const double d_eps = std::abs(r.epsilon - g.epsilon);
    const int d_contacts = std::abs(r.contacts - g.contacts) + std::abs(r.contacts_unsafe - g.contacts_unsafe);
    if (!SameCost(r.cost, g.cost) || !SameCost(r.hull_share, g.hull_share) || d_eps > kEpsilonAbsolute || d_contacts > kContacts) {
      failures.push_back(Name(key) + ": cost " + std::to_string(g.cost) + " -> " + std::to_string(r.cost) + ", epsilon " +
                         std::to_string(g.epsilon) + " -> " + std::to_string(r.epsilon) + ", contacts " + std::to_string(g.contacts) +
                         " -> " + std::to_string(r.contacts));
    } else if (r.cost != g.cost && !(std::isnan(r.cost) && std::isnan(g.cost))) {
      within.push_back(Name(key) + ": cost moved by " + std::to_string(r.cost - g.cost));
    } else if (d_eps > 0 || d_contacts > 0) {
      within.push_back(Name(key) + ": epsilon moved by " + std::to_string(r.epsilon - g.epsilon) + ", contacts by " +
                       std::to_string(d_contacts));
    }
  }
  for (const auto& [key, r] : now)
    if (!golden.count(key)) failures.push_back(Name(key) + ": not in the golden rows");

  std::printf("golden rows: %zu compared, %zu differ, %zu moved within the tolerances (cost %g relative, epsilon %g, contacts %d)\n",
              golden.size(), failures.size(), within.size(), kCostRelative, kEpsilonAbsolute, kContacts);
  for (size_t k = 0; k < within.size() && k < 10; ++k) std::printf("  within tolerance: %s\n", within[k].c_str());
  std::string first;
  for (size_t k = 0; k < failures.size() && k < 20; ++k) first += "\n  " + failures[k];
  EXPECT_TRUE(failures.empty()) << failures.size() << " of " << golden.size()
                                << " golden rows differ (regenerate with scripts/golden_rows.sh only if the change is meant to"
                                   " move results); the first:"
                                << first;

  // Its tables, with every statistic (both z's, single-run and paired), recomputed independently.
  std::ostringstream tables_out, tables_err;
  ASSERT_EQ(cli::Main({"tables", (dir / "bench").string()}, tables_out, tables_err), 0) << tables_err.str();
  const std::string command = "python3 " + (testing::SourceDir() / "tests/protocol/recompute_tables.py").string() + " --protocol " +
                              (testing::SourceDir() / "configs/golden.yaml").string() + " " + (dir / "bench").string() + " " +
                              (dir / "bench").string();
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace graspsynth
