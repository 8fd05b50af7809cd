#include "run/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace graspsynth {

bool ParseMethod(const std::string& text, Method* method) {
  if (text == "ga") *method = Method::kGa;
  else if (text == "random") *method = Method::kRandom;
  else return false;
  return true;
}

std::string MethodName(Method method) { return method == Method::kGa ? "ga" : "random"; }

SceneModels PrepareScene(const Scene& scene, int threads) {
  const auto start = std::chrono::steady_clock::now();
  const Params& params = scene.params;
  const Hand& hand = *scene.hand;
  const HandSidecar& sc = hand.sidecar();
  const Preshape* preshape = hand.FindPreshape(scene.preshape);
  if (preshape == nullptr) throw std::invalid_argument("PrepareScene: the scene's preshape '" + scene.preshape + "' is not the hand's");
  SceneModels m;
  m.world = MakeWorld(scene);
  m.samples = SampleSceneObject(scene);
  m.preshape_q = hand.Configuration(*preshape);
  HandSamples hand_samples = SampleHandSurface(hand, m.preshape_q, params.sampling);
  m.sampling_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.maps = ComputeClearanceMaps(*m.world, m.samples.combined, sc.cylinder.radius, sc.cylinder.length, sc.l_max,
                                params.clearance, threads);
  m.cost = std::make_unique<CostModel>(m.samples.combined, m.maps.unsafe, std::move(hand_samples), sc.cylinder, params.cost);
  return m;
}

std::vector<Hpo> SceneSeeds(const Scene& scene, const SceneModels& models, int count, Rng& rng) {
  const HandSidecar& sc = scene.hand->sidecar();
  return DrawSeeds(models.samples.combined, models.maps.cylinder, sc.cylinder.length, sc.l_max, count, rng);
}

RunResult RunPlanner(const Scene& scene, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); };
  const auto start = Clock::now();
  RunResult result;
  const Params& params = scene.params;
  const HandSidecar& sc = scene.hand->sidecar();

  // The models, once per scene.
  const SceneModels models = PrepareScene(scene, options.threads);
  const ObjectSamples& samples = models.samples;
  const ClearanceMaps& maps = models.maps;
  const CostModel& model = *models.cost;
  result.preshape_q = models.preshape_q;
  result.object_samples = static_cast<int>(samples.combined.size());
  result.hand_samples = static_cast<int>(model.hand_samples().points.size());
  for (const DirectedPoint& s : samples.surface) result.object_centroid += s.p;
  result.object_centroid /= std::max<size_t>(1, samples.surface.size());
  for (const Eigen::Vector3d& v : scene.object.geometry->surface.vertices) {
    result.object_max_radius = std::max(result.object_max_radius, (scene.object.X_WB * v - result.object_centroid).norm());
  }
  result.timings.sampling_s = models.sampling_seconds;
  result.timings.cylcm_s = maps.cylinder_seconds;
  result.timings.concm_s = maps.cone_seconds;
  result.rays = maps.rays;
  for (double c : maps.cylinder) result.eligible_samples += c > sc.cylinder.length;

  // Seeds and the search.
  auto t = Clock::now();
  ContactQuery query(*models.world);
  Rng master(options.seed);
  Rng seed_rng = master.Child(1);
  Rng search_rng = master.Child(2);
  std::vector<Candidate> ranked;
  const int population = params.ga.population;
  if (options.method == Method::kGa) {
    const std::vector<Hpo> seeds = SceneSeeds(scene, models, population, seed_rng);
    result.seeds = static_cast<int>(seeds.size());
    GaResult ga = RunGa(model, seeds, params.ga, search_rng, query);
    result.generations = ga.generations;
    result.hit_generation_cap = ga.hit_cap;
    result.evaluations = ga.evaluations;
    ranked = std::move(ga.population);
    result.to_validate = static_cast<int>(std::round(params.ga.validate_fraction * population));
  } else {
    const int count = params.random.seed_multiplier * population;
    const std::vector<Hpo> seeds = SceneSeeds(scene, models, count, seed_rng);
    result.seeds = static_cast<int>(seeds.size());
    ranked = RankSeeds(model, seeds, query);
    result.evaluations = static_cast<long long>(seeds.size());
    result.to_validate = static_cast<int>(std::round(params.random.validate_fraction * count));
  }
  result.timings.cost_s = seconds(t);

  std::vector<double> finite;
  for (const Candidate& c : ranked)
    if (std::isfinite(c.terms.cost)) finite.push_back(c.terms.cost);
  if (!finite.empty()) {
    result.best_cost = finite.front();
    result.median_cost = finite[finite.size() / 2];
  } else {
    result.best_cost = result.median_cost = std::numeric_limits<double>::infinity();
  }

  // Snap the candidates to validate (finite cost only; the missing ones are no_candidate).
  t = Clock::now();
  for (const Candidate& c : ranked) {
    if (static_cast<int>(result.grasps.size()) >= result.to_validate || !std::isfinite(c.terms.cost)) break;
    result.grasps.push_back({static_cast<int>(result.grasps.size()) + 1, c, Snap(model, c)});
  }
  result.timings.snap_s = seconds(t);
  result.timings.total_s = seconds(start);
  return result;
}

}  // namespace graspsynth
