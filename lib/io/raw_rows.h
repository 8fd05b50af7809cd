// Raw rows: one CSV row per validated grasp of a bench (SPEC §7), the source of truth every table
// is derived from. A job (one run of one method in one scene) writes all its rows at once, each
// carrying the job's row count, so that a reader can tell complete jobs from one cut off by a kill.
//
// Version 2 adds, after the first version's 20 columns, the split and each grasp's diagnostics
// (SPEC §10): the cost's terms, the fit set, the share of hull matches, the snap's displacement,
// the refinement's back-off, the reason's detail, the link and obstacle of a collision, and the
// final hand pose and joints, so that a grasp can be rebuilt and re-checked from its row. The
// reader reads both versions (the first's new fields are NaN or empty). Version 3 adds the path of
// the grasping controller for valid grasps, so that a verifier can replay each one.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace graspsynth {

/// One validated grasp (or a failed job) of a bench.
struct RawRow {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  std::string hand, experiment, scene, object, method;  ///< experiment: table1, table2, fig9
  uint64_t scene_seed{0};  ///< generated scenes: the scene's seed; 0 for files
  int run{0};
  int rows_in_run{0};      ///< every row of a job carries the job's row count
  int rank{0};
  double cost{0};          ///< planner cost (inf for X = 0, nan for baselines)
  bool valid{false};
  std::string reason;      ///< SPEC §8's, or "error"
  double epsilon{0};
  int contacts{0}, contacts_unsafe{0};  ///< contacts on samples with point safety cost 1 (valid grasps)
  double cylcm_s{0}, concm_s{0}, cost_s{0}, validation_s{0};  ///< timing columns
  std::string error;       ///< what a failed job threw
  // Version 2.
  std::string split;       ///< the bench's split (dev, test, none)
  double F{kUnset}, S{kUnset}, X{kUnset};  ///< the cost's terms (F, S NaN for baselines, whose X is 1)
  std::string fit_set;     ///< distal or all (empty without a fit)
  double hull_share{kUnset};  ///< of the fit set's matches, the share on convex-hull samples
  double snap_mm{kUnset}, snap_deg{kUnset};  ///< snap's displacement of the hand frame
  double backoff_mm{kUnset};  ///< refinement (c)'s back-off
  std::string reason_detail;  ///< e.g. clutter_at_start, cannot_back_out, rank_deficient
  std::string touch_link, touch_body;  ///< the first (link, obstacle) touch of a collision (commas as spaces)
  std::array<double, 7> pose{kUnset, kUnset, kUnset, kUnset, kUnset, kUnset, kUnset};  ///< final X_WH: p, q (w, x, y, z)
  std::vector<double> joints;  ///< every URDF joint where validation ended (after the controller, or at the
                               ///< refined pose for start_in_collision), in the grasp file's order
  // Version 3.
  /// Valid grasps: the controller's path (GraspFileEntry::path), from the refined configuration
  /// to `joints`, each entry one value per joint; empty for every other row (they need no re-check
  /// and would double the file).
  std::vector<std::vector<double>> path;
};

/// The CSV header line (without its newline).
std::string RawHeader();
/// One row as a CSV line (without its newline); numbers in shortest round-trip form.
std::string FormatRawRow(const RawRow& row);
/// What to do with a last line that lacks its newline (a writer killed mid-row): drop it (a
/// resumed bench redoes that job) or report it as an error (tables of a bench that is unfinished).
enum class CutTail { kDrop, kReport };

/// Every row of a raw-row file of any version. Throws std::runtime_error with file:line (and the
/// column) on a wrong header, field count, number, valid flag or reason, and on a cut-off last
/// line unless it is to be dropped.
std::vector<RawRow> ReadRawRows(const std::filesystem::path& file, int* version = nullptr,
                                CutTail cut_tail = CutTail::kDrop);

/// The version FormatRawRow writes (ReadRawRows' *version says which a file is).
constexpr int kRawRowsVersion = 3;

/// The identity of a job: hand, experiment, scene, method and run.
std::string JobKey(const std::string& hand, const std::string& experiment, const std::string& scene, const std::string& method,
                   int run);
std::string JobKey(const RawRow& row);

/// The rows of complete jobs only (as many rows as each carries in rows_in_run), in the order
/// given, skipping jobs whose key is already in `*seen`; the kept jobs' keys are added to it.
std::vector<RawRow> CompleteJobs(std::vector<RawRow> rows, std::set<std::string>* seen);

}  // namespace graspsynth
