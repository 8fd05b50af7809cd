// The grasping controller (paper §II, SPEC §4): from a preshape, each finger's closing joints
// step toward closing, proximal first, their coupled followers moving with them; a link that
// touches anything stops the joint that moves it while the joints beyond keep closing (the
// Barrett's breakaway falls out of this); a finger stops when its last link touches or all its
// closing joints are stopped or at their limits. Steps are sized so that no point of a link moves
// more than `validation.finger_step` (default 1 mm); the first touch is then located by
// bisection within the step. Collisions between links of the hand itself are ignored.
#pragma once

#include <memory>
#include <vector>

#include "hand/hand.h"
#include "params/params.h"
#include "world/world.h"

namespace graspsynth {

/// Collision shapes of a hand's links, built once per hand (shared by threads).
class HandShapes {
 public:
  explicit HandShapes(const Hand& hand);
  /// nullptr for links without collision geometry.
  const CollisionShape* link(int index) const { return shapes_[index].get(); }

 private:
  std::vector<std::unique_ptr<CollisionShape>> shapes_;
};

/// What the controller did.
struct ControllerResult {
  Eigen::VectorXd q;                    ///< final configuration (every URDF dof)
  std::vector<int> touching_links;      ///< links in contact with a body at the end
  double max_obstacle_penetration{0};   ///< deepest penetration of any link into an obstacle, m
  int steps{0};                         ///< controller steps taken
};

/// Closes the hand at pose X_WR (the URDF root in `world`) from configuration q0; `query` is
/// this thread's contact query over `world`.
ControllerResult CloseHand(const Hand& hand, const HandShapes& shapes, const World& world, const Eigen::Isometry3d& X_WR,
                           const Eigen::VectorXd& q0, const ValidationParams& params, ContactQuery& query);

}  // namespace graspsynth
