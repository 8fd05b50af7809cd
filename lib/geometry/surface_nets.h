// Meshing a solid given by a signed distance function (negative inside), for the procedurally
// designed objects of the library: the result is the solid's outer surface only, closed, with no
// faces where the solid's parts meet.
#pragma once

#include <Eigen/Geometry>
#include <functional>

#include "geometry/mesh.h"

namespace graspsynth {

/// A signed distance (or any function with the same zero set and sign, Lipschitz near it).
using Sdf = std::function<double(const Eigen::Vector3d&)>;

/// Naive surface nets on a grid of `cell` spacing over `box` (padded by two cells): one vertex
/// per cell the surface crosses (the mean of its edge crossings, then projected onto the zero
/// set), one quad per crossed grid edge. The result is closed and outward-oriented; where an
/// ambiguous cell would make it non-manifold, the grid is shifted and the net rebuilt (up to 32
/// deterministic shifts; check the result with CleanMesh).
Mesh MeshSdf(const Sdf& sdf, const Eigen::AlignedBox3d& box, double cell);

}  // namespace graspsynth
