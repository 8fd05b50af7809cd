// The independent verifier (`graspsynth verify`): re-checks that a grasp said to be valid is
// valid, with none of the planner's scene, hand, contact, wrench or force-closure code. It reads
// the scene, the hand's sidecar and URDF, the meshes and the parameters itself (yaml-cpp,
// urdfdom, assimp), poses the hand with its own forward kinematics, and then:
//
//  1. Clutter: replays the grasping controller's recorded path (from the refined configuration to
//     the end, linear in the joints between consecutive entries) by conservative advancement with
//     FCL distances (a library the planner does not use; GJK of the `indep` solver) against each
//     obstacle's true surface, a support plane as a true half-space, and an inside test of every
//     link at the start. Touching is a distance at or below `touch_distance`.
//  2. Contacts: its own, not the file's. Every link's collision surface is sampled every
//     `contact_spacing` (and FCL's nearest pair is added); a point within `contact_band` of the
//     object's true triangle surface gives a contact at the closest surface point, with the
//     surface's outward normal there (at an edge or vertex of the object: the link's own normal).
//     Kept are only the points where the gap is locally least (none with a nearer one within
//     `merge_distance` by more than 25 µm), one per 0.25 mm, and a flat patch's corners.
//     Every contact it keeps is a real one, so a grasp it finds in force closure is in force
//     closure (contacts it misses can only make it stricter).
//  3. Force closure by a different test from the planner's: frictional contacts with pyramids
//     of ρ edges, wrenches about the object's own volume centroid, and twelve LPs (GLPK): ±e_k,
//     k = 1..6, must each be a non-negative combination of the wrenches (together: their cone
//     is all of R^6, i.e. the origin is inside their hull). The smallest 1 / Σλ over the twelve,
//     q, bounds the Ferrari–Canny L1 quality: q / √6 ≤ ε ≤ q (both with unit edges and the
//     torque scaled by the object's largest radius). In force closure ⇔ all feasible and q > `min_quality`.
//
// μ, ρ and the merge distance come from the parameter file given (the paper's configs/paper.yaml
// by default) and the scene's own params block, never from a grasp file.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace graspsynth::verify {

/// What the verifier checks with. Tolerances are the verifier's own; μ and ρ are read.
struct Settings {
  double friction{0.75};        ///< μ (force_closure.friction)
  int pyramid_edges{8};         ///< ρ (force_closure.pyramid_edges)
  double touch_distance{1e-6};  ///< m; a link this close to clutter touches it
  /// m; a link point this close to the object's true surface is a contact. The validator stops a
  /// link at Bullet's first touch, where its shapes' 0.1 mm margin meets (true gaps of 0.03–0.105 mm
  /// measured on the bundled scenes), and takes contacts within a further 0.1 mm: true gaps up to 0.2 mm.
  double contact_band{2e-4};
  double merge_distance{2e-3};  ///< m; the neighbourhood in which a contact's gap must be least (validation.contact_merge_distance)
  double contact_spacing{5e-4}; ///< m; spacing of the samples on each link's surface
  double min_quality{1e-6};     ///< q at or below this is not force closure
};

/// Reads μ, ρ and the contact merge distance from a parameter file (configs/paper.yaml's form;
/// the other keys are ignored);
/// throws std::runtime_error with file and line on a missing or malformed value.
Settings ReadSettings(const std::filesystem::path& params_file, Settings base = {});

/// The scene and the hand, loaded once (shared by threads: every query is const).
class Model;

/// Loads the scene (object, obstacles, support plane) and the hand (its sidecar's URDF and approach
/// frame). Throws std::runtime_error with the file and what was expected on bad input.
std::shared_ptr<const Model> LoadModel(const std::filesystem::path& scene_file, const std::filesystem::path& hand_sidecar,
                                       const Settings& settings);

/// The scene's `hand:` sidecar (relative to the scene's folder), or empty when it names none;
/// throws std::runtime_error on a malformed file or a sidecar that does not exist.
std::filesystem::path SceneHand(const std::filesystem::path& scene_file);

/// The hand's movable joints (URDF names), in the URDF's depth-first order.
std::vector<std::string> MovableJoints(const Model& model);

/// The pose of `link` in the URDF root's frame at the given joint values (the verifier's own
/// forward kinematics); throws std::invalid_argument on an unknown link or joint.
Eigen::Isometry3d LinkPose(const Model& model, const std::string& link, const std::vector<std::string>& joint_names,
                           const std::vector<double>& values);

/// The force-closure test on a 6 × m wrench matrix: q = min over ±e_k of 1 / min{Σλ : W λ = ±e_k,
/// λ >= 0}; 0 when any ±e_k is not in the cone of the columns (not in force closure).
double ConeQuality(const Eigen::MatrixXd& W);

/// One grasp to re-check: the pose of the hand frame (the sidecar's approach frame) or of the
/// URDF root, the final joints and the controller's path.
struct Grasp {
  std::string id;                          ///< names it in the report
  Eigen::Isometry3d X_WH{Eigen::Isometry3d::Identity()};  ///< the hand (approach) frame, if root_given is false
  Eigen::Isometry3d X_WR{Eigen::Isometry3d::Identity()};  ///< the URDF root, if root_given
  bool root_given{false};
  std::vector<std::string> joint_names;    ///< the order of `joints` and of each path entry
  std::vector<double> joints;              ///< where the controller ended
  std::vector<std::vector<double>> path;   ///< from the refined configuration to `joints`
};

/// A contact the verifier found: a point of the object's true surface and its outward normal there.
struct Contact {
  Eigen::Vector3d position{0, 0, 0}, normal{0, 0, 1};
  std::string link;
};

/// What the re-check found.
struct Verdict {
  bool valid{false};
  /// ok, clutter_at_start, clutter_on_path, too_few_contacts, not_force_closure, or bad_grasp
  /// (a joint it does not know, a value outside its limits, a path that does not end at the joints).
  std::string reason;
  std::string detail;                 ///< which link met which body, or what was malformed
  double min_clearance{0};            ///< m, the least link–clutter distance seen along the path (capped at 2 cm)
  std::string clearance_body;         ///< the obstacle at that distance (empty when nothing came within 2 cm)
  int contacts{0};                    ///< contacts found (after merging)
  int links_in_contact{0};
  double quality{0};                  ///< q (see the file comment), 0 unless in force closure
  int steps{0};                       ///< distance evaluations along the path
  std::vector<Contact> contact_points;  ///< the contacts (after merging)
};

/// Re-checks one grasp.
Verdict Check(const Model& model, const Grasp& grasp);

}  // namespace graspsynth::verify
