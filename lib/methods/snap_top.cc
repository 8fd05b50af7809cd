#include "methods/snap_top.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace graspsynth::internal {

double PoseDistance(const Hpo& a, const Hpo& b) {
  return std::max((a.p - b.p).norm(), 0.1 * a.q.angularDistance(b.q));
}

std::vector<size_t> SelectDistinct(const std::vector<Candidate>& ranked, int count, double separation) {
  std::vector<size_t> chosen;
  size_t finite = 0;
  while (finite < ranked.size() && std::isfinite(ranked[finite].terms.cost)) ++finite;
  const size_t want = std::min<size_t>(std::max(0, count), finite);
  std::vector<char> taken(finite, 0);
  if (separation > 0) {
    for (size_t i = 0; i < finite && chosen.size() < want; ++i) {
      bool far = true;
      for (size_t j : chosen) far = far && PoseDistance(ranked[i].hpo, ranked[j].hpo) >= separation;
      if (far) chosen.push_back(i), taken[i] = 1;
    }
  }
  for (size_t i = 0; i < finite && chosen.size() < want; ++i)
    if (!taken[i]) chosen.push_back(i);
  return chosen;
}

void SnapTop(const Scene& scene, const SceneModels& models, const std::vector<Candidate>& ranked, double separation,
             Proposal* p) {
  std::vector<double> finite;
  for (const Candidate& c : ranked)
    if (std::isfinite(c.terms.cost)) finite.push_back(c.terms.cost);
  if (!finite.empty()) {
    p->stats.best_cost = finite.front();
    p->stats.median_cost = finite[finite.size() / 2];
  } else {
    p->stats.best_cost = p->stats.median_cost = std::numeric_limits<double>::infinity();
  }
  // Snap the candidates to validate (finite cost only; the missing ones are no_candidate).
  const auto start = std::chrono::steady_clock::now();
  for (size_t i : SelectDistinct(ranked, p->to_validate, separation)) {
    const Candidate& c = ranked[i];
    ProposedGrasp g;
    g.candidate = c;
    g.start = Snap(*models.cost, c);
    g.preshape = scene.preshape;
    g.q0 = models.preshape_q;
    p->grasps.push_back(std::move(g));
  }
  p->stats.snap_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Proposal GaProposal(const Scene& scene, const SceneModels& models, const RunOptions& options,
                    const std::vector<Hpo>& seeds, Rng& search_rng, std::chrono::steady_clock::time_point start) {
  const GaParams& ga = scene.params.ga;
  Proposal p;
  ContactQuery query(*models.world);
  p.stats.seeds = static_cast<int>(seeds.size());
  GaResult result = RunGa(*models.cost, seeds, ga, search_rng, query);
  p.stats.generations = result.generations;
  p.stats.hit_generation_cap = result.hit_cap;
  p.stats.evaluations = result.evaluations;
  p.stats.repeats = result.repeats;
  p.to_validate = options.validate > 0 ? options.validate : static_cast<int>(std::round(ga.validate_fraction * ga.population));
  p.refine = true;
  p.stats.search_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  SnapTop(scene, models, result.population, ga.selection_separation, &p);
  return p;
}

}  // namespace graspsynth::internal
