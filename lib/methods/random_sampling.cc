// Random sampling (the paper's §VII-B baseline; SPEC §3.6): 63 × the GA's seeds, each evaluated
// once and ranked by cost, the top 10 % snapped and validated with refinement.
#include <chrono>
#include <cmath>

#include "methods/method.h"
#include "methods/snap_top.h"

namespace graspsynth {
namespace {

class RandomSamplingMethod final : public GraspMethod {
 public:
  std::string name() const override { return "random"; }
  std::string description() const override {
    return "random sampling: seeds ranked by the cost, the top share snapped and refined";
  }
  Proposal Propose(const Scene& scene, const SceneModels& models, const RunOptions& options, Rng& rng) const override {
    const auto start = std::chrono::steady_clock::now();
    const Params& params = scene.params;
    Rng seed_rng = rng.Child(1);
    Proposal p;
    ContactQuery query(*models.world);
    const int count = params.random.seed_multiplier * params.ga.population;
    const std::vector<Hpo> seeds = SceneSeeds(scene, models, count, seed_rng);
    p.stats.seeds = static_cast<int>(seeds.size());
    const std::vector<Candidate> ranked = RankSeeds(*models.cost, seeds, query);
    p.stats.evaluations = static_cast<long long>(seeds.size());
    p.to_validate = options.validate > 0 ? options.validate : static_cast<int>(std::round(params.random.validate_fraction * count));
    p.refine = true;
    p.stats.search_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    internal::SnapTop(scene, models, ranked, scene.params.random.selection_separation, &p);
    return p;
  }
};

}  // namespace

std::unique_ptr<GraspMethod> MakeRandomSamplingMethod() { return std::make_unique<RandomSamplingMethod>(); }

}  // namespace graspsynth
