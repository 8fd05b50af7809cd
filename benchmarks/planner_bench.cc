// Planner and validation benchmarks: clearance maps, one cost evaluation, one GA run (with snap
// of the top 16), one random-sampling run and the validation of one grasp (GLPK and Ipopt), on
// the bundled scene and on random scenes of objects B and D. Run by scripts/bench.sh; report
// medians of the repetitions.
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>

#include "run/run.h"
#include "scene/random_scene.h"

namespace graspsynth {
namespace {

// A scene and its models, prepared once.
struct Prepared {
  Scene scene;
  SceneModels m;
};

std::filesystem::path Source() { return GRASPSYNTH_SOURCE_DIR; }

std::filesystem::path GeneratedScene(const std::string& object, uint64_t seed) {
  RandomSceneOptions o;
  o.object = object;
  o.seed = seed;
  o.objects_dir = Source() / "scenes/objects";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "graspsynth_bench";
  std::filesystem::create_directories(dir);
  o.scene_dir = dir;
  o.hand = Source() / "hands/barrett/barrett.yaml";
  const std::filesystem::path path = dir / ("4" + object + "-seed" + std::to_string(seed) + ".yaml");
  std::ofstream(path) << RandomSceneYaml(o);
  return path;
}

const Prepared& Get(int which) {
  static std::map<int, std::unique_ptr<Prepared>> cache;
  auto& slot = cache[which];
  if (slot) return *slot;
  const std::filesystem::path path = which == 0 ? Source() / "scenes/4B-seed7.yaml"
                                                : GeneratedScene(which == 1 ? "B" : "D", which == 1 ? 21 : 22);
  Diagnostics d;
  auto scene = LoadScene(path, Params{}, d);
  if (!scene) throw std::runtime_error("cannot load " + path.string());
  slot = std::make_unique<Prepared>();
  slot->scene = std::move(*scene);
  slot->m = PrepareScene(slot->scene, 1);
  return *slot;
}

const char* const kNames[] = {"bundled_4B_seed7", "random_B_seed21", "random_D_seed22"};

void BM_CylCM(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  const HandSidecar& sc = p.scene.hand->sidecar();
  const auto bundle = CylinderBundle(sc.cylinder.radius, p.scene.params.clearance);
  long long rays = 0;
  for (auto _ : state) {
    int cast = 0;
    for (const DirectedPoint& s : p.m.samples.combined) {
      benchmark::DoNotOptimize(CylinderClearance(*p.m.world, s, sc.l_max + sc.cylinder.length, bundle,
                                                 p.scene.params.clearance, &cast));
    }
    rays += cast;
  }
  state.SetLabel(kNames[state.range(0)]);
  state.counters["samples"] = static_cast<double>(p.m.samples.combined.size());
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
  state.counters["rays_per_sample"] = static_cast<double>(rays) / state.iterations() / p.m.samples.combined.size();
}

void BM_ConCM(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  const auto bundle = ConeBundle(p.scene.params.clearance);
  const double cap = p.scene.hand->sidecar().l_max;
  long long rays = 0;
  for (auto _ : state) {
    int cast = 0;
    for (const DirectedPoint& s : p.m.samples.combined) {
      benchmark::DoNotOptimize(ConeClearance(*p.m.world, s, cap, bundle, p.scene.params.clearance, &cast));
    }
    rays += cast;
  }
  state.SetLabel(kNames[state.range(0)]);
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}

void BM_CostEvaluation(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  Rng rng(1);
  const std::vector<Hpo> seeds = SceneSeeds(p.scene, p.m, 1000, rng);
  ContactQuery query(*p.m.world);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.m.cost->Evaluate(seeds[i++ % seeds.size()], query));
  }
  state.SetLabel(kNames[state.range(0)]);
  state.counters["hand_samples"] = static_cast<double>(p.m.cost->hand_samples().points.size());
}

void BM_FitOnly(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  Rng rng(1);
  const std::vector<Hpo> seeds = SceneSeeds(p.scene, p.m, 1000, rng);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(p.m.cost->Fit(seeds[i++ % seeds.size()]));
  state.SetLabel(kNames[state.range(0)]);
}

void BM_GaRun(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  ContactQuery query(*p.m.world);
  long long evaluations = 0;
  uint64_t seed = 0;
  for (auto _ : state) {
    Rng master(++seed);
    Rng seeds_rng = master.Child(1), search_rng = master.Child(2);
    const auto seeds = SceneSeeds(p.scene, p.m, 160, seeds_rng);
    const GaResult ga = RunGa(*p.m.cost, seeds, p.scene.params.ga, search_rng, query);
    for (int k = 0; k < 16 && k < static_cast<int>(ga.population.size()); ++k) benchmark::DoNotOptimize(Snap(*p.m.cost, ga.population[k]));
    evaluations += ga.evaluations;
  }
  state.SetLabel(kNames[state.range(0)]);
  state.counters["evaluations_per_run"] = static_cast<double>(evaluations) / state.iterations();
}

void BM_RandomSampling(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  ContactQuery query(*p.m.world);
  uint64_t seed = 0;
  for (auto _ : state) {
    Rng rng(++seed);
    const auto seeds = SceneSeeds(p.scene, p.m, 10080, rng);
    benchmark::DoNotOptimize(RankSeeds(*p.m.cost, seeds, query));
  }
  state.SetLabel(kNames[state.range(0)]);
}

// Validation of one grasp (refinement, controller, contacts, LP, ε) over the 64 best-ranked
// snapped random-sampling candidates of the scene, cycling; range(1): 0 GLPK, 1 Ipopt.
void BM_ValidateGrasp(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  ContactQuery query(*p.m.world);
  Rng rng(99);
  const auto ranked = RankSeeds(*p.m.cost, SceneSeeds(p.scene, p.m, 10080, rng), query);
  std::vector<Eigen::Isometry3d> poses;
  for (const Candidate& c : ranked) {
    if (poses.size() >= 64 || !std::isfinite(c.terms.cost)) break;
    poses.push_back(Snap(*p.m.cost, c).Pose());
  }
  Params params = p.scene.params;
  params.force_closure.solver = state.range(1) == 0 ? "glpk" : "ipopt";
  const Validator validator(*p.scene.hand, *p.m.world, params, p.m.object_centroid, p.m.object_max_radius);
  size_t k = 0;
  double refine = 0, controller = 0, contacts = 0, lp = 0, hull = 0;
  int valid = 0;
  for (auto _ : state) {
    const Validation v = validator.Validate(poses[k++ % poses.size()], p.m.preshape_q, true, query);
    refine += v.timings.refine_s;
    controller += v.timings.controller_s;
    contacts += v.timings.contacts_s;
    lp += v.timings.lp_s;
    hull += v.timings.hull_s;
    valid += v.valid;
  }
  state.SetLabel(std::string(kNames[state.range(0)]) + (state.range(1) == 0 ? " glpk" : " ipopt"));
  const double n = static_cast<double>(state.iterations());
  state.counters["refine_ms"] = 1e3 * refine / n;
  state.counters["controller_ms"] = 1e3 * controller / n;
  state.counters["contacts_ms"] = 1e3 * contacts / n;
  state.counters["lp_ms"] = 1e3 * lp / n;
  state.counters["hull_ms"] = 1e3 * hull / n;
  state.counters["valid_fraction"] = valid / n;
}

// A whole `graspsynth run` in the process, as a user waits for it: the scene loaded from its
// file, its models built (samples, clearance maps, cost model), the GA and the validation of its
// 16 grasps; one thread, GLPK (range 0 as above). Process start and the grasp file are not in it.
void BM_WholeRun(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const std::filesystem::path path = which == 0 ? Source() / "scenes/4B-seed7.yaml"
                                                : GeneratedScene(which == 1 ? "B" : "D", which == 1 ? 21 : 22);
  int valid = 0;
  for (auto _ : state) {
    Diagnostics d;
    Params params;
    params.force_closure.solver = "glpk";
    auto scene = LoadScene(path, params, d);
    if (!scene) throw std::runtime_error("cannot load " + path.string());
    RunOptions options;
    options.threads = 1;
    const RunResult r = RunMethod(*scene, options);
    for (const Validation& v : r.validations) valid += v.valid;
  }
  state.SetLabel(kNames[which]);
  state.counters["valid_per_run"] = static_cast<double>(valid) / state.iterations();
}

BENCHMARK(BM_CylCM)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ConCM)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CostEvaluation)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FitOnly)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GaRun)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RandomSampling)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValidateGrasp)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WholeRun)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace graspsynth

BENCHMARK_MAIN();
