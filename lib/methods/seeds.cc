// Fig. 9's method: seeds drawn by the seeding procedure (Eq. 1), each evaluated, snapped and
// validated with refinement, in the order drawn (no search, no ranking, infinite costs included),
// so that success can be read against cost over the whole range.
#include <chrono>
#include <limits>

#include "methods/method.h"

namespace graspsynth {
namespace {

class SeedMethod final : public GraspMethod {
 public:
  std::string name() const override { return "seed"; }
  std::string description() const override {
    return "Fig. 9: --validate N seeds of Eq. 1, each snapped and refined, unranked";
  }
  Proposal Propose(const Scene& scene, const SceneModels& models, const RunOptions& options, Rng& rng) const override {
    Proposal p;
    p.to_validate = options.validate > 0 ? options.validate : scene.params.ga.population;
    p.refine = true;
    const std::vector<Hpo> seeds = SceneSeeds(scene, models, p.to_validate, rng);
    p.stats.seeds = static_cast<int>(seeds.size());
    ContactQuery query(*models.world);
    const auto start = std::chrono::steady_clock::now();
    for (const Hpo& h : seeds) {
      ProposedGrasp g;
      g.candidate = models.cost->Assess(h, query);
      g.start = Snap(*models.cost, g.candidate);
      g.preshape = scene.preshape;
      g.q0 = models.preshape_q;
      p.grasps.push_back(std::move(g));
    }
    p.stats.evaluations = static_cast<long long>(seeds.size());
    p.stats.search_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    p.stats.best_cost = p.stats.median_cost = std::numeric_limits<double>::quiet_NaN();
    return p;
  }
};

}  // namespace

std::unique_ptr<GraspMethod> MakeSeedMethod() { return std::make_unique<SeedMethod>(); }

}  // namespace graspsynth
