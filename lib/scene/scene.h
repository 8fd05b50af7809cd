// Scenes (SPEC §2): the object, the obstacles, an optional support plane, the hand and preshape,
// and parameter overrides, read strictly from YAML; and the Bullet world built from them.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "hand/hand.h"
#include "params/params.h"
#include "geometry/sampling.h"
#include "world/world.h"

namespace graspsynth {

/// One body of a scene, as loaded.
struct SceneBody {
  std::string name;
  std::shared_ptr<const BodyGeometry> geometry;
  Eigen::Isometry3d X_WB{Eigen::Isometry3d::Identity()};
  std::filesystem::path mesh;           ///< surface mesh file (empty for a primitive)
  double scale{1.0};                    ///< applied to the mesh, the pieces and the decomposition
  std::filesystem::path collision;      ///< convex pieces file (empty: none)
  std::vector<PosedPrimitive> decomposition;  ///< primitive decomposition, in the body frame
};

/// A loaded scene with everything it refers to.
struct Scene {
  std::filesystem::path path;
  SceneBody object;
  std::vector<SceneBody> obstacles;
  std::optional<Hand> hand;  ///< loaded from the scene's `hand` sidecar
  std::string preshape;
  Params params;  ///< defaults, then the params file given to LoadScene, then the scene's `params:`
  /// `robot_base`: the robot's base frame in the world, when the scene gives one; exports for
  /// motion planners state grasps in it (else in the world frame). Not part of SceneDigest.
  std::optional<Eigen::Isometry3d> X_W_base;
};

/// Loads and checks a scene and the hand and preshape it names (the preshape must exist and be
/// admissible). Problems go to `diagnostics`; nullopt on any error.
std::optional<Scene> LoadScene(const std::filesystem::path& path, const Params& base, Diagnostics& diagnostics);

/// Reads a primitive description ({type: box, size: [...]}, {type: cylinder, radius, length},
/// {type: sphere, radius}, {type: capsule, radius, length}, {type: cone, radius, length}).
std::optional<Primitive> ReadPrimitive(YamlMap& map);

/// Loads a primitive decomposition file ({primitives: [{type, ..., pose}, ...]}).
std::vector<PosedPrimitive> LoadDecomposition(const std::filesystem::path& path, double scale, Diagnostics& diagnostics);

/// The collision world of the scene: the object (index 0) then the obstacles in file order.
std::unique_ptr<World> MakeWorld(const Scene& scene, const WorldParams& params = {});

/// The object samples O_dp of the scene's object (SPEC §2), in world coordinates: surface
/// samples (exact normals for primitives) and hull samples, at params.sampling.object_spacing.
ObjectSamples SampleSceneObject(const Scene& scene);

/// A fingerprint of what the scene places in the world (16 hex digits): every body's name, pose
/// and surface, bit for bit. Two loads of one scene agree wherever its files are; a scene with
/// another seed, clutter or object differs. The grasp file records it, so that tools reading a
/// grasp file (export, verify) can tell it belongs to the scene they are given.
std::string SceneDigest(const Scene& scene);

/// A short human-readable summary (what `check -v` prints).
std::string SceneSummary(const Scene& scene);

}  // namespace graspsynth
