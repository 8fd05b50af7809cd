#include "methods/scene_models.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>

#include "core/parallel.h"

namespace graspsynth {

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
  // A pair's X tests both wrist cylinders, spread to the preshape's width, and its F has no
  // fingertip-only fit (paper §VI): the hands' palms are what meets a large object.
  CostParams cost = params.cost;
  if (hand.is_pair()) cost.fit_set = "all";
  m.cost = std::make_unique<CostModel>(m.samples.combined, m.maps.unsafe, std::move(hand_samples),
                                       hand.WristCylinders(m.preshape_q), cost, m.samples.surface.size());
  if (cost.penetration_weight > 0) {
    m.cost->SetPenetrationProbes(SampleHandSurface(hand, m.preshape_q, params.sampling, HandSide::kWhole).points);
  }
  for (const DirectedPoint& s : m.samples.surface) m.object_centroid += s.p;
  m.object_centroid /= static_cast<double>(std::max<size_t>(1, m.samples.surface.size()));
  for (const Eigen::Vector3d& v : scene.object.geometry->surface.vertices) {
    m.object_max_radius = std::max(m.object_max_radius, (scene.object.X_WB * v - m.object_centroid).norm());
  }
  m.validator = std::make_unique<Validator>(hand, *m.world, params, m.object_centroid, m.object_max_radius);
  return m;
}

std::vector<Hpo> SceneSeeds(const Scene& scene, const SceneModels& models, int count, Rng& rng) {
  const HandSidecar& sc = scene.hand->sidecar();
  return DrawSeeds(models.samples.combined, models.maps.cylinder, sc.cylinder.length, sc.l_max, count, rng);
}

std::vector<Hpo> PairSeeds(const Scene& scene, const SceneModels& models, int count, Rng& rng, long long* pairs) {
  const Hand& hand = *scene.hand;
  const TwoHandedParams& p = scene.params.two_handed;
  return DrawPairSeeds(models.samples.combined, models.maps.cylinder, hand.sidecar().cylinder.length,
                       hand.PairWidth(models.preshape_q), p.pair_normal_angle, p.pair_width_tolerance, count, rng, pairs);
}

std::vector<Validation> ValidateAll(const SceneModels& models, const std::vector<Eigen::Isometry3d>& X_WH,
                                    const std::vector<Eigen::VectorXd>& q0, bool refine, int threads,
                                    const Progress& progress) {
  std::vector<Validation> out(X_WH.size());
  const int n = static_cast<int>(X_WH.size());
  const int workers = std::max(1, std::min(threads, n));
  std::atomic<long> done{0};
  RunWorkers(workers, [&](int w) {
    ContactQuery query(*models.world);
    for (int k = w; k < n; k += workers) {
      out[k] = models.validator->Validate(X_WH[k], q0.empty() ? models.preshape_q : q0[k], refine, query);
      if (progress) progress("validating", ++done, n);
    }
  });
  return out;
}

}  // namespace graspsynth
