// Grasp tables (Berenson et al. 2007; the paper's §VII-D baseline; SPEC §5): offline, for the
// object alone and a hand, approach rays on a grid over the faces of the object's bounding box
// (pointing inward, aimed where they meet the object), rolls about each, every preshape of the
// hand, and standoffs backed off from the first contact; the grasping controller closes, and the
// force-closure grasps are the table, cached on disk (lib/io's grasp-table file) under a key of
// everything they depend on. Online, each table grasp is scored by the CylCM of the object sample
// where its approach ray meets the object, and the best `table_replay` are replayed in the scene
// with no snap and no refinement.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "io/grasp_table_file.h"
#include "methods/placement.h"
#include "params/params.h"
#include "scene/scene.h"

namespace graspsynth {

/// The default grasp-table cache: $GRASPSYNTH_CACHE, else $XDG_CACHE_HOME/graspsynth, else
/// ~/.cache/graspsynth.
std::filesystem::path DefaultTableCache();

/// A grasp table for one object and hand.
struct GraspTable {
  std::string key;   ///< hash of everything the table depends on
  int tried{0};      ///< candidate grasps closed offline
  std::vector<BaselineGrasp> grasps;  ///< those in force closure
};

/// The cache key of the table of the scene's object and hand under `params`: the object's
/// geometry, the hand's URDF, sidecar and preshapes, the parameters the build uses, and the one
/// preshape it is restricted to (`only_preshape`; empty: every preshape of the hand).
std::string GraspTableKey(const Scene& scene, const Params& params, const std::string& only_preshape = "");

/// Builds the table of the scene's object (alone, at the identity) and hand, on `threads`
/// threads; the result does not depend on the count. With `only_preshape`, that preshape's
/// grasps only (the like-for-like table of a planner that uses one preshape).
GraspTable BuildGraspTable(const Scene& scene, const Params& params, int threads, const std::string& only_preshape = "",
                           const Progress& progress = {});

/// The table from `cache_dir` when its key matches, else built and written there (atomically).
/// `*rebuilt` tells which.
GraspTable CachedGraspTable(const Scene& scene, const Params& params, const std::filesystem::path& cache_dir, int threads,
                            bool* rebuilt, const std::string& only_preshape = "", const Progress& progress = {});

/// The table as the cache file's record (link indices as names) and back; the conversion fails
/// (nullopt) when the file names a preshape or link the hand does not have.
GraspTableFile ToTableFile(const GraspTable& table, const Hand& hand);
std::optional<GraspTable> FromTableFile(const GraspTableFile& file, const Hand& hand);

/// The online ranking: each grasp's score is the CylCM of the object sample nearest to where
/// its approach ray (from H along +z) meets the object (0 when it misses); indices best first,
/// ties by table order.
std::vector<std::pair<int, double>> RankTable(const GraspTable& table, const World& world, const Eigen::Isometry3d& X_WO,
                                              const DirectedPoints& samples, const std::vector<double>& cylinder);

}  // namespace graspsynth
