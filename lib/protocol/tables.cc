// `graspsynth tables`: SPEC §7's tables from raw rows only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/files.h"
#include "core/number.h"
#include "io/bench_context.h"
#include "methods/method.h"
#include "protocol/bench.h"

namespace graspsynth {
namespace {


// Two-sided 95 % Student t quantiles: exact for 1..30 degrees of freedom, above that the
// Cornish-Fisher expansion about the normal's 1.95996 (within 1e-4 of the exact value).
double T95(int df) {
  static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df >= 1 && df <= 30) return t[df - 1];
  const double z = 1.959964, n = df;
  return z + (z * z * z + z) / (4 * n) + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * n * n);
}

// A percent with its standard error, the unit being a run or a scene (SPEC §10): from two or
// more units, the mean of their percents and the between-unit SE; from a single unit (random
// sampling's one run, a baseline in one scene), its pooled percent and the binomial SE of its
// grasps (independent draws for random sampling, distinct table or rule grasps for a baseline),
// none when all or none are valid.
struct Estimate {
  double percent{std::nan("")}, se{std::nan("")}, ci95{std::nan("")};
  int units{0};
};

Estimate Estimated(const std::vector<double>& unit_percents, int validated, int valid) {
  Estimate e;
  e.units = static_cast<int>(unit_percents.size());
  if (unit_percents.size() >= 2) {
    double mean = 0;
    for (double x : unit_percents) mean += x;
    mean /= unit_percents.size();
    double ss = 0;
    for (double x : unit_percents) ss += (x - mean) * (x - mean);
    e.percent = mean;
    e.se = std::sqrt(ss / (unit_percents.size() - 1) / unit_percents.size());
    e.ci95 = T95(e.units - 1) * e.se;
  } else if (validated > 0) {
    const double p = static_cast<double>(valid) / validated;
    e.percent = 100 * p;
    if (valid > 0 && valid < validated) {  // at 0 or 100 % the normal approximation gives no SE
      e.se = 100 * std::sqrt(p * (1 - p) / validated);
      e.ci95 = 1.959964 * e.se;
    }
  }
  return e;
}

// z of a − b for two independent estimates (nan when either has no SE, or both are 0).
double Z(const Estimate& a, const Estimate& b) {
  const double se = std::hypot(a.se, b.se);
  return std::isfinite(se) && se > 0 ? (a.percent - b.percent) / se : std::nan("");
}

// z of the mean paired difference a − b over the keys both have (scenes), nan for fewer than two.
double PairedZ(const std::map<std::string, double>& a, const std::map<std::string, double>& b) {
  std::vector<double> d;
  for (const auto& [key, x] : a)
    if (const auto it = b.find(key); it != b.end()) d.push_back(x - it->second);
  if (d.size() < 2) return std::nan("");
  double mean = 0, ss = 0;
  for (double x : d) mean += x;
  mean /= d.size();
  for (double x : d) ss += (x - mean) * (x - mean);
  const double se = std::sqrt(ss / (d.size() - 1) / d.size());
  return se > 0 ? mean / se : std::nan("");
}

// A z (or an se) for a CSV cell: empty when there is none.
std::string Cell(double x, int digits) { return std::isnan(x) ? std::string() : FormatFixed(x, digits); }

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
    if (!std::filesystem::exists(dir / "bench.yaml")) {
      throw std::runtime_error((dir / "bench.yaml").string() + ": missing (not a bench directory?)");
    }
    const std::string text = ReadFile(dir / "bench.yaml");
    if (context.empty()) context = text;
    else if (text != context) throw std::runtime_error((dir / "bench.yaml").string() + " differs from " + (dirs[0] / "bench.yaml").string() + ": not shards of one bench");
  }
  Diagnostics diagnostics;
  const std::optional<BenchContext> bench = ReadBenchContext(dirs[0] / "bench.yaml", MethodNames(), diagnostics);
  if (!bench) throw std::runtime_error(diagnostics.FormatAll());
  const int fig8_grasps = bench->protocol.fig8_grasps;
  // Each table's notes are written as '#' lines while it is made; at the end they move to tables.md
  // and the CSVs keep their header line and rows only (see the end of this function).

  // Raw rows of complete jobs, each job once.
  std::vector<RawRow> rows;
  std::set<std::string> seen_jobs;
  for (const auto& dir : dirs) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().filename().string().rfind("raw-", 0) == 0 && e.path().extension() == ".csv") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw std::runtime_error(dir.string() + ": no raw rows (expected files raw-K-of-N.csv beside bench.yaml)");
    for (const auto& file : files) {
      for (RawRow& r : CompleteJobs(ReadRawRows(file, nullptr, CutTail::kReport), &seen_jobs)) rows.push_back(std::move(r));
    }
  }
  // A canonical order: the tables must not depend on sharding or on the order jobs finished.
  std::sort(rows.begin(), rows.end(), [](const RawRow& a, const RawRow& b) {
    return std::tie(a.hand, a.experiment, a.scene, a.method, a.run, a.rank) <
           std::tie(b.hand, b.experiment, b.scene, b.method, b.run, b.rank);
  });

  // A job that threw wrote one `error` row: it is no validated grasp. Tables I-III leave such rows
  // out (so they neither dilute a run-level mean nor count as a failed grasp) and say how many.
  int failed_jobs = 0;
  for (const RawRow& r : rows) failed_jobs += r.reason == "error";
  auto counted = [](const RawRow& r) { return r.reason != "error"; };
  std::vector<std::pair<std::string, std::string>> out;
  // Table I: the run is the unit (a GA run's 16 grasps succeed or fail together).
  {
    struct Cell1 {
      Count total;
      std::map<int, Count> per_run;
    };
    std::map<std::tuple<std::string, std::string, std::string>, Cell1> c;
    for (const RawRow& r : rows) {
      if (r.experiment != "table1" || !counted(r)) continue;
      Cell1& k = c[{r.hand, r.object, r.method}];
      ++k.total.validated;
      k.total.valid += r.valid;
      ++k.per_run[r.run].validated;
      k.per_run[r.run].valid += r.valid;
    }
    std::map<std::tuple<std::string, std::string, std::string>, Estimate> estimates;
    for (const auto& [key, k] : c) {
      std::vector<double> runs;
      for (const auto& [run, n] : k.per_run) runs.push_back(n.Percent());
      estimates[key] = Estimated(runs, k.total.validated, k.total.valid);
    }
    std::string t =
                    "# percent: valid of validated; runs, se, ci95: the run is the unit (between-run SE; a single run's is"
                    " binomial over its grasps); z_vs_random: (percent - random's) / the SE of the difference\n";
    t += "hand,object,method,validated,valid,percent,runs,se,ci95,z_vs_random\n";
    for (const auto& [key, k] : c) {
      const Estimate& e = estimates[key];
      const auto random = estimates.find({std::get<0>(key), std::get<1>(key), "random"});
      const double z = std::get<2>(key) != "random" && random != estimates.end() ? Z(e, random->second) : std::nan("");
      t += std::get<0>(key) + "," + std::get<1>(key) + "," + std::get<2>(key) + "," + std::to_string(k.total.validated) + "," +
           std::to_string(k.total.valid) + "," + FormatFixed(k.total.Percent(), 2) + "," + std::to_string(e.units) + "," +
           Cell(e.se, 2) + "," + Cell(e.ci95, 2) + "," + Cell(z, 2) + "\n";
    }
    out.emplace_back("table1_ga_vs_random.csv", t);
  }
  // Per scene and method of Tables II/III: counts and per-run percentages.
  struct SceneStats {
    Count total;
    std::map<int, Count> per_run;
    void Add(const RawRow& r) {
      ++total.validated, total.valid += r.valid;
      ++per_run[r.run].validated, per_run[r.run].valid += r.valid;
    }
  };
  std::map<std::tuple<std::string, std::string, std::string>, SceneStats> per_scene;  // (hand, method, scene)
  for (const RawRow& r : rows) {
    if (r.experiment != "table2" || !counted(r)) continue;
    per_scene[{r.hand, r.method, r.scene}].Add(r);
  }
  // Groups: scenes 1, 2, 3 alone (the run is the unit), 4X over their scenes (the scene is).
  struct GroupStats {
    int runs{0};
    Count total;
    std::vector<double> percents;              // per scene (4X) or per run (1–3)
    std::map<std::string, double> per_scene;   // 4X: scene → percent, for paired comparisons
    Estimate estimate;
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
      g.per_scene[scene] = s.total.Percent();
    }
  }
  for (auto& [key, g] : groups) g.estimate = Estimated(g.percents, g.total.validated, g.total.valid);
  // z of group a minus group b: paired over scenes for 4X, independent for scenes 1-3.
  auto z_between = [&](const GroupStats& a, const GroupStats& b) {
    return a.per_scene.empty() ? Z(a.estimate, b.estimate) : PairedZ(a.per_scene, b.per_scene);
  };
  {
    std::string t =
                    "# percent: mean over scenes of each scene's percent (4X), over runs (scenes 1-3); se and ci95 (Student t"
                    " half-width) over the same units; z_vs_table: GA minus the grasp tables, paired over scenes (4X)\n";
    t += "hand,scene,runs,validated,valid,percent,ci95,se,z_vs_table\n";
    for (const auto& [key, g] : groups) {
      if (std::get<1>(key) != "ga") continue;
      const auto table = groups.find({std::get<0>(key), "table", std::get<2>(key)});
      const double z = table != groups.end() ? z_between(g, table->second) : std::nan("");
      t += std::get<0>(key) + "," + std::get<2>(key) + "," + std::to_string(g.runs) + "," + std::to_string(g.total.validated) + "," +
           std::to_string(g.total.valid) + "," + FormatFixed(g.estimate.percent, 2) + "," + Cell(g.estimate.ci95, 2) + "," +
           Cell(g.estimate.se, 2) + "," + Cell(z, 2) + "\n";
    }
    out.emplace_back("table2_scenes.csv", t);
  }
  {
    std::string t =
                    "# percent: as in table2 (mean over scenes for 4X); se, ci95 over scenes (4X) or runs (a single run:"
                    " binomial over its grasps, none at 0 or 100 %); z_ga_lead: the GA's percent minus this method's in"
                    " SEs of the difference, paired over scenes (4X)\n";
    t += "hand,scene,method,validated,valid,percent,se,ci95,z_ga_lead\n";
    for (const auto& [key, g] : groups) {
      const auto ga = groups.find({std::get<0>(key), "ga", std::get<2>(key)});
      const double z = std::get<1>(key) != "ga" && ga != groups.end() ? z_between(ga->second, g) : std::nan("");
      t += std::get<0>(key) + "," + std::get<2>(key) + "," + std::get<1>(key) + "," + std::to_string(g.total.validated) + "," +
           std::to_string(g.total.valid) + "," + FormatFixed(g.estimate.percent, 2) + "," + Cell(g.estimate.se, 2) + "," +
           Cell(g.estimate.ci95, 2) + "," + Cell(z, 2) + "\n";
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
    std::string t = "# timing columns (seconds): means per scene (maps), per run (cost), per grasp (validation)\n";
    t += "hand,object,cylcm_s,concm_s,cost_s,total_s,validation_per_grasp_s\n";
    for (const auto& [key, v] : times) {
      double cyl = 0, con = 0, cost = 0;
      for (const auto& [scene, m] : v.maps) cyl += m.first, con += m.second;
      for (const auto& [job, c] : v.cost) cost += c;
      cyl /= v.maps.size(), con /= v.maps.size(), cost /= v.cost.size();
      t += key.first + "," + key.second + "," + FormatFixed(cyl, 4) + "," + FormatFixed(con, 4) + "," + FormatFixed(cost, 4) + "," + FormatFixed(cyl + con + cost, 4) + "," +
           FormatFixed(v.grasps ? v.validation / v.grasps : std::nan(""), 5) + "\n";
    }
    out.emplace_back("table4_runtimes.csv", t);
  }
  // The two-handed experiment (paper §VI-F): per scene, the run is the unit; and the clearance
  // maps' time (the paper's 22.5 s on these large objects).
  {
    std::map<std::pair<std::string, std::string>, SceneStats> scenes;  // (hand, scene)
    std::map<std::pair<std::string, std::string>, std::pair<double, int>> maps;
    for (const RawRow& r : rows) {
      if (r.experiment != "two_handed" || !counted(r)) continue;
      scenes[{r.hand, r.scene}].Add(r);
      if (r.rank == 1) maps[{r.hand, r.scene}].first += r.cylcm_s + r.concm_s, ++maps[{r.hand, r.scene}].second;
    }
    if (!scenes.empty()) {
      std::string t = "# percent: mean over runs of each run's percent valid; se, ci95 (Student t half-width): the run is the"
                      " unit; maps_s: the clearance maps' time (CylCM + ConCM) per run, mean\n";
      t += "hand,scene,runs,validated,valid,percent,se,ci95,maps_s\n";
      for (const auto& [key, s] : scenes) {
        std::vector<double> runs;
        for (const auto& [run, n] : s.per_run) runs.push_back(n.Percent());
        const Estimate e = Estimated(runs, s.total.validated, s.total.valid);
        const auto& [seconds, n] = maps[key];
        t += key.first + "," + key.second + "," + std::to_string(e.units) + "," + std::to_string(s.total.validated) + "," +
             std::to_string(s.total.valid) + "," + FormatFixed(e.percent, 2) + "," + Cell(e.se, 2) + "," + Cell(e.ci95, 2) + "," +
             FormatFixed(n ? seconds / n : std::nan(""), 3) + "\n";
      }
      out.emplace_back("two_handed.csv", t);
    }
  }
  // Fig. 9: percent valid per decile of the finite costs, and the infinite-cost bin.
  {
    std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, bool>>> seeds;
    for (const RawRow& r : rows)
      if (r.experiment == "fig9") seeds[{r.hand, r.object}].push_back({r.cost, r.valid});
    std::string t = "# deciles of the finite costs (bins 1-10, cost_min..cost_max), then the infinite-cost bin\n";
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
        t += key.first + "," + key.second + "," + std::to_string(b + 1) + "," + FormatFixed(finite[lo].first, 6) + "," + FormatFixed(finite[hi - 1].first, 6) +
             "," + std::to_string(hi - lo) + "," + FormatFixed(100.0 * valid / (hi - lo), 2) + "\n";
      }
      int valid = 0;
      for (const auto& s : infinite) valid += s.second;
      t += key.first + "," + key.second + ",inf,inf,inf," + std::to_string(infinite.size()) + "," +
           FormatFixed(infinite.empty() ? std::nan("") : 100.0 * valid / infinite.size(), 2) + "\n";
    }
    out.emplace_back("fig9_cost_vs_success.csv", t);
  }
  // Fig. 8: contacts of (up to) 1000 valid random-sampling grasps by their samples' safety, from
  // random sampling's first run in each Table I scene (the paper ran it once), best-ranked first.
  {
    std::map<std::pair<std::string, std::string>, std::tuple<int, int, int>> c;  // grasps, contacts, unsafe
    for (const RawRow& r : rows) {
      if (r.experiment != "table1" || r.method != "random" || r.run != 1 || !r.valid) continue;
      auto& [grasps, contacts, unsafe] = c[{r.hand, r.object}];
      if (grasps >= fig8_grasps) continue;
      ++grasps;
      contacts += r.contacts;
      unsafe += r.contacts_unsafe;
    }
    std::string t = "# contacts of valid random-sampling grasps (Table I scenes, random sampling's first run, best-ranked first, at most " + std::to_string(fig8_grasps) + ")\n";
    t += "hand,object,grasps,contacts,contacts_safe,contacts_unsafe,fraction_unsafe\n";
    for (const auto& [key, v] : c) {
      const auto& [grasps, contacts, unsafe] = v;
      t += key.first + "," + key.second + "," + std::to_string(grasps) + "," + std::to_string(contacts) + "," +
           std::to_string(contacts - unsafe) + "," + std::to_string(unsafe) + "," +
           FormatFixed(contacts ? static_cast<double>(unsafe) / contacts : std::nan(""), 4) + "\n";
    }
    out.emplace_back("fig8_contact_safety.csv", t);
  }
  // Plain CSVs, so that any reader (pandas.read_csv, a spreadsheet) takes them as they are: the
  // notes move to tables.md, the bench's context to bench.yaml beside them.
  std::string notes = "# The tables\n\nWritten by `graspsynth tables` from the raw rows of a bench (its shards merged, each job once).\n"
                      "The bench's context (tool, commit, protocol, split, every parameter) is `bench.yaml` beside them.\n\n"
                      "Jobs that failed (reason `error`, left out of Tables I-III): " + std::to_string(failed_jobs) + ".\n";
  for (auto& [name, text] : out) {
    std::string csv, said;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("# ", 0) == 0) {
        said += line.substr(2) + "\n";
      } else {
        csv += line + "\n";
      }
    }
    notes += "\n## " + name + "\n\n" + (said.empty() ? std::string("(no notes)\n") : said);
    text = csv;
  }
  out.emplace_back("tables.md", notes);
  out.emplace_back("bench.yaml", context);
  return out;
}

}  // namespace graspsynth
