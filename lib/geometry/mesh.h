// Triangle meshes and the checks every loaded mesh goes through.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/content_hash.h"

namespace graspsynth {

/// An indexed triangle mesh in its own frame. Triangles are counter-clockwise seen from outside
/// once `CleanMesh` has oriented a closed mesh.
struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;

  bool empty() const { return triangles.empty(); }
  /// Unit normal of triangle t by the right-hand rule (zero for a degenerate triangle).
  Eigen::Vector3d TriangleNormal(size_t t) const;
  double TriangleArea(size_t t) const;
  double Area() const;
  /// Signed volume by the divergence theorem; positive for a closed outward-oriented mesh.
  double SignedVolume() const;
  Eigen::AlignedBox3d Bounds() const;
  /// Applies X to every vertex.
  void Transform(const Eigen::Isometry3d& X);
  /// Appends another mesh's vertices and triangles.
  void Append(const Mesh& other);
};

/// What CleanMesh found and did.
struct MeshReport {
  int welded_vertices{0};       ///< vertices merged because they had the same position
  int degenerate_dropped{0};    ///< triangles dropped: repeated vertex or (near) zero area
  int boundary_edges{0};        ///< edges used by one triangle only
  int nonmanifold_edges{0};     ///< edges used by more than two triangles
  int misoriented_edges{0};     ///< edges whose two triangles traverse it the same way
  bool flipped{false};          ///< the whole mesh was inverted to face outward
  bool watertight() const { return boundary_edges == 0 && nonmanifold_edges == 0 && misoriented_edges == 0; }
};

/// Welds vertices at identical positions, drops degenerate triangles (area below
/// `min_area`, in m²), checks closedness, and inverts a closed mesh whose volume is negative.
MeshReport CleanMesh(Mesh* mesh, double min_area = 1e-14);

/// The generalised winding number of `mesh` about p (1 inside a closed outward mesh, 0 outside).
/// Exact and slow (every triangle); the reference for inside tests.
double WindingNumber(const Mesh& mesh, const Eigen::Vector3d& p);

/// Distance along the unit direction d from `origin` to the first triangle hit, by testing every
/// triangle (a reference for tests); negative when nothing is hit within max_distance.
double RayMeshBruteForce(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& d,
                         double max_distance);

/// The closest point to p on the triangle abc.
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

/// Distance from p to the closest point on the mesh (every triangle).
double DistanceToMesh(const Mesh& mesh, const Eigen::Vector3d& p);

/// Adds the mesh's vertices and triangles, bit for bit, to a content hash.
void HashMesh(ContentHash& hash, const Mesh& mesh);

}  // namespace graspsynth
