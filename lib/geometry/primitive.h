// Built-in shape primitives: their exact surface (projection, normal, inside test) and their
// tessellation. Every primitive is centred at its frame's origin; axial shapes run along z.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.h"

namespace graspsynth {

enum class PrimitiveType { kBox, kCylinder, kSphere, kCapsule, kCone };

/// A primitive solid in its own frame P.
struct Primitive {
  PrimitiveType type{PrimitiveType::kBox};
  Eigen::Vector3d size{0, 0, 0};  ///< box: full extents along x, y, z (m)
  double radius{0};               ///< cylinder, sphere, capsule, cone (base) radius (m)
  double length{0};               ///< cylinder, cone: height; capsule: distance between the sphere centres

  static Primitive Box(const Eigen::Vector3d& size);
  static Primitive Cylinder(double radius, double length);
  static Primitive Sphere(double radius);
  static Primitive Capsule(double radius, double length);
  /// A cone with its base (radius) at z = -length/2 and its apex at z = +length/2.
  static Primitive Cone(double radius, double length);

  /// "box", "cylinder", "sphere", "capsule", "cone".
  std::string TypeName() const;
  /// Whether p_P (in the primitive's frame) is inside or on the surface.
  bool Contains(const Eigen::Vector3d& p_P) const;
  /// The closest surface point to p_P and the outward unit normal there.
  void ProjectToSurface(const Eigen::Vector3d& p_P, Eigen::Vector3d* surface_P, Eigen::Vector3d* n_P) const;
  /// Distance along the unit direction d_P from o_P to the first surface crossing at t >= 0
  /// (the exit point for an origin inside), exact; negative when the ray misses.
  double RayIntersect(const Eigen::Vector3d& o_P, const Eigen::Vector3d& d_P) const;
  /// The largest distance of any surface point from the origin.
  double BoundingRadius() const;
};

/// Parses "box" etc.; nullopt for anything else.
std::optional<PrimitiveType> PrimitiveTypeFromName(const std::string& name);

/// A closed, outward-oriented triangle mesh of the primitive whose edges are at most about
/// `max_edge` long on curved parts (flat faces use as few triangles as exactness allows).
Mesh Tessellate(const Primitive& primitive, double max_edge = 0.004);

/// A primitive placed in a body frame B.
struct PosedPrimitive {
  Primitive shape;
  Eigen::Isometry3d X_BP{Eigen::Isometry3d::Identity()};
};

/// Collision geometry of one rigid body (a hand link): primitives and convex meshes, each posed
/// in the body frame. Meshes are used through their convex hulls.
struct CollisionGeometry {
  std::vector<PosedPrimitive> primitives;
  std::vector<std::pair<Eigen::Isometry3d, Mesh>> convex_meshes;  ///< (X_BM, mesh in M)
  bool empty() const { return primitives.empty() && convex_meshes.empty(); }
};

}  // namespace graspsynth
