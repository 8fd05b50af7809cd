#include "world/world.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace graspsynth {
namespace {

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d FromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.rotation();
  btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  return btTransform(basis, ToBt(X.translation()));
}

// Owns every Bullet object a shape needs (children, triangle storage).
struct ShapeStore {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;

  template <typename T, typename... Args>
  T* Make(Args&&... args) {
    auto shape = std::make_unique<T>(std::forward<Args>(args)...);
    T* raw = shape.get();
    shapes.push_back(std::move(shape));
    return raw;
  }
};

constexpr double kSharpMargin = 1e-6;  // m; boxes' and cylinders' Bullet margin (see MakePrimitive)

// An exact Bullet primitive (axial shapes along z, centred like graspsynth's).
btCollisionShape* MakePrimitive(const Primitive& p, double margin, ShapeStore& store) {
  btCollisionShape* shape = nullptr;
  switch (p.type) {
    case PrimitiveType::kBox: shape = store.Make<btBoxShape>(ToBt(0.5 * p.size)); break;
    case PrimitiveType::kCylinder:
      shape = store.Make<btCylinderShapeZ>(btVector3(p.radius, p.radius, 0.5 * p.length));
      break;
    case PrimitiveType::kSphere: return store.Make<btSphereShape>(p.radius);    // margin = radius
    case PrimitiveType::kCapsule: return store.Make<btCapsuleShapeZ>(p.radius, p.length);
    case PrimitiveType::kCone: shape = store.Make<btConeShapeZ>(p.radius, p.length); break;
  }
  // Box and cylinder keep their outer extents with the margin inside them, but Bullet then rounds
  // their edges and corners by the margin's radius: a box corner 0.1 mm rounded misses 0.073 mm of
  // penetration (the independent verifier found links sunk that far into clutter unseen). Their
  // margin is therefore all but zero (exact to 1 µm, and GJK is robust at this size in double
  // precision); the cone's margin inflates it (conservative), so it keeps the small one.
  if (p.type == PrimitiveType::kCone) shape->setMargin(std::min(margin, 0.25 * std::max(p.radius, p.size.minCoeff())));
  else shape->setMargin(kSharpMargin);
  return shape;
}

btCollisionShape* MakeHull(const Mesh& mesh, double margin, ShapeStore& store) {
  auto* hull = store.Make<btConvexHullShape>();
  for (const Eigen::Vector3d& v : mesh.vertices) hull->addPoint(ToBt(v), false);
  hull->setMargin(margin);
  hull->recalcLocalAabb();
  return hull;
}

btCollisionShape* MakeTriangleMesh(const Mesh& mesh, ShapeStore& store) {
  // Four-component vertices keep double precision in a double build.
  auto triangles = std::make_unique<btTriangleMesh>(true, true);
  for (const Eigen::Vector3i& f : mesh.triangles) {
    triangles->addTriangle(ToBt(mesh.vertices[f[0]]), ToBt(mesh.vertices[f[1]]), ToBt(mesh.vertices[f[2]]), false);
  }
  auto* shape = store.Make<btBvhTriangleMeshShape>(triangles.get(), true, true);
  store.meshes.push_back(std::move(triangles));
  return shape;
}

// The closest hit, remembering which triangle of a mesh it was (to tell entries from exits).
struct ClosestTriangleCallback : btCollisionWorld::ClosestRayResultCallback {
  using ClosestRayResultCallback::ClosestRayResultCallback;
  int triangle{-1};
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& result, bool normal_in_world) override {
    triangle = result.m_localShapeInfo ? result.m_localShapeInfo->m_triangleIndex : -1;
    return ClosestRayResultCallback::addSingleResult(result, normal_in_world);
  }
};

bool Selected(BodyFilter filter, bool is_object) {
  return filter == BodyFilter::kAll || (filter == BodyFilter::kObject) == is_object;
}

// Slab test of the segment [from, from + d * max_distance] against an AABB.
bool SegmentHitsBox(const Eigen::Vector3d& from, const Eigen::Vector3d& d, double max_distance,
                    const Eigen::AlignedBox3d& box) {
  double t0 = 0, t1 = max_distance;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-300) {
      if (from[a] < box.min()[a] || from[a] > box.max()[a]) return false;
      continue;
    }
    double ta = (box.min()[a] - from[a]) / d[a], tb = (box.max()[a] - from[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

// ---- CollisionShape ----

struct CollisionShape::Impl {
  ShapeStore store;
  btCollisionShape* root{nullptr};
};

CollisionShape::CollisionShape(const CollisionGeometry& geometry, const WorldParams& params)
    : impl_(std::make_unique<Impl>()) {
  auto* compound = impl_->store.Make<btCompoundShape>();
  for (const PosedPrimitive& p : geometry.primitives) {
    compound->addChildShape(ToBt(p.X_BP), MakePrimitive(p.shape, params.collision_margin, impl_->store));
  }
  for (const auto& [X_BM, mesh] : geometry.convex_meshes) {
    compound->addChildShape(ToBt(X_BM), MakeHull(mesh, params.collision_margin, impl_->store));
  }
  impl_->root = compound;
}

CollisionShape::~CollisionShape() = default;

bool CollisionShape::empty() const {
  return static_cast<const btCompoundShape*>(impl_->root)->getNumChildShapes() == 0;
}

// ---- World ----

struct World::Impl {
  std::vector<WorldBody> bodies;
  WorldParams params;
  ShapeStore store;
  std::vector<btCollisionShape*> ray_shapes;      // per body: exact surface
  std::vector<btCollisionShape*> contact_shapes;  // per body: pieces / primitive / mesh fallback
  std::vector<std::unique_ptr<btCollisionObject>> ray_objects;
  std::vector<btTransform> transforms;
  std::vector<Eigen::AlignedBox3d> world_boxes;  // surface AABB in world, slightly padded
  std::vector<bool> refine;  // per body: contacts near its pieces are decided on its triangle mesh
  // Per body: how far its surface reaches outside its pieces (pieces inscribed in a curved
  // surface, vertices on it, lie inside it between their vertices), so that a gap to the pieces
  // larger than this is a gap to the surface. 0 for exact pieces and primitives.
  std::vector<double> outside;
  double max_outside{0};
  int object{-1};
};

namespace {

// How far the surface reaches outside the union of the convex pieces: the largest, over its
// vertices, edge midpoints and triangle centroids, of the distance to the nearest piece (each
// piece's distance bounded below by its farthest face plane), with a quarter added for points
// between those, and 1 µm.
double SurfaceOutsidePieces(const Mesh& surface, const std::vector<Mesh>& pieces) {
  struct Plane {
    Eigen::Vector3d n;
    double d;
  };
  std::vector<std::vector<Plane>> planes;
  for (const Mesh& piece : pieces) {
    std::vector<Plane> p;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& v : piece.vertices) centre += v;
    centre /= std::max<size_t>(1, piece.vertices.size());
    for (const Eigen::Vector3i& t : piece.triangles) {
      Eigen::Vector3d n = (piece.vertices[t[1]] - piece.vertices[t[0]]).cross(piece.vertices[t[2]] - piece.vertices[t[0]]);
      if (n.norm() < 1e-15) continue;
      n.normalize();
      double d = n.dot(piece.vertices[t[0]]);
      if (n.dot(centre) > d) n = -n, d = -d;  // outward
      p.push_back({n, d});
    }
    planes.push_back(std::move(p));
  }
  // The piece that held the last point is tried first: neighbouring points lie in or next to the
  // same piece, and a small first bound cuts every other piece short at its first far plane.
  size_t last = 0;
  auto outside = [&](const Eigen::Vector3d& x) {
    double best = std::numeric_limits<double>::infinity();
    const size_t first = last;
    for (size_t k = 0; k < planes.size(); ++k) {
      const size_t i = (first + k) % planes.size();
      double d = -std::numeric_limits<double>::infinity();
      for (const Plane& plane : planes[i]) {
        d = std::max(d, plane.n.dot(x) - plane.d);
        if (d >= best) break;
      }
      if (d < best) best = d, last = i;
      if (best <= 0) return 0.0;
    }
    return best;
  };
  double worst = 0;
  for (const Eigen::Vector3i& t : surface.triangles) {
    const Eigen::Vector3d& a = surface.vertices[t[0]];
    const Eigen::Vector3d& b = surface.vertices[t[1]];
    const Eigen::Vector3d& c = surface.vertices[t[2]];
    for (const Eigen::Vector3d& x : {a, Eigen::Vector3d(0.5 * (a + b)), Eigen::Vector3d(0.5 * (b + c)),
                                     Eigen::Vector3d(0.5 * (c + a)), Eigen::Vector3d((a + b + c) / 3.0)})
      worst = std::max(worst, outside(x));
  }
  return worst > 0 ? 1.25 * worst + 1e-6 : 0.0;
}

}  // namespace

World::World(std::vector<WorldBody> bodies, const WorldParams& params) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.bodies = std::move(bodies);
  w.params = params;
  // Bodies that share a geometry (a clutter scene's copies of one mesh) share its Bullet shapes:
  // a shape is in its body's frame, and building a mesh's BVH is most of a world's cost.
  struct Shapes {
    btCollisionShape* ray{nullptr};
    btCollisionShape* contact{nullptr};
    bool refine{false};
    double outside{0};
  };
  std::map<const BodyGeometry*, Shapes> built;
  for (size_t i = 0; i < w.bodies.size(); ++i) {
    const WorldBody& body = w.bodies[i];
    const BodyGeometry& g = *body.geometry;
    if (body.is_object) {
      if (w.object >= 0) throw std::invalid_argument("World: more than one object body");
      w.object = static_cast<int>(i);
    }
    btCollisionShape* ray_shape = nullptr;
    btCollisionShape* contact_shape = nullptr;
    bool refine = false;
    double outside = 0;
    if (auto it = built.find(&g); it != built.end()) {
      ray_shape = it->second.ray;
      contact_shape = it->second.contact;
      refine = it->second.refine;
      outside = it->second.outside;
    } else if (g.primitive) {
      ray_shape = contact_shape = MakePrimitive(*g.primitive, params.collision_margin, w.store);
    } else {
      ray_shape = MakeTriangleMesh(g.surface, w.store);
      if (g.convex_pieces.empty()) {
        contact_shape = ray_shape;
      } else {
        auto* compound = w.store.Make<btCompoundShape>();
        for (const Mesh& piece : g.convex_pieces) {
          compound->addChildShape(btTransform::getIdentity(), MakeHull(piece, params.collision_margin, w.store));
        }
        contact_shape = compound;
        // Pieces that contain the surface and add up to its volume are the body; any others
        // (overlapping, or bulging over a concave surface) are only an outer bound.
        double pieces_volume = 0;
        for (const Mesh& piece : g.convex_pieces) pieces_volume += std::abs(piece.SignedVolume());
        const double volume = std::abs(g.surface.SignedVolume());
        refine = !(std::abs(pieces_volume - volume) <= 1e-6 * volume);
        if (refine) outside = SurfaceOutsidePieces(g.surface, g.convex_pieces);
      }
    }
    built[&g] = {ray_shape, contact_shape, refine, outside};
    w.refine.push_back(refine);
    w.outside.push_back(outside);
    w.max_outside = std::max(w.max_outside, outside);
    w.ray_shapes.push_back(ray_shape);
    w.contact_shapes.push_back(contact_shape);
    w.transforms.push_back(ToBt(body.X_WB));
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(ray_shape);
    object->setWorldTransform(w.transforms.back());
    object->setUserIndex(static_cast<int>(i));
    w.ray_objects.push_back(std::move(object));

    const Mesh tessellated = g.primitive ? Tessellate(*g.primitive) : Mesh();
    const Mesh& surface = g.primitive ? tessellated : g.surface;
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& v : surface.vertices) box.extend(body.X_WB * v);
    if (g.primitive) {
      // The tessellation lies inside curved surfaces; pad by the chord error bound.
      box.extend(box.min() - Eigen::Vector3d::Constant(0.002));
      box.extend(box.max() + Eigen::Vector3d::Constant(0.002));
    }
    box.extend(box.min() - Eigen::Vector3d::Constant(1e-6));
    box.extend(box.max() + Eigen::Vector3d::Constant(1e-6));
    w.world_boxes.push_back(box);
  }
}

World::~World() = default;

int World::num_bodies() const { return static_cast<int>(impl_->bodies.size()); }
const WorldBody& World::body(int i) const { return impl_->bodies.at(i); }
int World::object_index() const { return impl_->object; }
const WorldParams& World::params() const { return impl_->params; }

RayHit World::CastRay(const Eigen::Vector3d& from, const Eigen::Vector3d& d, double max_distance,
                      BodyFilter filter) const {
  const Impl& w = *impl_;
  RayHit best;
  double best_distance = max_distance;
  const btVector3 from_bt = ToBt(from);
  for (size_t i = 0; i < w.bodies.size(); ++i) {
    if (!Selected(filter, w.bodies[i].is_object)) continue;
    if (!SegmentHitsBox(from, d, best_distance, w.world_boxes[i])) continue;
    if (const auto& primitive = w.bodies[i].geometry->primitive) {
      // Primitives are intersected exactly here (Bullet's convex cast stops about 1 µm early).
      const Eigen::Isometry3d& X_WB = w.bodies[i].X_WB;
      const Eigen::Vector3d o_B = X_WB.inverse() * from, d_B = X_WB.linear().transpose() * d;
      const double t = primitive->RayIntersect(o_B, d_B);
      if (primitive->Contains(o_B) && t >= 0) {
        // Starting inside a primitive: reported at once, whatever the reach.
        best = {true, 0.0, from, -d, static_cast<int>(i), true};
        break;
      }
      if (t < 0 || t > best_distance) continue;
      Eigen::Vector3d surface_B, n_B;
      primitive->ProjectToSurface(o_B + t * d_B, &surface_B, &n_B);
      best_distance = t;
      best = {true, t, from + d * t, X_WB.linear() * (n_B.dot(d_B) > 0 ? -n_B : n_B), static_cast<int>(i),
              primitive->Contains(o_B)};
      continue;
    }
    const btVector3 to_bt = ToBt(from + d * best_distance);
    ClosestTriangleCallback callback(from_bt, to_bt);
    btTransform from_t(btMatrix3x3::getIdentity(), from_bt), to_t(btMatrix3x3::getIdentity(), to_bt);
    btCollisionWorld::rayTestSingle(from_t, to_t, w.ray_objects[i].get(), w.ray_shapes[i], w.transforms[i], callback);
    if (!callback.hasHit()) continue;
    const double distance = callback.m_closestHitFraction * best_distance;
    if (distance > best_distance) continue;
    best_distance = distance;
    best.hit = true;
    best.distance = distance;
    best.p_W = from + d * distance;
    best.n_W = FromBt(callback.m_hitNormalWorld).normalized();
    best.body = static_cast<int>(i);
    // Leaving through a triangle whose outward normal points along the ray: the origin was inside.
    const Mesh& surface = w.bodies[i].geometry->surface;
    best.from_inside = callback.triangle >= 0 && callback.triangle < static_cast<int>(surface.triangles.size()) &&
                       (w.bodies[i].X_WB.linear() * surface.TriangleNormal(callback.triangle)).dot(d) > 0;
  }
  return best;
}

bool World::IsInsideBody(int i, const Eigen::Vector3d& p_W) const {
  const Impl& w = *impl_;
  const WorldBody& body = w.bodies.at(i);
  if (!w.world_boxes[i].contains(p_W)) return false;
  const Eigen::Vector3d p_B = body.X_WB.inverse() * p_W;
  if (body.geometry->primitive) return body.geometry->primitive->Contains(p_B);
  // From inside a closed outward mesh the first surface a ray meets is an exit (the triangle's
  // outward normal points along the ray). Only the closest hit matters, so a ray through an edge
  // or a vertex (two or three triangles) still counts once. Majority of three generic directions.
  static const Eigen::Vector3d kDirections[3] = {Eigen::Vector3d(0.3123, 0.8417, 0.4404).normalized(),
                                                 Eigen::Vector3d(-0.7301, 0.1937, 0.6553).normalized(),
                                                 Eigen::Vector3d(0.2287, -0.5789, -0.7827).normalized()};
  const Eigen::AlignedBox3d& box = w.world_boxes[i];
  const Mesh& surface = body.geometry->surface;
  int votes = 0, cast = 0;
  for (const Eigen::Vector3d& d : kDirections) {
    // Two agreeing votes decide.
    if (votes == 2 || cast - votes == 2) break;
    ++cast;
    // Only as far as the body's box: the segment's own box, and so the BVH traversal, stays small.
    double reach = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) reach = std::min(reach, ((d[a] > 0 ? box.max()[a] : box.min()[a]) - p_W[a]) / d[a]);
    reach += 1e-6;
    const btVector3 from_bt = ToBt(p_W), to_bt = ToBt(p_W + reach * d);
    ClosestTriangleCallback callback(from_bt, to_bt);
    btTransform from_t(btMatrix3x3::getIdentity(), from_bt), to_t(btMatrix3x3::getIdentity(), to_bt);
    btCollisionWorld::rayTestSingle(from_t, to_t, w.ray_objects[i].get(), w.ray_shapes[i], w.transforms[i], callback);
    if (!callback.hasHit() || callback.triangle < 0 || callback.triangle >= static_cast<int>(surface.triangles.size())) continue;
    votes += (body.X_WB.linear() * surface.TriangleNormal(callback.triangle)).dot(d) > 0;
  }
  return votes >= 2;
}

bool World::IsInside(const Eigen::Vector3d& p_W, BodyFilter filter) const {
  for (int i = 0; i < num_bodies(); ++i) {
    if (Selected(filter, impl_->bodies[i].is_object) && IsInsideBody(i, p_W)) return true;
  }
  return false;
}

// ---- ContactQuery ----

struct ContactQuery::Impl {
  const World& world;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld collision_world{&dispatcher, &broadphase, &configuration};
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::unique_ptr<btCollisionObject>> surfaces;  // per body: its triangle mesh, when refined
  btCollisionObject probe;

  explicit Impl(const World& w) : world(w) {
    // Box–box pairs through GJK like every other convex pair: Bullet's dedicated box–box
    // algorithm ignores the distance threshold of contact queries.
    dispatcher.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
                                           configuration.getCollisionAlgorithmCreateFunc(CONVEX_SHAPE_PROXYTYPE,
                                                                                         CONVEX_SHAPE_PROXYTYPE));
    const World::Impl& wi = w.impl();
    for (size_t i = 0; i < wi.bodies.size(); ++i) {
      auto object = std::make_unique<btCollisionObject>();
      object->setCollisionShape(wi.contact_shapes[i]);
      object->setWorldTransform(wi.transforms[i]);
      object->setUserIndex(static_cast<int>(i));
      collision_world.addCollisionObject(object.get());
      objects.push_back(std::move(object));
      std::unique_ptr<btCollisionObject> surface;
      if (wi.refine[i]) {
        // Not in the collision world: queried pairwise only.
        surface = std::make_unique<btCollisionObject>();
        surface->setCollisionShape(wi.ray_shapes[i]);
        surface->setWorldTransform(wi.transforms[i]);
        surface->setUserIndex(static_cast<int>(i));
      }
      surfaces.push_back(std::move(surface));
    }
    probe.setUserIndex(-1);
    collision_world.updateAabbs();
  }
};

namespace {

// Collects manifold points between `self` and world bodies of a filter.
struct Collector : btCollisionWorld::ContactResultCallback {
  const btCollisionObject* self;
  const World& world;
  BodyFilter filter;
  int only_body;  // -1: any body of the filter
  std::vector<Contact> contacts;

  Collector(const btCollisionObject* s, const World& w, BodyFilter f, int only, double max_distance)
      : self(s), world(w), filter(f), only_body(only) {
    m_closestDistanceThreshold = max_distance;
  }

  bool needsCollision(btBroadphaseProxy* proxy) const override {
    const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    const int index = object->getUserIndex();
    if (object == self || index < 0) return false;
    if (only_body >= 0) return index == only_body;
    return Selected(filter, world.body(index).is_object);
  }

  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    const bool self_is_a = a->getCollisionObject() == self;
    const btCollisionObject* other = self_is_a ? b->getCollisionObject() : a->getCollisionObject();
    Contact c;
    c.body = other->getUserIndex();
    c.distance = cp.getDistance();
    // m_normalWorldOnB points from B toward A.
    const Eigen::Vector3d n_on_b = FromBt(cp.m_normalWorldOnB);
    if (self_is_a) {
      c.p_shape_W = FromBt(cp.getPositionWorldOnA());
      c.p_body_W = FromBt(cp.getPositionWorldOnB());
      c.n_W = n_on_b;
    } else {
      c.p_shape_W = FromBt(cp.getPositionWorldOnB());
      c.p_body_W = FromBt(cp.getPositionWorldOnA());
      c.n_W = -n_on_b;
    }
    contacts.push_back(c);
    return 0;
  }
};

}  // namespace

ContactQuery::ContactQuery(const World& world) : impl_(std::make_unique<Impl>(world)) {}
ContactQuery::~ContactQuery() = default;

std::vector<Contact> ContactQuery::Contacts(const CollisionShape& shape, const Eigen::Isometry3d& X_WS,
                                            BodyFilter filter, double max_distance, Against against) {
  Impl& q = *impl_;
  q.probe.setCollisionShape(shape.impl().root);
  q.probe.setWorldTransform(ToBt(X_WS));
  // Our own broadphase over the (few) bodies: Bullet's contactTest culls by the unexpanded AABB,
  // which would drop pairs within max_distance that do not yet overlap.
  btVector3 lo, hi;
  shape.impl().root->getAabb(q.probe.getWorldTransform(), lo, hi);
  const double reach = max_distance + q.world.impl().max_outside;
  const btVector3 pad(reach, reach, reach);
  lo -= pad;
  hi += pad;
  Collector collector(&q.probe, q.world, filter, -1, max_distance);
  for (const auto& object : q.objects) {
    const int i = object->getUserIndex();
    if (!Selected(filter, q.world.body(i).is_object)) continue;
    btVector3 body_lo, body_hi;
    object->getCollisionShape()->getAabb(object->getWorldTransform(), body_lo, body_hi);
    if (!TestAabbAgainstAabb2(lo, hi, body_lo, body_hi)) continue;
    if (!q.surfaces[i] || against == Against::kPieces) {
      q.collision_world.contactPairTest(&q.probe, object.get(), collector);
      continue;
    }
    // The pieces first: the surface lies within `outside` of them, so nothing within their
    // reach plus that is nothing near.
    const double outside = q.world.impl().outside[i];
    Collector pieces(&q.probe, q.world, filter, i, max_distance + outside);
    q.collision_world.contactPairTest(&q.probe, object.get(), pieces);
    if (pieces.contacts.empty()) continue;
    const Contact nearest = *std::min_element(pieces.contacts.begin(), pieces.contacts.end(),
                                              [](const Contact& a, const Contact& b) { return a.distance < b.distance; });
    if (nearest.distance > outside + (against == Against::kSolid ? 0.0 : kExactBand)) {
      Contact bound = nearest;  // a lower bound on the distance to the surface
      bound.distance -= outside;
      collector.contacts.push_back(bound);
      continue;
    }
    // The first piece contact whose deepest point of the shape lies inside the body, if any: a
    // shape with a point inside touches the body, whatever its triangles say.
    auto inside_contact = [&]() -> const Contact* {
      for (const Contact& c : pieces.contacts)
        if (c.distance < 0 && q.world.IsInsideBody(i, c.p_shape_W)) return &c;
      return nullptr;
    };
    const bool solid = against == Against::kSolid && nearest.distance < 0;
    if (solid) {
      if (const Contact* c = inside_contact()) {
        collector.contacts.push_back(*c);
        continue;
      }
    }
    // Near the pieces: the triangle mesh decides.
    const double band = std::min(max_distance, std::max(nearest.distance, 0.0) + kExactBand);
    // (For kSolid, max_distance 0: the triangles that touch; a shape clear of the pieces by less
    // than `outside` may still touch the surface where it bulges out of them.)
    Collector exact(&q.probe, q.world, filter, i, band);
    q.collision_world.contactPairTest(&q.probe, q.surfaces[i].get(), exact);
    if (!exact.contacts.empty()) {
      collector.contacts.insert(collector.contacts.end(), exact.contacts.begin(), exact.contacts.end());
      continue;
    }
    // No triangle within the band: wholly inside the body, or in the gap between pieces and surface
    // (for kSolid the inside test above has already said which).
    const Contact* inside = solid ? nullptr : inside_contact();
    if (inside) collector.contacts.push_back(*inside);
    if (!inside && band < max_distance) {
      Contact bound = nearest;  // farther than the band from the surface
      bound.distance = band;
      collector.contacts.push_back(bound);
    }
  }
  return collector.contacts;
}

double ContactQuery::MaxPenetration(const CollisionShape& shape, const Eigen::Isometry3d& X_WS, BodyFilter filter,
                                    Against against) {
  double deepest = 0;
  for (const Contact& c : Contacts(shape, X_WS, filter, 0.0, against)) deepest = std::max(deepest, -c.distance);
  return deepest;
}

std::vector<Contact> ContactQuery::PairContacts(const CollisionShape& a, const Eigen::Isometry3d& X_WA,
                                                const CollisionShape& b, const Eigen::Isometry3d& X_WB,
                                                double max_distance) {
  Impl& q = *impl_;
  btCollisionObject object_a, object_b;
  object_a.setCollisionShape(a.impl().root);
  object_a.setWorldTransform(ToBt(X_WA));
  object_a.setUserIndex(-2);
  object_b.setCollisionShape(b.impl().root);
  object_b.setWorldTransform(ToBt(X_WB));
  object_b.setUserIndex(-3);
  Collector collector(&object_a, q.world, BodyFilter::kAll, -1, max_distance);
  q.collision_world.contactPairTest(&object_a, &object_b, collector);
  return collector.contacts;
}

}  // namespace graspsynth
