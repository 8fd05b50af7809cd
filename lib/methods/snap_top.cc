#include "methods/snap_top.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace graspsynth::internal {

void SnapTop(const Scene& scene, const SceneModels& models, const std::vector<Candidate>& ranked, Proposal* p) {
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
  for (const Candidate& c : ranked) {
    if (static_cast<int>(p->grasps.size()) >= p->to_validate || !std::isfinite(c.terms.cost)) break;
    ProposedGrasp g;
    g.candidate = c;
    g.start = Snap(*models.cost, c);
    g.preshape = scene.preshape;
    g.q0 = models.preshape_q;
    p->grasps.push_back(std::move(g));
  }
  p->stats.snap_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace graspsynth::internal
