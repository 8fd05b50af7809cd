// Planner benchmarks (issue: planner): clearance maps, one cost evaluation, one GA run (with snap
// of the top 16) and one random-sampling run, on the bundled scene and on random scenes of
// objects B and D. Run by scripts/bench.sh; report medians of the repetitions.
#include <benchmark/benchmark.h>

#include <fstream>
#include <map>
#include <memory>

#include "run/run.h"
#include "scene/random_scene.h"

namespace graspsynth {
namespace {

// Everything a scene needs, prepared once.
struct Prepared {
  Scene scene;
  std::unique_ptr<World> world;
  ObjectSamples samples;
  ClearanceMaps maps;
  std::unique_ptr<CostModel> model;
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
  Prepared& p = *slot;
  p.world = MakeWorld(p.scene);
  p.samples = SampleSceneObject(p.scene);
  const HandSidecar& sc = p.scene.hand->sidecar();
  p.maps = ComputeClearanceMaps(*p.world, p.samples.combined, sc.cylinder.radius, sc.cylinder.length, sc.l_max,
                                p.scene.params.clearance);
  const Eigen::VectorXd q = p.scene.hand->Configuration(*p.scene.hand->FindPreshape(p.scene.preshape));
  p.model = std::make_unique<CostModel>(p.samples.combined, p.maps.unsafe, SampleHandSurface(*p.scene.hand, q, p.scene.params.sampling),
                                        sc.cylinder, p.scene.params.cost);
  return p;
}

const char* const kNames[] = {"bundled_4B_seed7", "random_B_seed21", "random_D_seed22"};

void BM_CylCM(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  const HandSidecar& sc = p.scene.hand->sidecar();
  const auto bundle = CylinderBundle(sc.cylinder.radius, p.scene.params.clearance);
  long long rays = 0;
  for (auto _ : state) {
    int cast = 0;
    for (const DirectedPoint& s : p.samples.combined) {
      benchmark::DoNotOptimize(CylinderClearance(*p.world, s, sc.l_max + sc.cylinder.length, bundle,
                                                 p.scene.params.clearance, &cast));
    }
    rays += cast;
  }
  state.SetLabel(kNames[state.range(0)]);
  state.counters["samples"] = static_cast<double>(p.samples.combined.size());
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
  state.counters["rays_per_sample"] = static_cast<double>(rays) / state.iterations() / p.samples.combined.size();
}

void BM_ConCM(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  const auto bundle = ConeBundle(p.scene.params.clearance);
  const double cap = p.scene.hand->sidecar().l_max;
  long long rays = 0;
  for (auto _ : state) {
    int cast = 0;
    for (const DirectedPoint& s : p.samples.combined) {
      benchmark::DoNotOptimize(ConeClearance(*p.world, s, cap, bundle, p.scene.params.clearance, &cast));
    }
    rays += cast;
  }
  state.SetLabel(kNames[state.range(0)]);
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}

void BM_CostEvaluation(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  const HandSidecar& sc = p.scene.hand->sidecar();
  Rng rng(1);
  const std::vector<Hpo> seeds = DrawSeeds(p.samples.combined, p.maps.cylinder, sc.cylinder.length, sc.l_max, 1000, rng);
  ContactQuery query(*p.world);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.model->Evaluate(seeds[i++ % seeds.size()], query));
  }
  state.SetLabel(kNames[state.range(0)]);
  state.counters["hand_samples"] = static_cast<double>(p.model->hand_samples().points.size());
}

void BM_FitOnly(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  const HandSidecar& sc = p.scene.hand->sidecar();
  Rng rng(1);
  const std::vector<Hpo> seeds = DrawSeeds(p.samples.combined, p.maps.cylinder, sc.cylinder.length, sc.l_max, 1000, rng);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(p.model->Fit(seeds[i++ % seeds.size()]));
  state.SetLabel(kNames[state.range(0)]);
}

void BM_GaRun(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  const HandSidecar& sc = p.scene.hand->sidecar();
  ContactQuery query(*p.world);
  long long evaluations = 0;
  uint64_t seed = 0;
  for (auto _ : state) {
    Rng master(++seed);
    Rng seeds_rng = master.Child(1), search_rng = master.Child(2);
    const auto seeds = DrawSeeds(p.samples.combined, p.maps.cylinder, sc.cylinder.length, sc.l_max, 160, seeds_rng);
    const GaResult ga = RunGa(*p.model, seeds, p.scene.params.ga, search_rng, query);
    for (int k = 0; k < 16 && k < static_cast<int>(ga.population.size()); ++k) benchmark::DoNotOptimize(Snap(*p.model, ga.population[k]));
    evaluations += ga.evaluations;
  }
  state.SetLabel(kNames[state.range(0)]);
  state.counters["evaluations_per_run"] = static_cast<double>(evaluations) / state.iterations();
}

void BM_RandomSampling(benchmark::State& state) {
  const Prepared& p = Get(static_cast<int>(state.range(0)));
  const HandSidecar& sc = p.scene.hand->sidecar();
  ContactQuery query(*p.world);
  uint64_t seed = 0;
  for (auto _ : state) {
    Rng rng(++seed);
    const auto seeds = DrawSeeds(p.samples.combined, p.maps.cylinder, sc.cylinder.length, sc.l_max, 10080, rng);
    benchmark::DoNotOptimize(RankSeeds(*p.model, seeds, query));
  }
  state.SetLabel(kNames[state.range(0)]);
}

BENCHMARK(BM_CylCM)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ConCM)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CostEvaluation)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FitOnly)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GaRun)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RandomSampling)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspsynth

BENCHMARK_MAIN();
