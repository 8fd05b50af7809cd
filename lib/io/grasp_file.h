// The grasp file (SPEC §8): what `graspsynth run --out` writes, as JSON or CSV by its extension,
// and what other tools (a verifier, an exporter, a motion planner) read back. This header holds
// the file's contents as plain data, its one writer per form and its one reader per form; how a
// run fills it is lib/run's business.
//
// Conventions: metres, radians, seconds; a pose is {position, orientation} with the orientation
// a unit quaternion (w, x, y, z), w >= 0; every pose and point is in the world frame W. A value
// that is not finite (an infinite cost, a baseline's cost terms) is written as null in JSON and
// read back as NaN.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <optional>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace graspsynth {

/// A pose as the file holds it: a position and a unit quaternion (w, x, y, z), w >= 0, kept
/// exactly as written (a rotation matrix would not give the same digits back).
struct FilePose {
  Eigen::Vector3d position{0, 0, 0};
  Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};
  /// The pose of X, its quaternion made canonical (w >= 0).
  static FilePose Of(const Eigen::Isometry3d& X);
  Eigen::Isometry3d Isometry() const;
};

/// A contact of the hand on the object: a point on its surface, its outward unit normal there.
struct GraspFileContact {
  Eigen::Vector3d p_W{0, 0, 0};
  Eigen::Vector3d n_W{0, 0, 1};
  std::string link;
};

/// A hand link touching an obstacle (why a grasp is obstacle_collision or start_in_collision).
struct GraspFileTouch {
  std::string link, body;
};

/// One ranked grasp of the file.
struct GraspFileEntry {
  int rank{0};
  /// False for a placeholder: the method gave fewer candidates than it validates (reason
  /// no_candidate); then only rank, joints (the preshape's), validated, valid, reason and epsilon
  /// are meaningful.
  bool has_candidate{true};
  double cost{0};                          ///< C (NaN: none, e.g. a baseline)
  double F{0}, S{0}, X{1};                 ///< the cost's parts (NaN for baselines)
  std::string fit_set;                     ///< "distal" or "all": the sample set F came from
  FilePose planner_hpo;  ///< the pose the method ranked
  FilePose snapped_hpo;  ///< after snap: where validation started
  std::string preshape;                    ///< the preshape it closed from
  std::string rule;                        ///< baselines: what made it (empty for the planner)
  std::optional<double> cylcm_score;       ///< grasp tables: the CylCM score it was ranked by
  FilePose X_WH;  ///< "hpo": the final hand frame (after snap and refinement)
  FilePose X_WR;  ///< "root_pose": the URDF root link at the end
  std::vector<std::pair<std::string, double>> joints;     ///< every URDF joint at the end of the controller, URDF order
  bool validated{false};
  bool valid{false};
  std::string reason;                      ///< SPEC §8's reasons, or not_validated
  std::string reason_detail;               ///< more about the reason (validated grasps; empty for ok)
  /// Diagnostics (NaN in files written before they existed): of the fit set's matches, the share
  /// on convex-hull samples (NaN without a fit), and how far snap moved and turned the hand.
  double hull_share{std::numeric_limits<double>::quiet_NaN()};
  double snap_mm{std::numeric_limits<double>::quiet_NaN()}, snap_deg{std::numeric_limits<double>::quiet_NaN()};
  double epsilon{0};                       ///< Ferrari–Canny quality (0 when not in force closure)
  std::optional<double> backoff;           ///< m the refinement backed the hand off (validated grasps)
  std::optional<int> controller_steps;
  /// The controller's path, from the refined configuration to `joints`: each entry one value per
  /// joint in the order of `joints`; between consecutive entries every joint moves linearly, so a
  /// verifier can replay the closing exactly. Empty when validation stopped before the controller.
  /// In JSON: "path": {"joints": [names], "configurations": [[values in that order], ...]}.
  std::vector<std::vector<double>> path;
  std::optional<double> validation_s;
  std::vector<GraspFileTouch> obstacle_touches;
  std::vector<GraspFileContact> contacts;
};

/// The whole file.
struct GraspFile {
  std::string schema{"graspsynth.grasps/1"};
  bool validated{false};  ///< whether the run validated its grasps (run --validate 0: not)
  std::string scene, hand, urdf, preshape, method;
  /// SceneDigest of the scene the run planned in (empty in files written before it existed).
  std::string scene_digest;
  uint64_t seed{0};
  /// Every parameter in force, flattened (key → value as text; numbers are written as numbers).
  std::vector<std::pair<std::string, std::string>> params;
  struct Object {
    std::string mesh;
    FilePose X_WO;
    Eigen::Vector3d centroid_W{0, 0, 0};
    double max_radius{0};
  } object;
  struct Planner {
    int seeds{0}, eligible_samples{0}, object_samples{0}, hand_samples{0}, generations{0};
    bool hit_generation_cap{false};
    long long evaluations{0}, rays{0};
    double best_cost{0}, median_cost{0};
    int to_validate{0};
  } planner;
  struct Timings {
    double sampling_s{0}, cylcm_s{0}, concm_s{0}, cost_s{0}, snap_s{0}, total_s{0}, validation_s{0};
  } timings;
  std::vector<GraspFileEntry> grasps;  ///< rank order
};

/// Near-copies: a grasp whose URDF root is within 1 mm and 1° of an earlier grasp's and whose
/// joints are within 1° of its joints.
constexpr double kNearCopyDistance = 0.001;           // m
constexpr double kNearCopyAngle = M_PI / 180;           // rad
/// The rank of the first grasp before grasps[k] that grasps[k] nearly copies, 0 when none.
int NearCopyOf(const std::vector<GraspFileEntry>& grasps, size_t k);

/// The JSON form: every key on every grasp, plus what a reader needs without the docs: units,
/// frames, best_valid (the valid grasp of lowest rank, null when none) and, on a grasp that nearly
/// copies an earlier one, duplicate_of (that grasp's rank).
std::string WriteGraspJson(const GraspFile& file);
/// Reads the JSON form; `origin` names the text in messages. Throws std::runtime_error with what
/// was expected where (e.g. "grasps.json: grasps[3].contacts[0].normal: expected 3 numbers").
GraspFile ReadGraspJson(const std::string& text, const std::string& origin);

/// A row of the CSV form: a grasp's rank, cost and its parts, final and planner poses, outcome.
struct GraspCsvRow {
  int rank{0};
  bool has_candidate{true};  ///< false: no_candidate (no cost, no poses)
  double cost{0}, F{0}, S{0}, X{1};
  std::string fit_set;
  FilePose X_WH;  ///< final (validated) or snapped pose
  FilePose planner_hpo;
  bool valid{false};
  std::string reason;
  double epsilon{0};
  int contacts{0};
  std::string preshape;
  FilePose X_WR;  ///< the URDF root link at the end
  std::vector<std::pair<std::string, double>> joints;  ///< every URDF joint at the end, "name=value;..." in the file
  int duplicate_of{0};  ///< NearCopyOf: the earlier grasp this one nearly copies, 0 when none
};

/// The CSV form: one row per grasp of the file.
std::string WriteGraspCsv(const GraspFile& file);
/// Reads the CSV form. Throws std::runtime_error with origin:line and what was expected.
std::vector<GraspCsvRow> ReadGraspCsv(const std::string& text, const std::string& origin);

}  // namespace graspsynth
