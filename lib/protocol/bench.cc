#include "protocol/bench.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "core/files.h"
#include "core/pose.h"
#include "io/bench_context.h"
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

bool Has(const std::vector<std::string>& list, const std::string& x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

// One job of a unit.
struct Job {
  std::string method;
  int run{1};
};

// A scene of the bench and what runs in it.
struct Unit {
  std::string hand, experiment, scene, object;
  uint64_t scene_seed{0};       // generated scenes
  std::filesystem::path file;   // hand-made and fixed Table I scenes
  std::vector<Job> jobs;
  std::string Id() const { return hand + "/" + experiment + "/" + scene; }
};

// Table I's (and Fig. 9's) scene of an object: the split's file, or a scene generated from the
// bench seed. A file named <id>-seed<N>.yaml is a generated scene kept as a file: its rows carry N.
Unit Table1Scene(const BenchOptions& o, const std::string& hand, const std::string& experiment, const std::string& object) {
  const ProtocolSplit* split = o.protocol.SplitOfSeed(o.seed);
  Unit u{hand, experiment, "", object, 0, {}, {}};
  if (split && split->table1_scene != "generated") {
    std::string file = split->table1_scene;
    if (const size_t at = file.find("{object}"); at != std::string::npos) file.replace(at, 8, object);
    u.file = o.data_dir / file;
    u.scene = u.file.stem().string();
    if (const size_t at = u.scene.rfind("-seed"); at != std::string::npos) {
      try {
        u.scene_seed = std::stoull(u.scene.substr(at + 5));
      } catch (const std::exception&) {
        u.scene_seed = 0;
      }
    }
  } else {
    u.scene = "4" + object + "-t1";
    u.scene_seed = DerivedSceneSeed(o.seed, "table1/" + object, 0);
  }
  return u;
}

std::vector<Unit> PlanUnits(const BenchOptions& o) {
  const Protocol& p = o.protocol;
  std::vector<Unit> units;
  for (const std::string& hand : p.hands) {
    // Table I: one scene per object, every method its runs.
    for (const std::string& object : p.objects) {
      Unit u = Table1Scene(o, hand, "table1", object);
      for (const auto& [method, runs] : p.table1_methods)
        for (int r = 1; r <= runs; ++r) u.jobs.push_back({method, r});
      if (!u.jobs.empty()) units.push_back(u);
    }
    // Tables II and III: scenes 1–3 and the generated scenes.
    std::vector<Unit> scenes;
    for (const ProtocolScene& s : p.handmade) scenes.push_back({hand, "table2", s.id, s.object, 0, o.data_dir / s.file, {}});
    for (const std::string& object : p.objects) {
      for (int k = 0; k < p.generated; ++k) {
        char id[32];
        std::snprintf(id, sizeof(id), "4%s-%03d", object.c_str(), k);
        scenes.push_back({hand, "table2", id, object, DerivedSceneSeed(o.seed, object, k), {}, {}});
      }
    }
    for (Unit& u : scenes) {
      for (const auto& [method, runs] : p.table2_methods)
        for (int r = 1; r <= runs; ++r) u.jobs.push_back({method, r});
      if (!u.jobs.empty()) units.push_back(u);
    }
    // Fig. 9: seeds validated without the GA, in Table I's scenes.
    if (p.fig9_seeds > 0) {
      for (const std::string& object : p.objects) {
        Unit u = Table1Scene(o, hand, "fig9", object);
        u.jobs = {{"seed", 1}};
        units.push_back(u);
      }
    }
  }
  // The two-handed experiment: its scenes with their own (pair) hand, each scene its own object.
  if (p.two_handed) {
    for (const ProtocolScene& s : p.two_handed->scenes) {
      Unit u{p.two_handed->hand, "two_handed", s.id, s.object, 0, o.data_dir / s.file, {}};
      for (const auto& [method, runs] : p.two_handed->methods)
        for (int r = 1; r <= runs; ++r) u.jobs.push_back({method, r});
      if (!u.jobs.empty()) units.push_back(u);
    }
  }
  return units;
}

}  // namespace

BuildIdentity ThisBuild() {
  return {std::string("graspsynth ") + GRASPSYNTH_VERSION, GRASPSYNTH_GIT_HASH, GRASPSYNTH_BUILD_TYPE, GRASPSYNTH_DEPENDENCIES};
}

namespace {

// The split of the bench's seed, as the context and every row record it.
std::string SplitName(const BenchOptions& o) {
  const ProtocolSplit* split = o.protocol.SplitOfSeed(o.seed);
  return split ? split->name : "none";
}

BenchContext ContextOf(const BenchOptions& o) {
  BenchContext c;
  const BuildIdentity build = ThisBuild();
  c.tool = build.tool;
  c.git = build.git;
  c.build_type = build.build_type;
  c.dependencies = build.dependencies;
  c.seed = o.seed;
  c.split = SplitName(o);
  c.protocol = o.protocol;
  c.params = FlattenParams(o.params);
  return c;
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
    if (!std::filesystem::exists(path) || ReadFile(path) != text) WriteFileAtomically(path, text);
  }
  Diagnostics d;
  std::optional<Scene> scene = LoadScene(path, o.params, d);
  if (scene && scene->hand && u.experiment == "two_handed" && u.hand != scene->hand->name()) {
    throw std::runtime_error(path.string() + ": its hand is '" + scene->hand->name() + "', the protocol's two_handed.hand '" +
                             u.hand + "'");
  }
  if (scene && u.hand != scene->hand->name()) {
    scene->hand = Hand::Load(hand, d);
    if (scene->hand) scene->preshape = DefaultPreshapeFor(LibraryObjectName(u.object));
  }
  if (!scene || !scene->hand || d.HasErrors()) throw std::runtime_error(path.string() + ": " + d.FormatAll());
  // The protocol's frozen preshape for this hand and object wins over the scene's own.
  if (const std::string frozen = o.protocol.PreshapeFor(u.hand, u.object); !frozen.empty()) {
    const Preshape* preshape = scene->hand->FindPreshape(frozen);
    if (!preshape) throw std::runtime_error(o.protocol_file + ": preshapes: hand " + u.hand + " has no preshape '" + frozen + "'");
    const Admissibility a = CheckAdmissible(*scene->hand, *preshape, scene->params);
    if (!a.admissible) {
      throw std::runtime_error(o.protocol_file + ": preshapes: " + u.hand + " preshape '" + frozen + "' is not admissible: " +
                               a.explanation);
    }
    scene->preshape = frozen;
  }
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

// The rows of one job: one RunMethod, one row per grasp it owed.
std::vector<RawRow> RunJob(const BenchOptions& o, const Unit& u, const Job& job, const Scene& scene, const SceneModels& m) {
  RawRow base;
  base.hand = u.hand, base.experiment = u.experiment, base.scene = u.scene, base.object = u.object, base.method = job.method;
  base.scene_seed = u.scene_seed;
  base.run = job.run;
  base.cylcm_s = m.maps.cylinder_seconds, base.concm_s = m.maps.cone_seconds;
  base.split = SplitName(o);
  RunOptions run;
  run.method = job.method;
  // The run's seed: from the bench seed, the unit and the job only.
  run.seed = DerivedSceneSeed(o.seed, u.Id() + "/" + job.method, job.run);
  run.threads = o.threads;
  run.validate = job.method == "seed" ? o.protocol.fig9_seeds : -1;
  run.table_cache = o.table_cache.empty() ? o.out / "tables-cache" : o.table_cache;
  const RunResult result = RunMethod(scene, m, run);
  base.cost_s = result.timings.cost_s;
  std::vector<RawRow> rows;
  for (int k = 0; k < result.proposal.to_validate; ++k) {
    RawRow r = base;
    r.rank = k + 1;
    if (k < static_cast<int>(result.proposal.grasps.size())) {
      if (!result.validated) throw std::runtime_error("method " + job.method + " validated nothing (a bench job must validate)");
      const Validation& v = result.validations[k];
      r.cost = result.proposal.grasps[k].candidate.terms.cost;
      r.valid = v.valid, r.reason = v.reason, r.epsilon = v.epsilon;
      r.contacts = static_cast<int>(v.contacts.size());
      r.contacts_unsafe = r.valid ? UnsafeContacts(m, v.contacts) : 0;
      r.validation_s = v.timings.total_s;
      // The diagnostics (SPEC §10): what the cost said, what snap and refinement did, why it failed.
      const CostTerms& terms = result.proposal.grasps[k].candidate.terms;
      r.F = terms.fit, r.S = terms.safety, r.X = terms.approach;
      r.fit_set = std::isfinite(terms.fit) ? (terms.distal_set ? "distal" : "all") : "";
      const GraspDiagnostics& d = result.diagnostics[k];
      r.hull_share = d.hull_share, r.snap_mm = d.snap_mm, r.snap_deg = d.snap_deg;
      r.backoff_mm = 1e3 * v.backoff;
      r.reason_detail = v.reason_detail;
      if (!v.obstacle_touches.empty()) {
        r.touch_link = scene.hand->model().links()[v.obstacle_touches[0].link].name;
        r.touch_body = result.facts.body_names[v.obstacle_touches[0].body];
      }
      const Eigen::Quaterniond q = CanonicalQuat(v.X_WH);
      const Eigen::Vector3d& p = v.X_WH.translation();
      r.pose = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
      r.joints.assign(v.q.data(), v.q.data() + v.q.size());
      if (v.valid)
        for (const Eigen::VectorXd& q : v.path) r.path.emplace_back(q.data(), q.data() + q.size());
    } else {
      r.cost = std::numeric_limits<double>::quiet_NaN();
      r.reason = "no_candidate";
    }
    rows.push_back(r);
  }
  for (RawRow& r : rows) r.rows_in_run = static_cast<int>(rows.size());
  return rows;
}

}  // namespace

Protocol ApplyOverrides(Protocol p, const ProtocolOverrides& v) {
  auto set_runs = [](MethodRuns* runs, const std::string& method, int count) {
    for (auto& [name, n] : *runs)
      if (name == method) n = count;
  };
  if (v.scenes) p.generated = *v.scenes;
  if (v.runs) set_runs(&p.table2_methods, "ga", *v.runs);
  if (v.runs && p.two_handed) set_runs(&p.two_handed->methods, "two_handed", *v.runs);
  if (v.table1_runs) set_runs(&p.table1_methods, "ga", *v.table1_runs);
  if (v.random_runs) set_runs(&p.table1_methods, "random", *v.random_runs);
  if (v.fig9_seeds) p.fig9_seeds = *v.fig9_seeds;
  if (v.hands) p.hands = *v.hands;
  if (v.objects) p.objects = *v.objects;
  if (v.methods) {
    auto keep = [&](MethodRuns* runs) {
      runs->erase(std::remove_if(runs->begin(), runs->end(), [&](const auto& m) { return !Has(*v.methods, m.first); }), runs->end());
    };
    keep(&p.table1_methods);
    keep(&p.table2_methods);
    if (p.two_handed) keep(&p.two_handed->methods);
  }
  if (v.no_handmade) p.handmade.clear();
  return p;
}

std::filesystem::path DefaultProtocolFile(const std::filesystem::path& data_dir) { return data_dir / "configs" / "protocol.yaml"; }

double WorkLeftSeconds(const std::map<std::string, WorkKind>& kinds, int units_left, int units_prepared, double prepare_s) {
  int timed = 0;
  double seconds = 0;
  for (const auto& [name, k] : kinds) timed += k.timed, seconds += k.seconds;
  if (timed == 0) return -1;
  double left = units_prepared > 0 ? units_left * prepare_s / units_prepared : 0;
  for (const auto& [name, k] : kinds) left += k.left * (k.timed > 0 ? k.seconds / k.timed : seconds / timed);
  return left;
}

void RunBench(const BenchOptions& o, const std::function<void(const BenchProgress&)>& progress) {
  if (o.shards < 1 || o.shard < 1 || o.shard > o.shards) throw std::runtime_error("--shard K/N needs 1 <= K <= N");
  for (const std::string& hand : o.protocol.hands) {
    if (!std::filesystem::exists(o.data_dir / "hands" / hand / (hand + ".yaml"))) {
      throw std::runtime_error("unknown hand '" + hand + "' (no " + (o.data_dir / "hands" / hand / (hand + ".yaml")).string() + ")");
    }
  }
  if (std::error_code ec; !std::filesystem::create_directories(o.out, ec) && ec) {
    throw WriteError("cannot make the bench folder '" + o.out.string() + "' (" + ec.message() + ")");
  }
  const std::filesystem::path raw = o.out / ("raw-" + std::to_string(o.shard) + "-of-" + std::to_string(o.shards) + ".csv");
  const std::filesystem::path context = o.out / "bench.yaml";
  const std::string context_text = WriteBenchContext(ContextOf(o));

  // What is already done (resume): complete jobs only; the file is rewritten without the rest.
  std::set<std::string> done;
  if (std::filesystem::exists(raw)) {
    if (!o.resume) throw std::runtime_error(raw.string() + " exists: pass --resume to continue it, or choose another --out");
    if (!std::filesystem::exists(context) || ReadFile(context) != context_text) {
      throw std::runtime_error(context.string() + " differs from this bench's options: --resume continues the same bench only");
    }
    int version = 0;
    std::vector<RawRow> read = ReadRawRows(raw, &version);
    if (version != kRawRowsVersion) {
      throw std::runtime_error(raw.string() + " holds raw rows of version " + std::to_string(version) + ", this build writes version " +
                               std::to_string(kRawRowsVersion) + ": --resume continues the same bench only (choose another --out)");
    }
    const std::vector<RawRow> kept = CompleteJobs(std::move(read), &done);
    std::string text = RawHeader() + "\n";
    for (const RawRow& r : kept) text += FormatRawRow(r) + "\n";
    WriteFileAtomically(raw, text);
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

  // The work left, by kind: a random-sampling run validates 1008 grasps, a GA run 16, so a count
  // of runs says little about the time left; the times measured so far per kind do.
  std::map<std::string, WorkKind> kinds;
  int units_to_prepare = 0, units_prepared = 0;
  double prepare_s = 0;
  auto kind_of = [](const Unit& u, const Job& j) { return u.experiment + "/" + j.method; };
  for (const Unit& u : mine) {
    bool any = false;
    for (const Job& j : u.jobs) {
      if (done.count(JobKey(u.hand, u.experiment, u.scene, j.method, j.run))) continue;
      ++kinds[kind_of(u, j)].left;
      any = true;
    }
    units_to_prepare += any;
  }

  const std::unique_ptr<FILE, int (*)(FILE*)> owned(std::fopen(raw.c_str(), "ab"), &std::fclose);
  FILE* file = owned.get();
  if (!file) throw WriteError(raw.string() + ": cannot be appended to (" + std::strerror(errno) + ")");
  // A job's rows are appended whole or not at all: a write that fails (a full disk) is cut back
  // to the rows before it, so the file holds complete jobs only and --resume redoes the rest.
  auto append = [&](const std::vector<RawRow>& rows) {
    std::string text;
    for (const RawRow& r : rows) text += FormatRawRow(r) + "\n";
    const off_t before = ::lseek(::fileno(file), 0, SEEK_END);
    errno = 0;
    const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size() && std::fflush(file) == 0 &&
                         ::fsync(::fileno(file)) == 0;
    if (!written) {
      const int error = errno ? errno : EIO;
      std::clearerr(file);
      if (before >= 0 && ::ftruncate(::fileno(file), before) != 0) {
        throw WriteError("cannot append rows to " + raw.string() + " (" + std::strerror(error) +
                         "), nor cut the partial rows back off: --resume will redo the job");
      }
      throw WriteError("cannot append rows to " + raw.string() + " (" + std::strerror(error) +
                       "); the rows before are kept, --resume continues from them");
    }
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
      const auto prepare_start = std::chrono::steady_clock::now();
      try {
        scene = LoadUnitScene(o, u);
        models = std::make_unique<SceneModels>(PrepareScene(*scene, o.threads));
      } catch (const std::exception& e) {
        unit_error = e.what();
      }
      prepare_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - prepare_start).count();
      ++units_prepared;
      for (const Job* j : todo) {
        std::vector<RawRow> rows;
        const auto job_start = std::chrono::steady_clock::now();
        try {
          if (!unit_error.empty()) throw std::runtime_error(unit_error);
          rows = RunJob(o, u, *j, *scene, *models);
        } catch (const WriteError&) {
          throw;  // a full disk is no result of the job: the bench stops, --resume redoes the job
        } catch (const std::exception& e) {
          RawRow r;
          r.hand = u.hand, r.experiment = u.experiment, r.scene = u.scene, r.object = u.object, r.method = j->method;
          r.scene_seed = u.scene_seed, r.run = j->run, r.rows_in_run = 1, r.rank = 0;
          r.cost = std::numeric_limits<double>::quiet_NaN();
          r.reason = "error";
          r.error = e.what();
          r.split = SplitName(o);
          rows = {r};
        }
        append(rows);
        ++p.jobs_done;
        WorkKind& k = kinds[kind_of(u, *j)];
        --k.left, ++k.timed;
        k.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - job_start).count();
      }
    }
    p.eta_s = WorkLeftSeconds(kinds, units_to_prepare - units_prepared, units_prepared, prepare_s);
    ++p.units_done;
    p.unit = u.Id();
    if (progress) progress(p);
  }
}

}  // namespace graspsynth
