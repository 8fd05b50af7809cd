// Validation of one grasp (paper §V, SPEC §4): refinement (Fig. 5), the grasping controller, the
// contacts on the object's mesh, and force closure with its Ferrari–Canny quality.
//
// Valid ⇔ from the refined pose to the end of the controller no link touches an obstacle, AND the
// contacts on the object are in force closure. Touching is contact at all (Bullet signed distance
// ≤ 0, with its 0.1 mm margin): the controller stops a link at its first touch, so a finger that
// meets clutter rests on it rather than sinking in, and a grasp that rests on clutter is what the
// paper's "without touching the surrounding clutter" rules out. This is stricter than SPEC §4's
// "no penetration beyond 1 mm", which it implies. `reason` says which test failed first:
//   start_in_collision  the refined hand touches an obstacle, or cannot be backed out of the object
//   obstacle_collision  a link met an obstacle while the fingers closed
//   too_few_contacts    fewer than two contacts on the object
//   not_force_closure   the contacts' wrenches are rank-deficient or do not hold the origin inside
//   ok                  valid
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "forceclosure/force_closure.h"
#include "geometry/mesh_index.h"
#include "hand/hand.h"
#include "params/params.h"
#include "validate/controller.h"
#include "world/world.h"

namespace graspsynth {

/// A contact on the object: a point of its surface (world), the outward unit surface normal
/// there (from the object's mesh or primitive: a face's normal, or at an edge or vertex the
/// direction of its normal cone toward the link), and the hand link that made it.
struct GraspContact {
  Eigen::Vector3d position{0, 0, 0};
  Eigen::Vector3d normal{0, 0, 1};
  int link{-1};
};

/// What validating one grasp found.
struct Validation {
  Eigen::Isometry3d X_WH{Eigen::Isometry3d::Identity()};  ///< the hand frame after refinement
  Eigen::Isometry3d X_WR{Eigen::Isometry3d::Identity()};  ///< the URDF root after refinement
  Eigen::VectorXd q;                                      ///< every dof at the end of the controller
  bool valid{false};
  std::string reason;  ///< ok, start_in_collision, obstacle_collision, too_few_contacts, not_force_closure
  /// More about the reason (empty for ok): start_in_collision: clutter_at_start (the refined hand
  /// touches clutter) or cannot_back_out (refinement (c) found no free pose within its reach);
  /// obstacle_collision: clutter_while_closing; too_few_contacts: contacts_<n>; not_force_closure:
  /// rank_deficient, origin_not_interior, lp_failed, or hull_disagrees (the LP said yes, ε = 0).
  std::string reason_detail;
  double epsilon{0};   ///< Ferrari–Canny L1 quality, 0 unless in force closure
  std::vector<GraspContact> contacts;
  std::vector<LinkTouch> obstacle_touches;  ///< the (link, obstacle) pairs that made it invalid, if any
  double backoff{0};                        ///< m the hand moved back along its approach in refinement (c) (cannot_back_out: the furthest tried)
  int controller_steps{0};
  /// The controller's path from the refined configuration to q (ControllerResult::path; empty
  /// when validation stopped before the controller).
  std::vector<Eigen::VectorXd> path;
  int queries{0};  ///< contact queries of refinement and controller
  struct Timings {
    double refine_s{0}, controller_s{0}, contacts_s{0}, lp_s{0}, hull_s{0}, total_s{0};
  } timings;
};

/// The per-scene validation model: the hand's collision shapes, the object's surface index, the
/// wrench frame. Const; shared by threads (each brings its own ContactQuery).
class Validator {
 public:
  /// `centroid` and `max_radius` scale the wrenches (SPEC §4).
  Validator(const Hand& hand, const World& world, const Params& params, const Eigen::Vector3d& centroid,
            double max_radius);

  /// Validates the hand at X_WH (its approach frame in the world) from configuration q0 (the
  /// preshape). With `refine` (GA, random sampling) the paper's steps (b)–(c) come first; without
  /// (grasp tables, primitives) the pose and preshape are used as they are.
  Validation Validate(const Eigen::Isometry3d& X_WH, const Eigen::VectorXd& q0, bool refine, ContactQuery& query) const;

  /// How far the hand at X_WH (configuration q) moves along its approach (+z of H) until it
  /// first touches the object, obstacles ignored (conservative advancement, then bisection to
  /// 10 µm); nullopt if it touches the object at the start or not within max_travel.
  std::optional<double> ApproachDistance(const Eigen::Isometry3d& X_WH, const Eigen::VectorXd& q, double max_travel,
                                         ContactQuery& query) const;

  /// The contacts on the object's true surface of the hand at (X_WR, q): each point of a link
  /// within 0.1 mm of it, projected onto it, merged within `validation.contact_merge_distance` per
  /// link, and one link's contacts with one normal on one plane reduced to their hull's corners.
  std::vector<GraspContact> ObjectContacts(const Eigen::Isometry3d& X_WR, const Eigen::VectorXd& q,
                                           const std::vector<int>& links, ContactQuery& query) const;

  /// The closest point of the object's surface to p_W and the outward normal there.
  GraspContact ProjectToObject(const Eigen::Vector3d& p_W) const;

  const HandShapes& shapes() const { return shapes_; }
  const Eigen::Vector3d& centroid() const { return centroid_; }
  double max_radius() const { return max_radius_; }

 private:
  const Hand& hand_;
  const World& world_;
  Params params_;
  HandShapes shapes_;
  int object_{-1};
  std::unique_ptr<MeshIndex> surface_;  ///< the object's surface in its own frame (null for a primitive)
  Eigen::Vector3d centroid_;
  double max_radius_;
};

/// A straight approach of the hand, for motion planners: the root moves in a straight line from
/// X_WR_from to X_WR_to (orientation of X_WR_to throughout) with the joints fixed at q, checked
/// every `step` metres and at both ends. Clear when no link touches an obstacle (signed distance
/// <= 0, the validator's rule) and none sinks into the object deeper than `object_tolerance`.
struct ApproachCheck {
  bool clear{true};
  double blocked_at{0};   ///< m from X_WR_from to the first blocked step
  int link{-1};           ///< the first blocked pair: a link index and a world body index
  int body{-1};
  int steps{0};
};
ApproachCheck CheckStraightApproach(const Hand& hand, const World& world, const Eigen::Isometry3d& X_WR_from,
                                    const Eigen::Isometry3d& X_WR_to, const Eigen::VectorXd& q, double step,
                                    double object_tolerance);

}  // namespace graspsynth
