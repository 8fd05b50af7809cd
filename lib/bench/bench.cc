#include "bench/bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/files.h"
#include "core/pose.h"
#include "run/run.h"
#include "scene/random_scene.h"

#include "git_hash.h"  // generated at build time: GRASPSYNTH_GIT_HASH
#ifndef GRASPSYNTH_BUILD_TYPE
#define GRASPSYNTH_BUILD_TYPE "unknown"
#endif
#ifndef GRASPSYNTH_DEPENDENCIES
#define GRASPSYNTH_DEPENDENCIES "unknown"
#endif
#ifndef GRASPSYNTH_VERSION
#define GRASPSYNTH_VERSION "unknown"
#endif

namespace graspsynth {
namespace {

constexpr char kHeader[] =
    "hand,experiment,scene,object,method,scene_seed,run,rows_in_run,rank,cost,valid,reason,epsilon,contacts,"
    "contacts_unsafe,cylcm_s,concm_s,cost_s,validation_s,error";

std::string Num(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return FormatDouble(x);
}

double ParseNum(const std::string& s) {
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  size_t used = 0;
  const double x = std::stod(s, &used);
  if (used != s.size()) throw std::invalid_argument(s);
  return x;
}

// Error messages go in one CSV field: no commas, quotes or newlines.
std::string Field(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '"' || c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

std::string RawHeader() { return kHeader; }

std::string FormatRawRow(const RawRow& r) {
  std::ostringstream out;
  out << r.hand << "," << r.experiment << "," << r.scene << "," << r.object << "," << r.method << "," << r.scene_seed << ","
      << r.run << "," << r.rows_in_run << "," << r.rank << "," << Num(r.cost) << "," << (r.valid ? 1 : 0) << "," << r.reason
      << "," << Num(r.epsilon) << "," << r.contacts << "," << r.contacts_unsafe << "," << Num(r.cylcm_s) << ","
      << Num(r.concm_s) << "," << Num(r.cost_s) << "," << Num(r.validation_s) << "," << Field(r.error);
  return out.str();
}

std::vector<RawRow> ReadRawRows(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::vector<RawRow> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != kHeader) throw std::runtime_error(file.string() + ":1: expected the raw-row header '" + std::string(kHeader) + "'");
      continue;
    }
    if (in.eof() && !line.empty()) break;  // a last line without its newline: cut off by a kill
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.push_back("");
    if (f.size() != 20) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": expected 20 fields, found " + std::to_string(f.size()));
    }
    try {
      RawRow r;
      r.hand = f[0], r.experiment = f[1], r.scene = f[2], r.object = f[3], r.method = f[4];
      r.scene_seed = std::stoull(f[5]);
      r.run = std::stoi(f[6]), r.rows_in_run = std::stoi(f[7]), r.rank = std::stoi(f[8]);
      r.cost = ParseNum(f[9]);
      r.valid = f[10] == "1";
      r.reason = f[11];
      r.epsilon = ParseNum(f[12]);
      r.contacts = std::stoi(f[13]), r.contacts_unsafe = std::stoi(f[14]);
      r.cylcm_s = ParseNum(f[15]), r.concm_s = ParseNum(f[16]), r.cost_s = ParseNum(f[17]), r.validation_s = ParseNum(f[18]);
      r.error = f[19];
      rows.push_back(std::move(r));
    } catch (const std::exception&) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": a field is not a number where one is expected");
    }
  }
  return rows;
}

namespace {

// One job of a unit.
struct Job {
  std::string method;
  int run{1};
};

// A scene of the bench and what runs in it.
struct Unit {
  std::string hand, experiment, scene, object;
  uint64_t scene_seed{0};       // generated scenes
  std::filesystem::path file;   // hand-made and Table I scenes
  std::vector<Job> jobs;
  std::string Id() const { return hand + "/" + experiment + "/" + scene; }
};

bool Has(const std::vector<std::string>& list, const std::string& x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

std::vector<Unit> PlanUnits(const BenchOptions& o) {
  std::vector<Unit> units;
  for (const std::string& hand : o.hands) {
    // Table I: one fixed generated scene per object (the committed scenes/4X-seed7.yaml).
    for (const std::string& object : o.objects) {
      Unit u{hand, "table1", "4" + object + "-seed7", object, 7, o.data_dir / "scenes" / ("4" + object + "-seed7.yaml"), {}};
      if (Has(o.methods, "ga"))
        for (int r = 1; r <= o.table1_runs; ++r) u.jobs.push_back({"ga", r});
      if (Has(o.methods, "random")) u.jobs.push_back({"random", 1});
      if (!u.jobs.empty()) units.push_back(u);
    }
    // Tables II and III: scenes 1–3 and the generated scenes.
    std::vector<Unit> scenes;
    if (o.handmade) {
      for (const char* name : {"1-dish-rack", "2-table-of-mugs", "3-shelf"}) {
        scenes.push_back({hand, "table2", std::string(name).substr(0, 1), "A", 0, o.data_dir / "scenes" / (std::string(name) + ".yaml"), {}});
      }
    }
    for (const std::string& object : o.objects) {
      for (int k = 0; k < o.scenes; ++k) {
        char id[32];
        std::snprintf(id, sizeof(id), "4%s-%03d", object.c_str(), k);
        scenes.push_back({hand, "table2", id, object, DerivedSceneSeed(o.seed, object, k), {}, {}});
      }
    }
    for (Unit& u : scenes) {
      if (Has(o.methods, "ga"))
        for (int r = 1; r <= o.runs; ++r) u.jobs.push_back({"ga", r});
      for (const char* m : {"table", "primitives"})
        if (Has(o.methods, m)) u.jobs.push_back({m, 1});
      if (!u.jobs.empty()) units.push_back(u);
    }
    // Fig. 9: seeds validated without the GA, in Table I's scenes.
    if (o.fig9_seeds > 0) {
      for (const std::string& object : o.objects) {
        units.push_back({hand, "fig9", "4" + object + "-seed7", object, 7, o.data_dir / "scenes" / ("4" + object + "-seed7.yaml"),
                         {{"seed", 1}}});
      }
    }
  }
  return units;
}

std::string JobKey(const std::string& hand, const std::string& experiment, const std::string& scene, const std::string& method,
                   int run) {
  return hand + "|" + experiment + "|" + scene + "|" + method + "|" + std::to_string(run);
}

std::string ContextYaml(const BenchOptions& o) {
  std::ostringstream out;
  out << "# graspsynth bench context: what produced the raw rows beside it (STYLE.md item 13)\n";
  out << "tool: graspsynth " << GRASPSYNTH_VERSION << "\n";
  out << "git: " << GRASPSYNTH_GIT_HASH << "\n";
  out << "build_type: " << GRASPSYNTH_BUILD_TYPE << "\n";
  out << "dependencies: " << GRASPSYNTH_DEPENDENCIES << "\n";
  out << "seed: " << o.seed << "\n" << "scenes: " << o.scenes << "\n" << "runs: " << o.runs << "\n";
  out << "table1_runs: " << o.table1_runs << "\n" << "fig9_seeds: " << o.fig9_seeds << "\n";
  auto list = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s + "]";
  };
  out << "hands: " << list(o.hands) << "\n" << "objects: " << list(o.objects) << "\n" << "methods: " << list(o.methods) << "\n";
  out << "handmade_scenes: " << (o.handmade ? "true" : "false") << "\n";
  out << "params:\n";
  for (const auto& [key, value] : FlattenParams(o.params)) out << "  " << key << ": " << value << "\n";
  return out.str();
}

// Loads (or generates, into out/scenes) the unit's scene with the unit's hand.
Scene LoadUnitScene(const BenchOptions& o, const Unit& u) {
  std::filesystem::path path = u.file;
  const std::filesystem::path hand = o.data_dir / "hands" / u.hand / (u.hand + ".yaml");
  if (path.empty()) {
    RandomSceneOptions r;
    r.object = u.object;
    r.seed = u.scene_seed;
    r.objects_dir = o.data_dir / "scenes" / "objects";
    r.scene_dir = std::filesystem::absolute(o.out / "scenes");
    r.hand = hand;
    path = o.out / "scenes" / (u.scene + ".yaml");
    std::filesystem::create_directories(path.parent_path());
    const std::string text = RandomSceneYaml(r);
    if (!std::filesystem::exists(path) || [&] {
          std::ifstream in(path, std::ios::binary);
          return std::string(std::istreambuf_iterator<char>(in), {}) != text;
        }()) {
      WriteFileAtomically(path, text);
    }
  }
  Diagnostics d;
  std::optional<Scene> scene = LoadScene(path, o.params, d);
  if (scene && u.hand != scene->hand->name()) {
    scene->hand = Hand::Load(hand, d);
    if (scene->hand) scene->preshape = DefaultPreshapeFor(LibraryObjectName(u.object));
  }
  if (!scene || !scene->hand || d.HasErrors()) throw std::runtime_error(path.string() + ": " + d.FormatAll());
  return std::move(*scene);
}

// The nearest object sample's point safety cost, for each contact of a valid grasp.
int UnsafeContacts(const SceneModels& m, const std::vector<GraspContact>& contacts) {
  int unsafe = 0;
  for (const GraspContact& c : contacts) {
    const int best = NearestSample(m.samples.combined, c.position);
    unsafe += best >= 0 && m.maps.unsafe[best] != 0;
  }
  return unsafe;
}

// The rows of one job.
std::vector<RawRow> RunJob(const BenchOptions& o, const Unit& u, const Job& job, const Scene& scene, const SceneModels& m) {
  RawRow base;
  base.hand = u.hand, base.experiment = u.experiment, base.scene = u.scene, base.object = u.object, base.method = job.method;
  base.scene_seed = u.scene_seed;
  base.run = job.run;
  base.cylcm_s = m.maps.cylinder_seconds, base.concm_s = m.maps.cone_seconds;
  // The run's seed: from the bench seed, the unit and the job only.
  const uint64_t seed = DerivedSceneSeed(o.seed, u.Id() + "/" + job.method, job.run);
  std::vector<RawRow> rows;
  if (job.method == "seed") {
    // Fig. 9: seeds from Eq. 1, snapped and validated, each with its cost.
    Rng rng(seed);
    const std::vector<Hpo> seeds = SceneSeeds(scene, m, o.fig9_seeds, rng);
    ContactQuery query(*m.world);
    std::vector<Eigen::Isometry3d> poses;
    std::vector<double> costs;
    const auto t = std::chrono::steady_clock::now();
    for (const Hpo& h : seeds) {
      const CostTerms terms = m.cost->Evaluate(h, query);
      costs.push_back(terms.cost);
      poses.push_back(Snap(*m.cost, {h, terms}).Pose());
    }
    base.cost_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    const std::vector<Validation> checked = ValidateAll(m, poses, {}, true, o.threads);
    for (size_t k = 0; k < checked.size(); ++k) {
      RawRow r = base;
      r.rank = static_cast<int>(k) + 1;
      r.cost = costs[k];
      r.valid = checked[k].valid, r.reason = checked[k].reason, r.epsilon = checked[k].epsilon;
      r.contacts = static_cast<int>(checked[k].contacts.size());
      r.contacts_unsafe = r.valid ? UnsafeContacts(m, checked[k].contacts) : 0;
      r.validation_s = checked[k].timings.total_s;
      rows.push_back(r);
    }
  } else {
    RunOptions run;
    if (!ParseMethod(job.method, &run.method)) throw std::runtime_error("unknown method " + job.method);
    run.seed = seed;
    run.threads = o.threads;
    run.table_cache = o.table_cache.empty() ? o.out / "tables-cache" : o.table_cache;
    const RunResult result = RunPlanner(scene, m, run);
    base.cost_s = result.timings.cost_s;
    for (int k = 0; k < result.to_validate; ++k) {
      RawRow r = base;
      r.rank = k + 1;
      if (k < static_cast<int>(result.grasps.size())) {
        const PlannedGrasp& g = result.grasps[k];
        r.cost = g.candidate.terms.cost;
        r.valid = g.validation.valid, r.reason = g.validation.reason, r.epsilon = g.validation.epsilon;
        r.contacts = static_cast<int>(g.validation.contacts.size());
        r.contacts_unsafe = r.valid ? UnsafeContacts(m, g.validation.contacts) : 0;
        r.validation_s = g.validation.timings.total_s;
      } else {
        r.cost = std::numeric_limits<double>::quiet_NaN();
        r.reason = "no_candidate";
      }
      rows.push_back(r);
    }
  }
  for (RawRow& r : rows) r.rows_in_run = static_cast<int>(rows.size());
  return rows;
}

}  // namespace

void RunBench(const BenchOptions& o, const std::function<void(const BenchProgress&)>& progress) {
  if (o.shards < 1 || o.shard < 1 || o.shard > o.shards) throw std::runtime_error("--shard K/N needs 1 <= K <= N");
  for (const std::string& hand : o.hands) {
    if (!std::filesystem::exists(o.data_dir / "hands" / hand / (hand + ".yaml"))) {
      throw std::runtime_error("unknown hand '" + hand + "' (no " + (o.data_dir / "hands" / hand / (hand + ".yaml")).string() + ")");
    }
  }
  std::filesystem::create_directories(o.out);
  const std::filesystem::path raw = o.out / ("raw-" + std::to_string(o.shard) + "-of-" + std::to_string(o.shards) + ".csv");
  const std::filesystem::path context = o.out / "bench.yaml";
  const std::string context_text = ContextYaml(o);

  // What is already done (resume): complete jobs only; the file is rewritten without the rest.
  std::set<std::string> done;
  if (std::filesystem::exists(raw)) {
    if (!o.resume) throw std::runtime_error(raw.string() + " exists: pass --resume to continue it, or choose another --out");
    std::ifstream in(context, std::ios::binary);
    if (std::string(std::istreambuf_iterator<char>(in), {}) != context_text) {
      throw std::runtime_error(context.string() + " differs from this bench's options: --resume continues the same bench only");
    }
    const std::vector<RawRow> rows = ReadRawRows(raw);
    std::map<std::string, int> count;
    for (const RawRow& r : rows) ++count[JobKey(r.hand, r.experiment, r.scene, r.method, r.run)];
    std::string kept = RawHeader() + "\n";
    for (const RawRow& r : rows) {
      const std::string key = JobKey(r.hand, r.experiment, r.scene, r.method, r.run);
      if (count[key] == r.rows_in_run) {
        done.insert(key);
        kept += FormatRawRow(r) + "\n";
      }
    }
    WriteFileAtomically(raw, kept);
  } else {
    WriteFileAtomically(context, context_text);
    WriteFileAtomically(raw, RawHeader() + "\n");
  }

  std::vector<Unit> units = PlanUnits(o);
  std::vector<Unit> mine;
  for (size_t i = 0; i < units.size(); ++i)
    if (static_cast<int>(i % o.shards) == o.shard - 1) mine.push_back(units[i]);
  BenchProgress p;
  p.units_total = static_cast<int>(mine.size());
  for (const Unit& u : mine) p.jobs_total += static_cast<int>(u.jobs.size());

  FILE* file = std::fopen(raw.c_str(), "ab");
  if (!file) throw std::runtime_error(raw.string() + ": cannot be appended to");
  auto append = [&](const std::vector<RawRow>& rows) {
    std::string text;
    for (const RawRow& r : rows) text += FormatRawRow(r) + "\n";
    std::fwrite(text.data(), 1, text.size(), file);
    std::fflush(file);
    ::fsync(::fileno(file));
  };
  for (const Unit& u : mine) {
    std::vector<const Job*> todo;
    for (const Job& j : u.jobs)
      if (!done.count(JobKey(u.hand, u.experiment, u.scene, j.method, j.run))) todo.push_back(&j);
    p.jobs_done += static_cast<int>(u.jobs.size() - todo.size());
    p.jobs_resumed += static_cast<int>(u.jobs.size() - todo.size());
    if (!todo.empty()) {
      // The one try/catch of the batch sits at the job boundary: a failed job becomes a row.
      std::optional<Scene> scene;
      std::unique_ptr<SceneModels> models;
      std::string unit_error;
      try {
        scene = LoadUnitScene(o, u);
        models = std::make_unique<SceneModels>(PrepareScene(*scene, o.threads));
      } catch (const std::exception& e) {
        unit_error = e.what();
      }
      for (const Job* j : todo) {
        std::vector<RawRow> rows;
        try {
          if (!unit_error.empty()) throw std::runtime_error(unit_error);
          rows = RunJob(o, u, *j, *scene, *models);
        } catch (const std::exception& e) {
          RawRow r;
          r.hand = u.hand, r.experiment = u.experiment, r.scene = u.scene, r.object = u.object, r.method = j->method;
          r.scene_seed = u.scene_seed, r.run = j->run, r.rows_in_run = 1, r.rank = 0;
          r.cost = std::numeric_limits<double>::quiet_NaN();
          r.reason = "error";
          r.error = e.what();
          rows = {r};
        }
        append(rows);
        ++p.jobs_done;
      }
    }
    ++p.units_done;
    p.unit = u.Id();
    if (progress) progress(p);
  }
  std::fclose(file);
}

}  // namespace graspsynth
