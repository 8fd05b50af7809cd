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
    Rng seed_rng = rng.Child(1);
    Rng search_rng = rng.Child(2);
    const std::vector<Hpo> seeds = SceneSeeds(scene, models, scene.params.ga.population, seed_rng);
    return internal::GaProposal(scene, models, options, seeds, search_rng, start);
  }
};

}  // namespace

std::unique_ptr<GraspMethod> MakeGaMethod() { return std::make_unique<GaMethod>(); }

}  // namespace graspsynth
