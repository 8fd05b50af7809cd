// The project's own object library (SPEC §6): the paper's objects A–D and the obstacles, built
// procedurally and deterministically. `graspsynth_make_objects` writes them to scenes/objects/;
// the committed files are what scenes load.
//
// Object frames: z up; mugs, the pitcher and the bottle have their body's axis on z and their
// origin at mid-height; the other objects are centred on their bounding box.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/primitive.h"

namespace graspsynth {

/// One library object: its outer surface, its convex collision pieces and its primitive
/// decomposition (for the shape-primitives baseline), all in the object frame.
struct ObjectDesign {
  std::string name;         ///< file stem, e.g. "mug_small"
  std::string label;        ///< the paper's letter for A–D, else empty
  std::string description;  ///< one line, with the main dimensions
  Mesh surface;             ///< closed outer surface (no faces inside the solid)
  std::vector<Mesh> convex_pieces;           ///< each a convex hull; together they approximate the solid
  std::vector<PosedPrimitive> primitives;    ///< boxes, cylinders, spheres, cones
};

/// Every object of the library, in a fixed order: t_shape (A), mug_small (B), mug_large (C),
/// dog_statue (D), box_big_1, box_big_2, pitcher, ketchup.
std::vector<ObjectDesign> BuildObjectLibrary();

/// The library as files: (file name, contents) for NAME.obj (outer surface), NAME_pieces.obj
/// (convex collision pieces, one OBJ object each) and NAME_primitives.yaml (primitive
/// decomposition) of every object. Deterministic: the same bytes on every run.
std::vector<std::pair<std::string, std::string>> ObjectLibraryFiles(const std::vector<ObjectDesign>& library);

}  // namespace graspsynth
