// The grasping controller (paper §II, SPEC §4) and the finger half of the paper's refinement
// (Fig. 5 b). From a preshape, each finger's closing joints step toward closing, proximal first,
// their coupled followers moving with them; a link that touches anything stops the joint that
// moves it while the joints beyond keep closing (the Barrett's breakaway falls out of this); a
// finger stops when its last link touches or all its closing joints are stopped or at their limits.
//
// Steps are conservative advancement: each step moves the closing links by at most their distance
// to the nearest body (so nothing is ever jumped over), and never less than
// `validation.finger_step` (1 mm) at their farthest point; a step that ends touching is bisected
// back to the first touch (to 10 µm). A body thinner than 1 mm could in principle be crossed by a
// 1 mm step; the tests show a 2 mm plate is not. Collisions between links of the hand itself are
// ignored.
#pragma once

#include <memory>
#include <utility>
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
  int size() const { return static_cast<int>(shapes_.size()); }

 private:
  std::vector<std::unique_ptr<CollisionShape>> shapes_;
};

/// A (link, world body) pair in contact.
struct LinkTouch {
  int link{-1};
  int body{-1};
  bool operator==(const LinkTouch&) const = default;
};

/// What the controller did.
struct ControllerResult {
  Eigen::VectorXd q;                    ///< final configuration (every URDF dof)
  std::vector<int> touching_links;      ///< links in contact with any body at the end
  std::vector<LinkTouch> obstacle_touches;  ///< every (link, obstacle) in contact while closing or at the end
  double max_obstacle_penetration{0};   ///< deepest penetration of any link into an obstacle at the end, m
  int steps{0};                         ///< controller steps taken
  int queries{0};                       ///< contact queries made (one per link per probe)
  /// The motion, as configurations from q0 to q: between two consecutive ones every dof moves
  /// linearly (a knot is added wherever a joint reaches its limit within a step), so the
  /// controller's whole path can be replayed and re-checked from these alone.
  std::vector<Eigen::VectorXd> path;
};

/// Closes the hand at pose X_WR (the URDF root in `world`) from configuration q0; `query` is
/// this thread's contact query over `world`.
ControllerResult CloseHand(const Hand& hand, const HandShapes& shapes, const World& world, const Eigen::Isometry3d& X_WR,
                           const Eigen::VectorXd& q0, const ValidationParams& params, ContactQuery& query);

/// Refinement step (b): each finger is uncurled (its closing joints opened together, followers
/// with them) until one of its links touches a body (a body it touched at q0 counts once it has
/// come free of it), or every joint is at its opening limit; the finger is then set halfway
/// between q0 (or, for a finger that started in contact, where it came free) and that point.
Eigen::VectorXd OpenFingersHalfway(const Hand& hand, const HandShapes& shapes, const World& world,
                                   const Eigen::Isometry3d& X_WR, const Eigen::VectorXd& q0,
                                   const ValidationParams& params, ContactQuery& query, int* queries = nullptr);

}  // namespace graspsynth
