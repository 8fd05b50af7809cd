// Convex hulls through qhull (reentrant C API).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "geometry/mesh.h"

namespace graspsynth {

/// The 3-D convex hull of the points as a closed, outward-oriented triangle mesh (vertices are
/// the hull's own points only). Empty when the points are fewer than 4 or coplanar.
Mesh ConvexHull(const std::vector<Eigen::Vector3d>& points);

/// A convex polytope as half-spaces n·x <= d (n unit, outward).
struct HalfSpaces {
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  /// Whether x is inside (within `tolerance` outside any plane counts as inside).
  bool Contains(const Eigen::Vector3d& x, double tolerance = 0) const;
};

/// The hull's face planes (one per hull triangle).
HalfSpaces HullPlanes(const Mesh& hull);

}  // namespace graspsynth
