// One run on a scene (SPEC §1 `graspsynth run`): object samples, clearance maps, hand samples,
// the cost model, GA or random sampling, snap of the candidates to validate, and their validation
// (refinement, the grasping controller, contacts, force closure).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "planner/planner.h"
#include "scene/scene.h"
#include "validate/validate.h"

namespace graspsynth {

enum class Method { kGa, kRandom, kTable, kPrimitives };

/// Parses "ga" / "random" / "table" / "primitives"; false otherwise.
bool ParseMethod(const std::string& text, Method* method);
std::string MethodName(Method method);

struct RunOptions {
  Method method{Method::kGa};
  uint64_t seed{1};
  int threads{1};  ///< for the clearance maps and validation; results do not depend on it
  int validate{-1};  ///< how many of the top candidates to validate; -1: the method's share (SPEC §3), 0: none
  std::filesystem::path table_cache;  ///< where grasp tables are kept (method table)
};

/// The default grasp-table cache: $GRASPSYNTH_CACHE, else $XDG_CACHE_HOME/graspsynth, else
/// ~/.cache/graspsynth.
std::filesystem::path DefaultTableCache();

/// A candidate handed to validation: the planner's pose and cost, and the snapped pose.
struct PlannedGrasp {
  int rank{0};
  Candidate candidate;  ///< as the planner ranked it
  Hpo snapped;          ///< after snap: what validation receives (baselines: the placed pose)
  std::string preshape;  ///< the preshape it closes from (the scene's for the GA and random sampling)
  Eigen::VectorXd q0;    ///< that preshape's configuration
  std::string rule;      ///< baselines: the rule or table entry that made it
  double score{0};       ///< table: its CylCM score
  bool validated{false};
  Validation validation;  ///< when validated
};

struct RunResult {
  std::vector<PlannedGrasp> grasps;  ///< the top candidates with finite cost, ranked
  int to_validate{0};                ///< how many the run validates (16 for the GA); missing ones are no_candidate
  bool validated{false};             ///< whether the grasps were validated (not with validate = 0)
  int seeds{0};
  int eligible_samples{0};  ///< object samples whose CylCM exceeds the fixed cylinder's length
  int generations{0};
  bool hit_generation_cap{false};
  long long evaluations{0};
  long long rays{0};
  double best_cost{0};
  double median_cost{0};  ///< of the finite costs of the final population / ranking
  int object_samples{0};
  int hand_samples{0};
  Eigen::Vector3d object_centroid{0, 0, 0};
  double object_max_radius{0};
  Eigen::VectorXd preshape_q;
  std::vector<std::string> body_names;  ///< of the world's bodies, for reports
  std::string baseline_summary;         ///< table / primitives: what was built or generated
  struct Timings {
    double sampling_s{0}, cylcm_s{0}, concm_s{0}, cost_s{0}, snap_s{0}, validation_s{0}, total_s{0};
  } timings;
};

/// The per-scene models a run needs, built once and shared by any number of runs of the scene.
struct SceneModels {
  std::unique_ptr<World> world;
  ObjectSamples samples;            ///< O_dp in world coordinates
  Eigen::VectorXd preshape_q;       ///< every URDF dof at the scene's preshape
  ClearanceMaps maps;               ///< over samples.combined
  std::unique_ptr<CostModel> cost;  ///< over samples.combined with the hand samples at the preshape
  Eigen::Vector3d object_centroid{0, 0, 0};  ///< mean of the object's surface samples (area-uniform)
  double object_max_radius{0};               ///< farthest surface vertex from the centroid
  std::unique_ptr<Validator> validator;      ///< refinement, controller, contacts, force closure
  double sampling_seconds{0};       ///< world, object and hand samples (the maps time themselves)
};

/// Builds the models of a loaded scene (clearance maps on `threads` threads; the results do not
/// depend on the count). Throws std::invalid_argument if the preshape is not the hand's.
SceneModels PrepareScene(const Scene& scene, int threads);

/// `count` seeds (paper Eq. 1) from the scene's samples and CylCM.
std::vector<Hpo> SceneSeeds(const Scene& scene, const SceneModels& models, int count, Rng& rng);

/// Validates grasps (refined or not) on `threads` threads, each with its own contact query; the
/// results are in the order given and do not depend on the thread count.
std::vector<Validation> ValidateAll(const SceneModels& models, const std::vector<Eigen::Isometry3d>& X_WH,
                                    const std::vector<Eigen::VectorXd>& q0, bool refine, int threads);

/// Plans grasps in a loaded scene with its hand and preshape, and validates the top candidates.
RunResult RunPlanner(const Scene& scene, const RunOptions& options);
/// The same with the scene's models already built (shared by many runs of one scene; the
/// result's total_s then excludes the models, whose times are in cylcm_s, concm_s, sampling_s).
RunResult RunPlanner(const Scene& scene, const SceneModels& models, const RunOptions& options);

/// How many validated grasps had each reason, in SPEC §8's order (no_candidate counts the
/// missing candidates).
std::vector<std::pair<std::string, int>> ReasonCounts(const RunResult& result);

}  // namespace graspsynth
