// The Bullet collision world: the object and the obstacles, ray queries and contact queries.
//
// The world is a const model built once per scene. Ray queries (`World::CastRay`,
// `World::IsInside`) are safe from any number of threads: they call Bullet's static
// `rayTestSingle` per body, never the shared `btCollisionWorld::rayTest` (Debian's Bullet is built
// without BT_THREADSAFE and that call races, SPEC §9). Contact queries need Bullet's dispatcher
// state, so each thread makes its own `ContactQuery` over the shared world (shapes are shared).
//
// Rays hit each body's outer surface (its exact primitive, or its triangle mesh through a BVH):
// exact distances. Contacts use each body's collision pieces (convex hulls or the primitive),
// about 50–100× faster than a triangle mesh; a body without pieces falls back to its mesh.
//
// Convex pieces of a concave surface lie outside it (up to several mm on a rippled statue), so
// "touching the pieces" is not "touching the body"; and pieces inscribed in a curved surface (their
// vertices on it) lie inside it between their vertices, so the surface may reach up to a body's
// `outside` beyond them (measured when the world is built, 0.2-0.3 mm on the bundled mugs), and
// every threshold below is taken that much farther out. Pieces are exact when their volumes add up to
// the surface's (to 1e-6; they contain it, so they are the body: a box, a T of two boxes). For any
// other body a
// contact query takes the pieces as a cheap outer bound and decides on the true surface: pieces
// farther than the query's reach mean nothing is near (they contain the surface, so their distance
// is a lower bound); pieces within `kExactBand` (2 mm) are re-queried against the body's triangle
// mesh, whose contacts are reported instead (exact points, normals and distances); a shape that
// penetrates the pieces but meets no triangle is either in the gap between pieces and surface
// (no contact) or wholly inside the body (a contact at the pieces' depth), told apart by an inside
// test of its deepest point. Farther than the band, the pieces' distance is reported: a lower bound.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/primitive.h"

namespace graspsynth {

/// The geometry of one rigid body, in its own frame B. Shared between worlds and threads.
struct BodyGeometry {
  std::string name;
  Mesh surface;                        ///< outer surface: rays, samples, inside tests
  std::optional<Primitive> primitive;  ///< set when the body is a built-in primitive
  std::vector<Mesh> convex_pieces;     ///< collision pieces (each used as its convex hull)
};

/// A body placed in the world.
struct WorldBody {
  std::shared_ptr<const BodyGeometry> geometry;
  Eigen::Isometry3d X_WB{Eigen::Isometry3d::Identity()};
  bool is_object{false};  ///< the object to grasp (else an obstacle)
};

/// Which bodies a query looks at.
enum class BodyFilter { kAll, kObstacles, kObject };

/// What a contact query measures against (see the file comment for bodies with inexact pieces).
enum class Against {
  kSurface,  ///< the true surface: every contact is a point on it, with the exact gap or depth
             ///< (a shape wholly inside the body but within 2 mm of its surface reads as a gap:
             ///< test touching with kSolid, then take the points with kSurface, as validation does)
  kSolid,    ///< the true solid, for touch tests and conservative steps: a shape clear of the pieces
             ///< gets their gap (a lower bound, however small); one with a point inside the body
             ///< touches it (reported at the pieces' depth and points, without finding where it
             ///< crosses the surface); only one in the pieces but not seen inside is queried against
             ///< the triangles (about 1 ms). What the controller and refinement need
  kPieces,   ///< the pieces only, an outer bound: the planner's cost uses it to reject a cylinder
             ///< that nears clutter (nothing valid is decided on it)
};

/// The closest hit of a ray.
struct RayHit {
  bool hit{false};
  double distance{0};                   ///< along the unit direction, m
  Eigen::Vector3d p_W{0, 0, 0};         ///< hit point
  Eigen::Vector3d n_W{0, 0, 0};         ///< surface normal at the hit, facing the ray's origin
  int body{-1};                         ///< index into the world's bodies
  bool from_inside{false};              ///< the origin was inside the body: the ray leaves it here (a
                                        ///< mesh), or it started in a primitive (distance 0, any reach)
};

/// Tunables of the collision world.
struct WorldParams {
  double collision_margin{1e-4};  ///< m; Bullet margin of convex pieces and cones (default 0.04 is far too big);
                                  ///< boxes and cylinders get 1 µm, since Bullet rounds their edges by it
};

/// A collision shape for a moving body (a hand link, a body being placed), built from
/// primitives and convex meshes.
/// Immutable once made; share it across threads.
class CollisionShape {
 public:
  explicit CollisionShape(const CollisionGeometry& geometry, const WorldParams& params = {});
  ~CollisionShape();
  CollisionShape(const CollisionShape&) = delete;
  CollisionShape& operator=(const CollisionShape&) = delete;
  bool empty() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

class World {
 public:
  explicit World(std::vector<WorldBody> bodies, const WorldParams& params = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  int num_bodies() const;
  const WorldBody& body(int i) const;
  /// Index of the object body, -1 if the world has none.
  int object_index() const;
  const WorldParams& params() const;

  /// The first hit along the unit direction `d` from `from` within `max_distance`. An origin inside
  /// a mesh body is seen only if the ray leaves that body within reach (use IsInside for points).
  /// Thread-safe.
  RayHit CastRay(const Eigen::Vector3d& from, const Eigen::Vector3d& d, double max_distance,
                 BodyFilter filter = BodyFilter::kAll) const;

  /// Whether p_W lies inside a body (of the filter): exact for primitives; for (closed, outward)
  /// meshes, the closest surface along each of three generic rays is an exit, majority vote.
  /// Thread-safe.
  bool IsInside(const Eigen::Vector3d& p_W, BodyFilter filter = BodyFilter::kAll) const;
  /// Whether p_W lies inside body i.
  bool IsInsideBody(int i, const Eigen::Vector3d& p_W) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Within this distance of a body's pieces, contacts are decided on its true surface (see above).
inline constexpr double kExactBand = 0.002;  // m

/// One contact point between a query shape (or body) and a world body.
struct Contact {
  int body{-1};                        ///< world body index
  Eigen::Vector3d p_body_W{0, 0, 0};   ///< closest point on the body
  Eigen::Vector3d p_shape_W{0, 0, 0};  ///< closest point on the query shape
  Eigen::Vector3d n_W{0, 0, 0};        ///< unit normal from the body toward the shape
  double distance{0};                  ///< signed: negative when penetrating, m; beyond kExactBand of a
                                       ///< body with inexact pieces, a lower bound (the pieces' distance)
};

/// Contact queries against a World. Not thread-safe: make one per thread (cheap; the shapes are
/// shared with the world).
class ContactQuery {
 public:
  explicit ContactQuery(const World& world);
  ~ContactQuery();
  ContactQuery(const ContactQuery&) = delete;
  ContactQuery& operator=(const ContactQuery&) = delete;

  /// Contacts of `shape` at pose X_WS with the bodies of the filter, for pairs closer than
  /// `max_distance` (0: touching or penetrating only), on each body's true surface (see above).
  std::vector<Contact> Contacts(const CollisionShape& shape, const Eigen::Isometry3d& X_WS,
                                BodyFilter filter = BodyFilter::kAll, double max_distance = 0.0,
                                Against against = Against::kSurface);
  /// The deepest penetration (>= 0) of the shape into any body of the filter; 0 when free.
  double MaxPenetration(const CollisionShape& shape, const Eigen::Isometry3d& X_WS, BodyFilter filter,
                        Against against = Against::kSurface);
  /// Contacts between two shapes at the given poses (neither needs to be in the world).
  std::vector<Contact> PairContacts(const CollisionShape& a, const Eigen::Isometry3d& X_WA, const CollisionShape& b,
                                    const Eigen::Isometry3d& X_WB, double max_distance = 0.0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsynth
