// The const per-scene models every method shares (STYLE: a const model apart from per-run
// state): the collision world, the object samples, the clearance maps, the cost model and the
// validator. Built once per scene, shared by any number of runs and threads.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "core/progress.h"
#include "planner/planner.h"
#include "scene/scene.h"
#include "validate/validate.h"

namespace graspsynth {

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

/// `count` seeds of a two-handed pair (paper §VI, DrawPairSeeds) at the preshape's width;
/// `pairs` receives how many sample pairs were eligible.
std::vector<Hpo> PairSeeds(const Scene& scene, const SceneModels& models, int count, Rng& rng, long long* pairs = nullptr);

/// Validates grasps (refined or not) on `threads` threads, each with its own contact query; the
/// results are in the order given and do not depend on the thread count. An empty `q0` closes
/// every grasp from the scene's preshape.
std::vector<Validation> ValidateAll(const SceneModels& models, const std::vector<Eigen::Isometry3d>& X_WH,
                                    const std::vector<Eigen::VectorXd>& q0, bool refine, int threads,
                                    const Progress& progress = {});

}  // namespace graspsynth
