#include "methods/placement.h"

#include <algorithm>
#include <limits>

#include "core/pose.h"

namespace graspsynth {

void SetPose(BaselineGrasp* g, const Eigen::Isometry3d& X) {
  g->q_OH = CanonicalQuat(X);
  g->X_OH = MakePose(X.translation(), g->q_OH);
}

namespace internal {

Eigen::Isometry3d HandFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& approach, const Eigen::Vector3d& spread) {
  const Eigen::Vector3d z = approach.normalized();
  const Eigen::Vector3d y = (spread - spread.dot(z) * z).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = origin;
  return X;
}

double StartDistance(const Hand& hand, double object_radius) { return 2 * object_radius + hand.sidecar().l_max + 0.12; }

std::string Fraction(int k, int n) { return std::to_string(k) + "/" + std::to_string(n); }

Proposal PlacedProposal(const Scene& scene, const std::vector<BaselineGrasp>& placed, const std::vector<double>& scores,
                        bool with_scores) {
  Proposal p;
  p.refine = false;
  const Hand& hand = *scene.hand;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t k = 0; k < placed.size(); ++k) {
    ProposedGrasp g;
    g.candidate.hpo = Hpo::FromPose(scene.object.X_WB * placed[k].X_OH);
    g.candidate.terms = {nan, nan, 1, nan, false};
    g.start = g.candidate.hpo;
    g.preshape = placed[k].preshape;
    g.q0 = hand.Configuration(*hand.FindPreshape(g.preshape));
    g.rule = placed[k].rule;
    if (with_scores) g.score = scores[k];
    p.grasps.push_back(std::move(g));
  }
  p.stats.seeds = static_cast<int>(placed.size());
  p.stats.best_cost = p.stats.median_cost = nan;
  return p;
}

std::vector<size_t> SubsampleInOrder(size_t n, size_t k, Rng rng) {
  std::vector<size_t> index(n);
  for (size_t i = 0; i < n; ++i) index[i] = i;
  for (size_t i = 0; i < k; ++i) std::swap(index[i], index[i + rng.UniformIndex(n - i)]);
  index.resize(k);
  std::sort(index.begin(), index.end());
  return index;
}

}  // namespace internal
}  // namespace graspsynth
