// Random clutter scenes (SPEC §6, scenes 4A–4D): the object at the origin and the nine obstacles
// (2 small mugs, 2 large mugs, 2 big boxes, a pitcher, a ketchup bottle, a dog statue) at random
// poses with their centres in a cube around it, rejection-sampled until no two bodies come closer
// than a clearance. The same options give the same YAML text, byte for byte.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace graspsynth {

struct RandomSceneOptions {
  std::string object{"B"};              ///< a paper letter (A–D) or a library object name
  uint64_t seed{1};
  double cube_size{0.5};                ///< m; obstacle centres are uniform in this cube
  double clearance{0.002};              ///< m; minimum gap between any two bodies' collision pieces
  int max_attempts{20000};              ///< per obstacle, before giving up
  std::filesystem::path objects_dir;    ///< the object library (scenes/objects)
  std::filesystem::path scene_dir;      ///< where the scene will live: written paths are relative to it
  std::filesystem::path hand;           ///< the hand sidecar the scene names
  std::string preshape;                 ///< empty: the hand's preshape for the object's class
  /// A mesh file of one's own as the object instead of a library one (`object` is then
  /// ignored): the scene names it by `mesh:` only (contacts on its triangle mesh), and obstacles
  /// are kept clear of its convex hull. A preshape must then be given.
  std::filesystem::path object_mesh;
};

/// The scene as YAML text. Throws std::runtime_error when the library files are missing or an
/// obstacle cannot be placed within max_attempts, std::invalid_argument for an unknown object, an
/// object mesh that does not read or has no volume, an object mesh without a preshape, a hand that
/// does not load, or a preshape (given, or the object's class default) the hand does not have.
std::string RandomSceneYaml(const RandomSceneOptions& options);

/// The seed of generated scene `index` of `object` in a benchmark with seed `base` (SplitMix64
/// of the three): scene k of object X is the same scene in every bench with that base seed.
uint64_t DerivedSceneSeed(uint64_t base, const std::string& object, int index);

/// The library name for a letter or a name ("B" → "mug_small"); empty when unknown.
std::string LibraryObjectName(const std::string& object);

/// The default preshape name for a library object ("mug_small" → "mug").
std::string DefaultPreshapeFor(const std::string& object_name);

}  // namespace graspsynth
