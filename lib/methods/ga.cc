// The paper's planner (§IV; SPEC §3): seeds from the CylCM (Eq. 1), the genetic algorithm on
// C = (F + ζS)/X, the top 10 % of the final population snapped and validated with refinement.
#include <chrono>
#include <cmath>

#include "methods/method.h"
#include "methods/snap_top.h"

namespace graspsynth {
namespace {

class GaMethod final : public GraspMethod {
 public:
  std::string name() const override { return "ga"; }
  std::string description() const override {
    return "the paper's planner: CylCM seeds, the GA on the cost, its top share snapped, refined";
  }
  Proposal Propose(const Scene& scene, const SceneModels& models, const RunOptions& options, Rng& rng) const override {
    const auto start = std::chrono::steady_clock::now();
    const GaParams& ga = scene.params.ga;
    Rng seed_rng = rng.Child(1);
    Rng search_rng = rng.Child(2);
    Proposal p;
    ContactQuery query(*models.world);
    const std::vector<Hpo> seeds = SceneSeeds(scene, models, ga.population, seed_rng);
    p.stats.seeds = static_cast<int>(seeds.size());
    GaResult result = RunGa(*models.cost, seeds, ga, search_rng, query);
    p.stats.generations = result.generations;
    p.stats.hit_generation_cap = result.hit_cap;
    p.stats.evaluations = result.evaluations;
    p.to_validate = options.validate > 0 ? options.validate : static_cast<int>(std::round(ga.validate_fraction * ga.population));
    p.refine = true;
    p.stats.search_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    internal::SnapTop(scene, models, result.population, ga.selection_separation, &p);
    return p;
  }
};

}  // namespace

std::unique_ptr<GraspMethod> MakeGaMethod() { return std::make_unique<GaMethod>(); }

}  // namespace graspsynth
