// The verifier's own triangle-surface queries (no code of the planner's geometry): the closest
// point of a closed triangle mesh to a point near it, with the feature it lies on and the
// outward normal there, and an inside test by ray parity. Points farther than the band given at
// construction are reported as far, which is all the verifier's contact search needs.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace graspsynth::verify {

/// A closed triangle mesh with outward-oriented faces, in its own frame.
class TriangleSurface {
 public:
  /// `band`: the largest distance ClosestNear must answer; `cell`: the spatial hash's cell size
  /// (0: no hash, for a surface used only for Inside).
  TriangleSurface(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles, double band, double cell);

  struct Closest {
    bool near{false};               ///< false: no surface point within the band
    double distance{0};             ///< unsigned distance to the surface
    Eigen::Vector3d point{0, 0, 0}; ///< the closest surface point
    Eigen::Vector3d normal{0, 0, 1};  ///< the outward unit normal there (in a normal cone at an edge or vertex)
    bool inside{false};             ///< the query point is inside the solid
    bool on_face{true};             ///< the closest point is inside a face (else on an edge or at a vertex)
    Eigen::Vector3d pseudo{0, 0, 1};  ///< the feature's pseudo-normal (a face's own normal on a face)
  };
  /// The closest surface point to p if one is within the band.
  Closest ClosestNear(const Eigen::Vector3d& p) const;

  /// Whether p is inside the closed surface (ray parity along a fixed irrational direction,
  /// repeated along a second direction when the first grazes an edge).
  bool Inside(const Eigen::Vector3d& p) const;

  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  const std::vector<Eigen::Vector3i>& triangles() const { return triangles_; }
  const Eigen::Vector3d& lower() const { return lower_; }
  const Eigen::Vector3d& upper() const { return upper_; }

 private:
  int64_t Key(const Eigen::Vector3i& c) const;
  Eigen::Vector3i Cell(const Eigen::Vector3d& p) const;
  int Crossings(const Eigen::Vector3d& p, const Eigen::Vector3d& d, bool* grazing) const;

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<Eigen::Vector3d> face_normals_;
  std::vector<Eigen::Vector3d> vertex_normals_;           ///< angle-weighted pseudo-normals
  std::vector<std::array<Eigen::Vector3d, 3>> edge_normals_;  ///< per triangle, edge k = (v_k, v_k+1)
  double band_, cell_;
  Eigen::Vector3d lower_, upper_;
  std::unordered_map<int64_t, std::vector<int>> grid_;
};

}  // namespace graspsynth::verify
