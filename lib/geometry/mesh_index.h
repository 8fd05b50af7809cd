// Exact closest-point queries on a triangle mesh through an axis-aligned bounding-box tree:
// where a hand contact lies on the object's surface and the surface normal there (SPEC §4: the
// contact normal comes from the object's mesh, not from the collision engine's manifold).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "geometry/mesh.h"

namespace graspsynth {

class MeshIndex {
 public:
  /// Indexes `mesh` (copied). The mesh must not be empty.
  explicit MeshIndex(Mesh mesh);

  struct Closest {
    Eigen::Vector3d point{0, 0, 0};  ///< the closest point on the surface
    int triangle{-1};                ///< the triangle it lies on
    double distance{0};              ///< |p − point|
  };
  /// The closest surface point to p (ties: the lowest triangle index). Exact.
  Closest ClosestPoint(const Eigen::Vector3d& p) const;

  const Mesh& mesh() const { return mesh_; }

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int left{-1}, right{-1};  ///< children, or -1 for a leaf
    int begin{0}, end{0};     ///< the leaf's range in order_
  };
  int Build(int begin, int end);
  void Search(int node, const Eigen::Vector3d& p, Closest* best, double* best_sq) const;

  Mesh mesh_;
  std::vector<int> order_;  ///< triangle indices, grouped by leaf
  std::vector<Eigen::Vector3d> centroids_;
  std::vector<Node> nodes_;
};

}  // namespace graspsynth
