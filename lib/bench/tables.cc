// `graspsynth tables`: SPEC §7's tables from raw rows only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "bench/bench.h"

namespace graspsynth {
namespace {

std::string F(double x, int digits = 4) {
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : "inf";
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", digits, x);
  return b;
}

// Two-sided 95 % Student t quantiles for 1..30 degrees of freedom, then the normal's.
double T95(int df) {
  static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  return df >= 1 && df <= 30 ? t[df - 1] : 1.960;
}

// Mean and 95 % half-width of values (0 half-width for fewer than two).
std::pair<double, double> MeanCi(const std::vector<double>& v) {
  if (v.empty()) return {std::nan(""), std::nan("")};
  double mean = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  if (v.size() < 2) return {mean, 0.0};
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / (v.size() - 1));
  return {mean, T95(static_cast<int>(v.size()) - 1) * sd / std::sqrt(static_cast<double>(v.size()))};
}

std::string JobKey(const RawRow& r) {
  return r.hand + "|" + r.experiment + "|" + r.scene + "|" + r.method + "|" + std::to_string(r.run);
}

// "4A-012" → "4A"; "1" → "1".
std::string SceneGroup(const std::string& scene) { return scene.size() > 2 && scene[0] == '4' ? scene.substr(0, 2) : scene; }

struct Count {
  int validated{0}, valid{0};
  double Percent() const { return validated ? 100.0 * valid / validated : std::nan(""); }
};

}  // namespace

std::vector<std::pair<std::string, std::string>> MakeTables(const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) throw std::runtime_error("tables: no bench directory given");
  // The context, the same for every shard of one bench.
  std::string context;
  for (const auto& dir : dirs) {
    std::ifstream in(dir / "bench.yaml", std::ios::binary);
    if (!in) throw std::runtime_error((dir / "bench.yaml").string() + ": missing (not a bench directory?)");
    const std::string text(std::istreambuf_iterator<char>(in), {});
    if (context.empty()) context = text;
    else if (text != context) throw std::runtime_error((dir / "bench.yaml").string() + " differs from " + (dirs[0] / "bench.yaml").string() + ": not shards of one bench");
  }
  std::string header;
  std::istringstream lines(context);
  for (std::string line; std::getline(lines, line);) header += "# " + line + "\n";

  // Raw rows of complete jobs, each job once.
  std::vector<RawRow> rows;
  std::set<std::string> seen_jobs;
  for (const auto& dir : dirs) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().filename().string().rfind("raw-", 0) == 0 && e.path().extension() == ".csv") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      std::vector<RawRow> got = ReadRawRows(file);
      std::map<std::string, int> count;
      for (const RawRow& r : got) ++count[JobKey(r)];
      std::set<std::string> here;
      for (RawRow& r : got) {
        const std::string key = JobKey(r);
        if (count[key] != r.rows_in_run || seen_jobs.count(key)) continue;
        here.insert(key);
        rows.push_back(std::move(r));
      }
      seen_jobs.insert(here.begin(), here.end());
    }
  }
  // A canonical order: the tables must not depend on sharding or on the order jobs finished.
  std::sort(rows.begin(), rows.end(), [](const RawRow& a, const RawRow& b) {
    return std::tie(a.hand, a.experiment, a.scene, a.method, a.run, a.rank) <
           std::tie(b.hand, b.experiment, b.scene, b.method, b.run, b.rank);
  });

  std::vector<std::pair<std::string, std::string>> out;
  // Table I.
  {
    std::map<std::tuple<std::string, std::string, std::string>, Count> c;
    for (const RawRow& r : rows) {
      if (r.experiment != "table1") continue;
      Count& k = c[{r.hand, r.object, r.method}];
      ++k.validated;
      k.valid += r.valid;
    }
    std::string t = header + "hand,object,method,validated,valid,percent\n";
    for (const auto& [key, k] : c) {
      t += std::get<0>(key) + "," + std::get<1>(key) + "," + std::get<2>(key) + "," + std::to_string(k.validated) + "," +
           std::to_string(k.valid) + "," + F(k.Percent(), 2) + "\n";
    }
    out.emplace_back("table1_ga_vs_random.csv", t);
  }
  // Per scene and method of Tables II/III: counts and per-run percentages.
  struct SceneStats {
    Count total;
    std::map<int, Count> per_run;
  };
  std::map<std::tuple<std::string, std::string, std::string>, SceneStats> per_scene;  // (hand, method, scene)
  for (const RawRow& r : rows) {
    if (r.experiment != "table2") continue;
    SceneStats& s = per_scene[{r.hand, r.method, r.scene}];
    ++s.total.validated;
    s.total.valid += r.valid;
    ++s.per_run[r.run].validated;
    s.per_run[r.run].valid += r.valid;
  }
  // Groups: scenes 1, 2, 3 alone (CI over runs), 4X over their scenes (CI over scenes).
  struct GroupStats {
    int runs{0};
    Count total;
    std::vector<double> percents;  // per scene (4X) or per run (1–3)
  };
  std::map<std::tuple<std::string, std::string, std::string>, GroupStats> groups;  // (hand, method, group)
  for (const auto& [key, s] : per_scene) {
    const auto& [hand, method, scene] = key;
    GroupStats& g = groups[{hand, method, SceneGroup(scene)}];
    g.runs += static_cast<int>(s.per_run.size());
    g.total.validated += s.total.validated;
    g.total.valid += s.total.valid;
    if (SceneGroup(scene) == scene) {
      for (const auto& [run, k] : s.per_run) g.percents.push_back(k.Percent());
    } else {
      g.percents.push_back(s.total.Percent());
    }
  }
  {
    std::string t = header + "# percent: mean over scenes of each scene's percent (4X), over runs (scenes 1-3); ci95: Student t half-width\n";
    t += "hand,scene,runs,validated,valid,percent,ci95\n";
    for (const auto& [key, g] : groups) {
      if (std::get<1>(key) != "ga") continue;
      const auto [mean, ci] = MeanCi(g.percents);
      t += std::get<0>(key) + "," + std::get<2>(key) + "," + std::to_string(g.runs) + "," + std::to_string(g.total.validated) + "," +
           std::to_string(g.total.valid) + "," + F(mean, 2) + "," + F(ci, 2) + "\n";
    }
    out.emplace_back("table2_scenes.csv", t);
  }
  {
    std::string t = header + "# percent: as in table2 (mean over scenes for 4X)\n";
    t += "hand,scene,method,validated,valid,percent\n";
    for (const auto& [key, g] : groups) {
      const auto [mean, ci] = MeanCi(g.percents);
      (void)ci;
      t += std::get<0>(key) + "," + std::get<2>(key) + "," + std::get<1>(key) + "," + std::to_string(g.total.validated) + "," +
           std::to_string(g.total.valid) + "," + F(mean, 2) + "\n";
    }
    out.emplace_back("table3_baselines.csv", t);
  }
  // Table IV: timing columns, over the generated scenes' GA runs.
  {
    struct Times {
      std::map<std::string, std::pair<double, double>> maps;  // scene → (cylcm, concm)
      std::map<std::string, double> cost;                     // job → cost_s
      double validation{0};
      int grasps{0};
    };
    std::map<std::pair<std::string, std::string>, Times> times;
    for (const RawRow& r : rows) {
      if (r.experiment != "table2" || r.method != "ga" || SceneGroup(r.scene) == r.scene) continue;
      Times& t = times[{r.hand, r.object}];
      t.maps[r.scene] = {r.cylcm_s, r.concm_s};
      t.cost[JobKey(r)] = r.cost_s;
      t.validation += r.validation_s;
      ++t.grasps;
    }
    std::string t = header + "# timing columns (seconds): means per scene (maps), per run (cost), per grasp (validation)\n";
    t += "hand,object,cylcm_s,concm_s,cost_s,total_s,validation_per_grasp_s\n";
    for (const auto& [key, v] : times) {
      double cyl = 0, con = 0, cost = 0;
      for (const auto& [scene, m] : v.maps) cyl += m.first, con += m.second;
      for (const auto& [job, c] : v.cost) cost += c;
      cyl /= v.maps.size(), con /= v.maps.size(), cost /= v.cost.size();
      t += key.first + "," + key.second + "," + F(cyl, 4) + "," + F(con, 4) + "," + F(cost, 4) + "," + F(cyl + con + cost, 4) + "," +
           F(v.grasps ? v.validation / v.grasps : std::nan(""), 5) + "\n";
    }
    out.emplace_back("table4_runtimes.csv", t);
  }
  // Fig. 9: percent valid per decile of the finite costs, and the infinite-cost bin.
  {
    std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, bool>>> seeds;
    for (const RawRow& r : rows)
      if (r.experiment == "fig9") seeds[{r.hand, r.object}].push_back({r.cost, r.valid});
    std::string t = header + "# deciles of the finite costs (bins 1-10, cost_min..cost_max), then the infinite-cost bin\n";
    t += "hand,object,cost_bin,cost_min,cost_max,n,percent_valid\n";
    for (auto& [key, v] : seeds) {
      std::vector<std::pair<double, bool>> finite, infinite;
      for (const auto& s : v) (std::isfinite(s.first) ? finite : infinite).push_back(s);
      std::stable_sort(finite.begin(), finite.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (int b = 0; b < 10 && !finite.empty(); ++b) {
        const size_t lo = finite.size() * b / 10, hi = finite.size() * (b + 1) / 10;
        if (hi <= lo) continue;
        int valid = 0;
        for (size_t i = lo; i < hi; ++i) valid += finite[i].second;
        t += key.first + "," + key.second + "," + std::to_string(b + 1) + "," + F(finite[lo].first, 6) + "," + F(finite[hi - 1].first, 6) +
             "," + std::to_string(hi - lo) + "," + F(100.0 * valid / (hi - lo), 2) + "\n";
      }
      int valid = 0;
      for (const auto& s : infinite) valid += s.second;
      t += key.first + "," + key.second + ",inf,inf,inf," + std::to_string(infinite.size()) + "," +
           F(infinite.empty() ? std::nan("") : 100.0 * valid / infinite.size(), 2) + "\n";
    }
    out.emplace_back("fig9_cost_vs_success.csv", t);
  }
  // Fig. 8: contacts of (up to) 1000 valid random-sampling grasps by their samples' safety.
  {
    std::map<std::pair<std::string, std::string>, std::tuple<int, int, int>> c;  // grasps, contacts, unsafe
    for (const RawRow& r : rows) {
      if (r.experiment != "table1" || r.method != "random" || !r.valid) continue;
      auto& [grasps, contacts, unsafe] = c[{r.hand, r.object}];
      if (grasps >= 1000) continue;
      ++grasps;
      contacts += r.contacts;
      unsafe += r.contacts_unsafe;
    }
    std::string t = header + "# contacts of valid random-sampling grasps (Table I scenes, best-ranked first, at most 1000)\n";
    t += "hand,object,grasps,contacts,contacts_safe,contacts_unsafe,fraction_unsafe\n";
    for (const auto& [key, v] : c) {
      const auto& [grasps, contacts, unsafe] = v;
      t += key.first + "," + key.second + "," + std::to_string(grasps) + "," + std::to_string(contacts) + "," +
           std::to_string(contacts - unsafe) + "," + std::to_string(unsafe) + "," +
           F(contacts ? static_cast<double>(unsafe) / contacts : std::nan(""), 4) + "\n";
    }
    out.emplace_back("fig8_contact_safety.csv", t);
  }
  return out;
}

}  // namespace graspsynth
