// One run on a scene (SPEC §1 `graspsynth run`): the scene's models (object samples, clearance
// maps, hand samples, the cost model), a method's proposal (lib/methods: GA, random sampling, a
// baseline), and the validation of what it proposes (refinement, the grasping controller,
// contacts, force closure) — the same validation for every method.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "io/grasp_file.h"
#include "methods/method.h"

namespace graspsynth {

/// Facts of the scene's models that reports and the grasp file state.
struct SceneFacts {
  int object_samples{0};
  int hand_samples{0};
  int eligible_samples{0};  ///< object samples whose CylCM exceeds the fixed cylinder's length
  long long rays{0};        ///< bundle rays of the clearance maps
  Eigen::Vector3d object_centroid{0, 0, 0};
  double object_max_radius{0};
  Eigen::VectorXd preshape_q;           ///< the scene's preshape
  std::vector<std::string> body_names;  ///< of the world's bodies, for reports
};

/// The facts of built models.
SceneFacts FactsOf(const Scene& scene, const SceneModels& models);

/// What helps explain a grasp's outcome beside its validation (which term of the cost failed to
/// predict it).
struct GraspDiagnostics {
  /// Of the fit set's hand samples at the planner's pose, the share whose nearest object sample is
  /// a convex-hull sample (fitting air across a concavity); NaN without a fit (baselines, X = 0).
  double hull_share{std::numeric_limits<double>::quiet_NaN()};
  double snap_mm{0};   ///< how far snap moved the hand frame's origin (mm)
  double snap_deg{0};  ///< and how far it turned it (degrees)
};

/// The diagnostics of a proposed grasp.
GraspDiagnostics Diagnose(const SceneModels& models, const ProposedGrasp& grasp);

/// Where a run's time went (seconds).
struct RunTimings {
  double sampling_s{0}, cylcm_s{0}, concm_s{0};  ///< the models (shared by a scene's runs)
  double cost_s{0};        ///< the method's search (or a baseline's building and placing)
  double snap_s{0};
  double validation_s{0};
  double total_s{0};       ///< the whole run (with the models when the run built them)
};

/// What one run gives.
struct RunResult {
  std::string method;
  Proposal proposal;                    ///< the method's ranked grasps, denominator and counters
  bool validated{false};                ///< false with validate = 0 (plan only)
  std::vector<Validation> validations;  ///< index-aligned with proposal.grasps when validated
  std::vector<GraspDiagnostics> diagnostics;  ///< index-aligned with proposal.grasps
  SceneFacts facts;
  RunTimings timings;
};

/// Plans grasps in a loaded scene with its hand and preshape by options.method, and validates
/// the proposal. Throws std::invalid_argument for an unknown method or one the scene cannot run.
RunResult RunMethod(const Scene& scene, const RunOptions& options);
/// The same with the scene's models already built (shared by many runs of one scene; the
/// result's total_s then excludes the models, whose times are in cylcm_s, concm_s, sampling_s).
RunResult RunMethod(const Scene& scene, const SceneModels& models, const RunOptions& options);

/// How many validated grasps had each reason, in SPEC §8's order (no_candidate counts the
/// missing candidates).
std::vector<std::pair<std::string, int>> ReasonCounts(const RunResult& result);

/// The grasp file (SPEC §8) of a run; `scene_path` as the user named the scene.
GraspFile MakeGraspFile(const Scene& scene, const std::string& scene_path, const RunOptions& options, const RunResult& result);

}  // namespace graspsynth
