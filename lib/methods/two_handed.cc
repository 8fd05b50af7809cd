// The two-handed extension of the paper's planner (§VI): the two hands are the fingers of one
// virtual gripper (Hand::Load of a pair sidecar), seeded from pairs of CylCM points with roughly
// opposing normals about the preshape's width apart, drawn in proportion to the pair's smaller
// CylCM; then the same GA on C = (F + ζS)/X (X with both wrist cylinders, F without the
// fingertip-only fit: PrepareScene), its top share snapped and validated with refinement, where
// the controller first drives the hands together on their virtual prismatic joints until each
// touches, then curls the fingers.
#include <chrono>
#include <cmath>

#include "core/number.h"
#include "methods/method.h"
#include "methods/snap_top.h"

namespace graspsynth {
namespace {

class TwoHandedMethod final : public GraspMethod {
 public:
  std::string name() const override { return "two_handed"; }
  std::string description() const override {
    return "the paper's planner for a pair of hands (section VI): CylCM pair seeds, the GA, its top share refined";
  }
  bool two_handed() const override { return true; }
  Proposal Propose(const Scene& scene, const SceneModels& models, const RunOptions& options, Rng& rng) const override {
    const auto start = std::chrono::steady_clock::now();
    Rng seed_rng = rng.Child(1);
    Rng search_rng = rng.Child(2);
    long long pairs = 0;
    const std::vector<Hpo> seeds = PairSeeds(scene, models, scene.params.ga.population, seed_rng, &pairs);
    Proposal p = internal::GaProposal(scene, models, options, seeds, search_rng, start);
    p.stats.summary = std::to_string(pairs) + " sample pairs fit the preshape's width of " +
                      FormatFixed(scene.hand->PairWidth(models.preshape_q), 3) + " m";
    return p;
  }
};

}  // namespace

std::unique_ptr<GraspMethod> MakeTwoHandedMethod() { return std::make_unique<TwoHandedMethod>(); }

}  // namespace graspsynth
