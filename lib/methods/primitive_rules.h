// Shape primitives (Miller et al. 2003; the paper's §VII-D baseline; SPEC §5): rule grasps of the
// object's primitive decomposition, each approaching along its direction until first contact,
// backed off by its standoff, and closed; all are tested in the scene, without snap or refinement.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "methods/placement.h"
#include "params/params.h"
#include "scene/scene.h"

namespace graspsynth {

/// A rule grasp of a primitive before its approach, in the object's frame O.
struct PrimitiveRule {
  Eigen::Vector3d target_O{0, 0, 0};    ///< a point on the primitive's surface
  Eigen::Vector3d approach_O{0, 0, 1};  ///< unit direction the hand moves in (into the object)
  Eigen::Vector3d spread_O{0, 1, 0};    ///< unit, ⊥ approach: the hand frame's y axis
  std::string preshape;                 ///< box (faces), bottle (wraps), statue (caps, spheres)
  double standoff{0};                   ///< m backed off from the first contact
  std::string rule;                     ///< what made it, e.g. "cylinder 0 side 3/16 height 2/5 wrap standoff 0.025"
};

/// The rules of SPEC §5 for every primitive of a decomposition (deterministic). With
/// `params.primitive_grasps` N > 0 (the paper's "roughly 300" per object), the counts below come
/// from one target spacing d over the primitives' surfaces, the largest that gives at least N
/// rules (a box face of edges a, b: round(a/d) × round(b/d) targets; a side: round(c/d) angles ×
/// round(L/d) heights for circumference c and length L; a cap of radius r: round(2πr/d) rolls; a
/// sphere: round(4πr²/d²) directions of a Fibonacci lattice), and a uniform subsample of exactly
/// N of them, drawn from `seed`, is kept in order (fewer only when even a 1 mm spacing gives
/// fewer; the primitives method's summary then says so). With N = 0, per primitive, with the fixed
/// counts A side angles, H heights, R cap rolls and S standoffs:
///   box       6 faces × 2 rolls (the hand's spread along either face edge) × S
///   cylinder  A × H side approaches × 2 rolls (wrap: spread ⊥ axis; along: spread ∥ axis) × S
///             + 2 caps × R rolls × S
///   sphere    26 directions (the 3×3×3 grid's) × 2 rolls × S
///   cone      A side approaches at mid-height × 2 rolls × S + the base × R rolls × S
///   capsule   as a cylinder, its ends as caps
std::vector<PrimitiveRule> PrimitiveRules(const std::vector<PosedPrimitive>& decomposition, const BaselineParams& params,
                                          uint64_t seed);

/// Places rule grasps on the object: from outside along its approach until first contact with
/// the object (obstacles ignored), then back by the standoff. Rules whose approach never meets
/// the object are dropped (`dropped` counts them). `X_WO` places the object in the validator's
/// world; a rule's preshape the hand does not have is replaced by `fallback_preshape`.
std::vector<BaselineGrasp> PlaceRules(const std::vector<PrimitiveRule>& rules, const Hand& hand, const Validator& validator,
                                      const Eigen::Isometry3d& X_WO, const std::string& fallback_preshape,
                                      ContactQuery& query, int* dropped = nullptr);

}  // namespace graspsynth
