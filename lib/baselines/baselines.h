// The paper's two earlier methods (its Table III; SPEC §5), run with the same controller,
// validity test, μ and contact model as the GA, and without snap or refinement:
//
// - Grasp tables (Berenson et al. 2007): offline, for the object alone and a hand, approach
//   rays on a grid over the faces of the object's bounding box (pointing inward, aimed where they
//   meet the object), rolls about each, every preshape of the hand, and standoffs backed off
//   from the first contact; the grasping
//   controller closes, and the force-closure grasps are the table, cached on disk under a key
//   of everything they depend on. Online, each table grasp is scored by the CylCM of the object
//   sample where its approach ray meets the object, and the best `table_replay` are replayed
//   in the scene.
// - Shape primitives (Miller et al. 2003): rule grasps of the object's primitive decomposition,
//   each approaching along its direction until first contact, backed off by its standoff, and
//   closed; all are tested in the scene.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "params/params.h"
#include "scene/scene.h"
#include "validate/validate.h"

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

/// The rules of SPEC §5 for every primitive of a decomposition (deterministic). Per primitive,
/// with A side angles, H heights, R cap rolls and S standoffs:
///   box       6 faces × 2 rolls (the hand's spread along either face edge) × S
///   cylinder  A × H side approaches × 2 rolls (wrap: spread ⊥ axis; along: spread ∥ axis) × S
///             + 2 caps × R rolls × S
///   sphere    26 directions (the 3×3×3 grid's) × 2 rolls × S
///   cone      A side approaches at mid-height × 2 rolls × S + the base × R rolls × S
///   capsule   as a cylinder, its ends as caps
std::vector<PrimitiveRule> PrimitiveRules(const std::vector<PosedPrimitive>& decomposition, const BaselineParams& params);

/// A grasp of a baseline: the hand frame in the object's frame and the preshape to close from.
struct BaselineGrasp {
  Eigen::Isometry3d X_OH{Eigen::Isometry3d::Identity()};  ///< rotation = q_OH's, exactly
  Eigen::Quaterniond q_OH{Eigen::Quaterniond::Identity()};  ///< canonical (w ≥ 0); what the table file stores
  std::string preshape;
  std::string rule;
  double epsilon{0};                   ///< tables: ε found offline on the object alone
  std::vector<GraspContact> contacts;  ///< tables: the offline contacts, in O (link indices of the hand)
};

/// Places rule grasps on the object: from outside along its approach until first contact with
/// the object (obstacles ignored), then back by the standoff. Rules whose approach never meets
/// the object are dropped (`dropped` counts them). `X_WO` places the object in the validator's
/// world; a rule's preshape the hand does not have is replaced by `fallback_preshape`.
std::vector<BaselineGrasp> PlaceRules(const std::vector<PrimitiveRule>& rules, const Hand& hand, const Validator& validator,
                                      const Eigen::Isometry3d& X_WO, const std::string& fallback_preshape,
                                      ContactQuery& query, int* dropped = nullptr);

/// A grasp table for one object and hand.
struct GraspTable {
  std::string key;   ///< hash of everything the table depends on
  int tried{0};      ///< candidate grasps closed offline
  std::vector<BaselineGrasp> grasps;  ///< those in force closure
};

/// The cache key of the table of the scene's object and hand under `params`: the object's
/// geometry, the hand's URDF, sidecar and preshapes, and the parameters the build uses.
std::string GraspTableKey(const Scene& scene, const Params& params);

/// Builds the table of the scene's object (alone, at the identity) and hand, on `threads`
/// threads; the result does not depend on the count.
GraspTable BuildGraspTable(const Scene& scene, const Params& params, int threads);

/// The table from `cache_dir` when its key matches, else built and written there (atomically).
/// `*rebuilt` tells which.
GraspTable CachedGraspTable(const Scene& scene, const Params& params, const std::filesystem::path& cache_dir, int threads,
                            bool* rebuilt);

/// Sets g's pose from X (its quaternion made canonical, the rotation rebuilt from it, so that the
/// table file holds the pose exactly).
void SetPose(BaselineGrasp* g, const Eigen::Isometry3d& X);

/// Writes and reads the table file format (text, every digit; Format(Parse(text)) == text).
std::string FormatGraspTable(const GraspTable& table, const Hand& hand);
std::optional<GraspTable> ParseGraspTable(const std::string& text, const Hand& hand);

/// The online ranking: each grasp's score is the CylCM of the object sample nearest to where
/// its approach ray (from H along +z) meets the object (0 when it misses); indices best first,
/// ties by table order.
std::vector<std::pair<int, double>> RankTable(const GraspTable& table, const World& world, const Eigen::Isometry3d& X_WO,
                                              const DirectedPoints& samples, const std::vector<double>& cylinder);

}  // namespace graspsynth
