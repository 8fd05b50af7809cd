// What the two baselines (grasp tables, shape primitives; SPEC §5) share: a grasp placed in the
// object's frame with the preshape it closes from, the hand frame built from an approach and a
// spread direction, and how far out an approach starts.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/pose.h"
#include "hand/hand.h"
#include "methods/method.h"
#include "validate/validate.h"

namespace graspsynth {

/// A grasp of a baseline: the hand frame in the object's frame and the preshape to close from.
struct BaselineGrasp {
  Eigen::Isometry3d X_OH{Eigen::Isometry3d::Identity()};  ///< rotation = q_OH's, exactly
  Eigen::Quaterniond q_OH{Eigen::Quaterniond::Identity()};  ///< canonical (w ≥ 0); what the table file stores
  std::string preshape;
  std::string rule;
  double epsilon{0};                   ///< tables: ε found offline on the object alone
  std::vector<GraspContact> contacts;  ///< tables: the offline contacts, in O (link indices of the hand)
};

/// Sets g's pose from X (its quaternion made canonical, the rotation rebuilt from it, so that the
/// table file holds the pose exactly).
void SetPose(BaselineGrasp* g, const Eigen::Isometry3d& X);

namespace internal {

/// The hand frame with +z along `approach` and +y along `spread` (made ⊥ approach), at `origin`.
Eigen::Isometry3d HandFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& approach, const Eigen::Vector3d& spread);

/// How far from its target along the approach a placed grasp starts: far enough that no part of
/// the hand (l_max ahead of H, ~0.12 m across) can reach an object of this radius.
double StartDistance(const Hand& hand, double object_radius);

/// "k/n".
std::string Fraction(int k, int n);

/// The baselines' proposal from placed grasps (object frame), each closing from its own preshape,
/// without snap or refinement (SPEC §5).
Proposal PlacedProposal(const Scene& scene, const std::vector<BaselineGrasp>& placed, const std::vector<double>& scores,
                        bool with_scores);

/// A seeded uniform subsample of `k` of the indices 0 .. n-1 (k <= n), in increasing order: the
/// baselines' rule for keeping the paper's count of many candidates (partial Fisher–Yates).
std::vector<size_t> SubsampleInOrder(size_t n, size_t k, Rng rng);

}  // namespace internal
}  // namespace graspsynth
