// A hand: its URDF kinematic tree plus the YAML sidecar that says how graspsynth uses it (SPEC §2):
// the approach frame H, the fixed part and its bounding cylinder, the fingers, which joints close
// and in which direction, the couplings, l_max and the preshapes.
//
// The project's own URDFs declare every joint independent and keep couplings in the sidecar, so
// the written joint values pose the hand exactly in any URDF tool; a third-party URDF's <mimic>
// tags become the default couplings.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "forceclosure/force_closure.h"
#include "geometry/sampling.h"
#include "hand/urdf_model.h"
#include "params/params.h"

namespace graspsynth {

class YamlMap;

/// follower = ratio · leader + offset. With `breakaway`, the follower keeps closing on its own
/// once the leader's link is stopped by a contact (the Barrett's TorqueSwitch).
struct Coupling {
  std::string joint;
  std::string leader;
  double ratio{1};
  double offset{0};
  bool breakaway{false};
};

/// One finger: its joints from proximal to distal and its fingertip (distal) links.
struct FingerSpec {
  std::string name;
  std::vector<std::string> joints;
  std::vector<std::string> distal_links;
};

/// The fixed part's bounding cylinder in H: axis = H's z, z ∈ [−length, 0].
struct BoundingCylinder {
  double radius{0};
  double length{0};
};

/// A bounding cylinder placed in H: its frame C has the cylinder's axis along z, spanning
/// z ∈ [−length, 0] (for one hand, C = H).
struct PlacedCylinder {
  Eigen::Isometry3d X_HC{Eigen::Isometry3d::Identity()};
  BoundingCylinder cylinder;
};

/// One hand of a two-handed virtual gripper (paper §VI): where its approach frame and fixed-part
/// cylinder are in the joined model, and the virtual prismatic joint that carries it.
struct PairPart {
  std::string side;            ///< "left" or "right"
  std::filesystem::path sidecar;
  int approach_link{-1};       ///< in the joined model
  Eigen::Isometry3d X_LH{Eigen::Isometry3d::Identity()};
  BoundingCylinder cylinder;
  std::string slide;           ///< the virtual prismatic joint's name
};

/// The sidecar's contents.
/// A link that no closing joint moves but a held joint does (a wrist, a forearm behind it), and
/// a cylinder in its frame that bounds its collision geometry: it spans z in [-length, 0] of the
/// frame C at X_LC. X keeps it clear of obstacles as it keeps the fixed part's cylinder.
struct HeldCylinder {
  std::string link;
  Eigen::Isometry3d X_LC{Eigen::Isometry3d::Identity()};
  BoundingCylinder cylinder;
};

struct HandSidecar {
  std::string name;
  std::filesystem::path urdf;
  std::string approach_link;
  Eigen::Isometry3d X_LH{Eigen::Isometry3d::Identity()};  ///< H in the approach link
  std::vector<std::string> fixed_links;
  BoundingCylinder cylinder;
  std::vector<HeldCylinder> held;  ///< fixed_part.held: more of the hand that stays still while the fingers close
  std::vector<FingerSpec> fingers;
  std::vector<std::pair<std::string, int>> closing;  ///< (joint, +1 or −1), in file order
  std::vector<Coupling> couplings;
  double l_max{0};
  std::filesystem::path preshapes;
};

/// Named values for every actuated joint (the followers are derived from the couplings).
struct Preshape {
  std::string name;
  std::map<std::string, double> values;
  SourceLocation where;  ///< of the preshape's key, for messages
};

class Hand {
 public:
  /// Loads a sidecar, its URDF and its preshapes, checking every reference (joints, links, limits,
  /// couplings, that the cylinder bounds the fixed part). Problems go to `diagnostics`.
  static std::optional<Hand> Load(const std::filesystem::path& sidecar, Diagnostics& diagnostics);
  /// A two-handed sidecar (a `pair:` key naming two one-hand sidecars) is joined into one hand,
  /// the virtual gripper of paper §VI: a root link `virtual_wrist` (= H: +x from the left hand
  /// toward the right, +z the pair's approach), each hand on a virtual prismatic joint along x
  /// (`virtual_left_slide`, `virtual_right_slide`; value 0 = the hands at the pair's maximum
  /// separation, closing = toward each other), the hands' palms facing each other; fingers: the
  /// two slides first, then each hand's fingers, so that the controller drives the hands together
  /// until each touches and then curls the fingers. Its preshapes give a width and each hand's
  /// joint values (docs/two-handed.md).
  ///
  /// A URDF without a sidecar: kinematics and collision only; couplings from <mimic> tags.
  static std::optional<Hand> LoadUrdfOnly(const std::filesystem::path& urdf, Diagnostics& diagnostics);

  const KinematicModel& model() const { return model_; }
  bool has_sidecar() const { return has_sidecar_; }
  const HandSidecar& sidecar() const { return sidecar_; }
  const std::filesystem::path& sidecar_path() const { return sidecar_path_; }
  const std::string& name() const { return sidecar_.name; }
  const std::vector<Coupling>& couplings() const { return couplings_; }
  const std::vector<Preshape>& preshapes() const { return preshapes_; }
  /// nullptr when absent.
  const Preshape* FindPreshape(const std::string& name) const;
  /// The preshapes' names, in the file's order (for "it has: ..." messages).
  std::vector<std::string> PreshapeNames() const;

  /// Joints with a value of their own (every non-fixed joint that follows no coupling).
  std::vector<std::string> ActuatedJoints() const;
  /// The sidecar's closing direction of `joint` (+1 or -1), 0 when it does not close.
  int ClosingSign(const std::string& joint) const;
  /// The coupling whose follower is `joint`, or nullptr.
  const Coupling* CouplingOf(const std::string& joint) const;

  /// A full configuration (one value per URDF dof) from actuated values; followers are derived
  /// from their leaders; joints not given are 0.
  Eigen::VectorXd Configuration(const std::map<std::string, double>& actuated) const;
  Eigen::VectorXd Configuration(const Preshape& preshape) const { return Configuration(preshape.values); }

  /// X_RH: the approach frame in the URDF root frame at configuration q (the identity without
  /// a sidecar).
  Eigen::Isometry3d ApproachFrame(const Eigen::VectorXd& q) const;
  /// X_HL of every link at configuration q.
  std::vector<Eigen::Isometry3d> LinkPosesInHand(const Eigen::VectorXd& q) const;

  /// The smallest cylinder about H's z axis, behind H (z ≤ 0), that bounds the collision
  /// geometry of `links` at configuration q. `protrusion` receives how far (m) geometry reaches in
  /// front of H (z > 0).
  BoundingCylinder ComputeBoundingCylinder(const std::vector<std::string>& links, const Eigen::VectorXd& q,
                                           double* protrusion = nullptr) const;

  /// Indices of the fingertip links of every finger.
  std::vector<int> DistalLinks() const;

  /// Whether this is a two-handed virtual gripper.
  bool is_pair() const { return !parts_.empty(); }
  /// The pair's hands (empty for one hand).
  const std::vector<PairPart>& parts() const { return parts_; }
  /// The cylinders of the cost's X term in H at configuration q: one hand's fixed-part cylinder
  /// at H; a pair's two wrist cylinders at each hand's approach frame (spread apart as q's slides
  /// place them).
  /// (One hand: the fixed part's cylinder about H, then each fixed_part.held cylinder placed at q.)
  std::vector<PlacedCylinder> WristCylinders(const Eigen::VectorXd& q) const;
  /// The distance between the pair's two approach-frame origins at configuration q (0 for one hand).
  double PairWidth(const Eigen::VectorXd& q) const;

 private:
  static std::optional<Hand> LoadPair(const std::filesystem::path& path, YamlMap& root, Diagnostics& diagnostics);

  KinematicModel model_;
  bool has_sidecar_{false};
  HandSidecar sidecar_;
  std::filesystem::path sidecar_path_;
  std::vector<Coupling> couplings_;
  std::vector<Preshape> preshapes_;
  std::vector<PairPart> parts_;
  double max_separation_{0};  ///< a pair's H-origin distance at slide value 0
};

/// Loads a preshape set file against a hand: every joint named must exist and be actuated,
/// every actuated joint must be given, values (and the followers they imply) within limits.
std::vector<Preshape> LoadPreshapes(const std::filesystem::path& path, const Hand& hand, Diagnostics& diagnostics);

/// Directed points on the hand's grasping surface at a configuration, in H (SPEC §2).
struct HandSamples {
  DirectedPoints points;      ///< direction: outward normal of the hand surface (toward the object)
  std::vector<int> link;      ///< link index of each point
  std::vector<bool> distal;   ///< whether the point is on a fingertip link
  std::vector<bool> fixed;    ///< whether the point is on the fixed part (the sidecar's fixed_part links)
  DirectedPoints DistalPoints() const;
};

/// Samples every link's collision geometry at `params.hand_spacing`, keeping the points on the
/// grasping side and not buried inside another part of the hand. A point is on the grasping
/// side when its normal is within `params.hand_facing_angle` of the direction the point moves
/// as the hand closes (every closing joint turning its closing way); for links no closing joint
/// moves (the palm), of the approach direction. Deterministic (seeded by `params.sampling_seed`).
/// With HandSide::kWhole every side is kept (the cost's penetration probes): the same points
/// and more, still without the buried ones.
enum class HandSide { kGrasping, kWhole };
HandSamples SampleHandSurface(const Hand& hand, const Eigen::VectorXd& q, const SamplingParams& params,
                              HandSide side = HandSide::kGrasping);

/// The force-closure test's options from the parameters (the one conversion, for admissibility
/// and validation alike).
ForceClosureOptions ForceClosureOptionsFrom(const ForceClosureParams& params);

/// Whether a preshape is admissible: its fingertip directed points, as contacts pushing along
/// their directions, are in force closure (paper §III).
struct Admissibility {
  bool admissible{false};
  int fingertip_points{0};
  std::string explanation;
};
Admissibility CheckAdmissible(const Hand& hand, const Preshape& preshape, const Params& params);

/// A sidecar skeleton for a URDF that has none: what `check` prints, with the values it can
/// derive (root link, fixed links, finger chains, mimic couplings, a bounding cylinder guess).
std::string SuggestSidecar(const Hand& urdf_only_hand);

}  // namespace graspsynth
