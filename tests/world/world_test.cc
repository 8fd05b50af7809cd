// The Bullet world: rays against primitives (analytic) and meshes (tessellation error), thread
// safety of rays, inside tests, and contacts with penetration depth, decided on the true surface of
// a concave body whose convex piece bulges over it.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include <random>

#include "geometry/convex_hull.h"
#include "geometry/sampling.h"
#include "geometry/surface_nets.h"
#include "world/world.h"

namespace graspsynth {
namespace {

std::shared_ptr<BodyGeometry> PrimitiveBody(const Primitive& p, const std::string& name) {
  auto g = std::make_shared<BodyGeometry>();
  g->name = name;
  g->primitive = p;
  g->surface = Tessellate(p);
  return g;
}

std::shared_ptr<BodyGeometry> MeshBody(const Primitive& p, double max_edge, const std::string& name) {
  auto g = std::make_shared<BodyGeometry>();
  g->name = name;
  g->surface = Tessellate(p, max_edge);
  g->convex_pieces = {g->surface};
  return g;
}

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// Distance along the unit d from o to a sphere (centre c, radius r), or -1.
double RaySphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c, double r) {
  const Eigen::Vector3d m = o - c;
  const double b = m.dot(d), cc = m.squaredNorm() - r * r;
  const double disc = b * b - cc;
  if (disc < 0) return -1;
  const double t = -b - std::sqrt(disc);
  return t >= 0 ? t : -1;
}

TEST(WorldRays, BoxAtAKnownHeight) {
  // A plane-like box whose bottom face is at z = 0.2: a ray up from the origin travels 0.2.
  World world({{PrimitiveBody(Primitive::Box({1.0, 1.0, 0.02}), "slab"), At(0, 0, 0.21), false}});
  const RayHit hit = world.CastRay({0.1, -0.05, 0}, Eigen::Vector3d::UnitZ(), 1.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.distance, 0.2, 1e-6);
  EXPECT_NEAR(hit.n_W.z(), -1.0, 1e-9);
  EXPECT_EQ(hit.body, 0);
  EXPECT_FALSE(world.CastRay({0.1, -0.05, 0}, Eigen::Vector3d::UnitZ(), 0.19).hit);  // beyond reach
  EXPECT_FALSE(world.CastRay({0.1, -0.05, 0}, -Eigen::Vector3d::UnitZ(), 1.0).hit);  // away from it
}

TEST(WorldRays, PrimitivesMatchTheAnalyticDistance) {
  const Eigen::Vector3d c(0.05, -0.02, 0.03);
  World world({{PrimitiveBody(Primitive::Sphere(0.04), "sphere"), At(c.x(), c.y(), c.z()), false},
               {PrimitiveBody(Primitive::Cylinder(0.03, 0.1), "cylinder"), At(-0.3, 0, 0), false}});
  Rng rng(11);
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    // Rays from a shell around the sphere toward random points near it.
    const Eigen::Vector3d o = c + 0.2 * (rng.UniformRotation() * Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d target = c + 0.05 * Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const Eigen::Vector3d d = (target - o).normalized();
    const double want = RaySphere(o, d, c, 0.04);
    const RayHit hit = world.CastRay(o, d, 1.0, BodyFilter::kAll);
    if (want < 0) continue;  // grazing misses are not compared
    ++hits;
    ASSERT_TRUE(hit.hit) << i;
    EXPECT_NEAR(hit.distance, want, 1e-6) << i;
  }
  EXPECT_GT(hits, 200);
  // The cylinder's side: a ray along -x from x = 0 hits its side at x = -0.27.
  const RayHit side = world.CastRay({0, 0, 0.01}, -Eigen::Vector3d::UnitX(), 1.0);
  ASSERT_TRUE(side.hit);
  EXPECT_NEAR(side.distance, 0.27, 1e-6);
}

TEST(WorldRays, EveryPrimitiveTypeAgreesWithAFineMeshOfIt) {
  // Exact primitive rays against brute force on a 1 mm tessellation (inscribed: the mesh is hit
  // at most the chord sag later than the surface, never earlier).
  const std::vector<Primitive> shapes{Primitive::Box({0.08, 0.05, 0.03}), Primitive::Sphere(0.03),
                                      Primitive::Cylinder(0.025, 0.08), Primitive::Capsule(0.02, 0.05),
                                      Primitive::Cone(0.03, 0.07)};
  Rng rng(21);
  for (const Primitive& shape : shapes) {
    const Mesh mesh = Tessellate(shape, 0.001);
    World world({{PrimitiveBody(shape, shape.TypeName()), Eigen::Isometry3d::Identity(), false}});
    int compared = 0;
    for (int i = 0; i < 300; ++i) {
      const Eigen::Vector3d o = 0.15 * (rng.UniformRotation() * Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d target(rng.Uniform(-0.03, 0.03), rng.Uniform(-0.03, 0.03), rng.Uniform(-0.03, 0.03));
      const Eigen::Vector3d d = (target - o).normalized();
      const double reference = RayMeshBruteForce(mesh, o, d, 1.0);
      const RayHit hit = world.CastRay(o, d, 1.0);
      if (reference < 0) continue;  // the inscribed mesh was missed: nothing to compare
      ASSERT_TRUE(hit.hit) << shape.TypeName() << " ray " << i;
      EXPECT_LE(hit.distance, reference + 1e-9) << shape.TypeName();
      // Away from grazing incidence the gap is at most the sag (< 10 µm here) over the cosine.
      if (std::abs(hit.n_W.dot(d)) < 0.3) continue;
      ++compared;
      EXPECT_GE(hit.distance, reference - 5e-5) << shape.TypeName();
    }
    EXPECT_GT(compared, 100) << shape.TypeName();
  }
}

TEST(WorldRays, MeshesWithinTheTessellationError) {
  // The same sphere as a mesh: hits lie between the inscribed tessellation and the sphere.
  const double r = 0.04, max_edge = 0.003;
  World world({{MeshBody(Primitive::Sphere(r), max_edge, "sphere_mesh"), At(0, 0, 0), false}});
  const double sag = r * (1 - std::cos(max_edge / r));  // chord sag bound of the latitude rings
  Rng rng(5);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d o = 0.2 * (rng.UniformRotation() * Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d d = -o.normalized();
    const RayHit hit = world.CastRay(o, d, 1.0);
    ASSERT_TRUE(hit.hit);
    EXPECT_GE(hit.distance, 0.2 - r - 1e-9);
    EXPECT_LE(hit.distance, 0.2 - r + sag + 1e-9);
  }
}

TEST(WorldRays, TwoThreadsGiveExactlyTheSameHitsAsOne) {
  std::vector<WorldBody> bodies;
  Rng placement(3);
  for (int i = 0; i < 8; ++i) {
    Eigen::Isometry3d X = At(placement.Uniform(-0.2, 0.2), placement.Uniform(-0.2, 0.2), placement.Uniform(-0.2, 0.2));
    X.linear() = placement.UniformRotation().toRotationMatrix();
    bodies.push_back({i % 2 ? MeshBody(Primitive::Capsule(0.02, 0.06), 0.004, "capsule")
                            : PrimitiveBody(Primitive::Box({0.05, 0.08, 0.03}), "box"),
                      X, false});
  }
  World world(std::move(bodies));
  const int n = 20000;
  std::vector<Eigen::Vector3d> origins(n), directions(n);
  Rng rng(9);
  for (int i = 0; i < n; ++i) {
    origins[i] = Eigen::Vector3d(rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3), rng.Uniform(-0.3, 0.3));
    directions[i] = rng.UniformRotation() * Eigen::Vector3d::UnitZ();
  }
  auto cast = [&](int begin, int end, std::vector<RayHit>* out) {
    for (int i = begin; i < end; ++i) (*out)[i] = world.CastRay(origins[i], directions[i], 1.0);
  };
  std::vector<RayHit> serial(n), parallel(n);
  cast(0, n, &serial);
  // Interleave the two threads over the whole range to maximise contention.
  std::thread a([&] { for (int i = 0; i < n; i += 2) parallel[i] = world.CastRay(origins[i], directions[i], 1.0); });
  std::thread b([&] { for (int i = 1; i < n; i += 2) parallel[i] = world.CastRay(origins[i], directions[i], 1.0); });
  a.join();
  b.join();
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(serial[i].hit, parallel[i].hit) << i;
    if (!serial[i].hit) continue;
    ++hits;
    ASSERT_EQ(serial[i].distance, parallel[i].distance) << i;
    ASSERT_EQ(serial[i].body, parallel[i].body) << i;
    ASSERT_EQ(serial[i].from_inside, parallel[i].from_inside) << i;
    ASSERT_EQ(serial[i].n_W, parallel[i].n_W) << i;
  }
  EXPECT_GT(hits, 500);
}

TEST(WorldRays, RaysThatStartInsideABodySaySo) {
  World world({{PrimitiveBody(Primitive::Box({0.1, 0.1, 0.1}), "box"), At(0, 0, 0), false},
               {MeshBody(Primitive::Sphere(0.05), 0.004, "ball"), At(0.3, 0, 0), false}});
  EXPECT_TRUE(world.CastRay({0, 0, 0}, Eigen::Vector3d::UnitX(), 1.0).from_inside);       // inside the box
  EXPECT_TRUE(world.CastRay({0.3, 0, 0}, Eigen::Vector3d::UnitY(), 1.0).from_inside);     // inside the mesh ball
  const RayHit outside = world.CastRay({0.15, 0, 0}, Eigen::Vector3d::UnitX(), 1.0);
  ASSERT_TRUE(outside.hit);
  EXPECT_FALSE(outside.from_inside);
  EXPECT_FALSE(world.CastRay({-0.2, 0, 0}, Eigen::Vector3d::UnitX(), 1.0).from_inside);
}

TEST(WorldInside, LargeMeshBoxesAndPointsNearTheirFaces) {
  // Rays through edges or vertices of big triangles once flipped a parity count; only the closest
  // hit counts now.
  for (double size : {0.1, 0.5, 1.0, 3.0}) {
    World world({{MeshBody(Primitive::Box({size, size, size}), 0.01, "box"), At(0, 0, 0), false}});
    EXPECT_TRUE(world.IsInside({0, 0, 0}));
    EXPECT_TRUE(world.IsInside({0, 0, 0.5 * size - 1e-4})) << size;
    EXPECT_FALSE(world.IsInside({0, 0, 0.5 * size + 1e-4})) << size;
    EXPECT_TRUE(world.IsInside({0.5 * size - 1e-4, 0.5 * size - 1e-4, 0})) << size;
  }
}

TEST(WorldInside, PrimitivesAndMeshes) {
  World world({{PrimitiveBody(Primitive::Box({0.1, 0.1, 0.1}), "box"), At(0, 0, 0), false},
               {MeshBody(Primitive::Sphere(0.05), 0.004, "ball"), At(0.3, 0, 0), true}});
  EXPECT_TRUE(world.IsInside({0.01, 0.02, -0.03}));
  EXPECT_FALSE(world.IsInside({0.06, 0, 0}));
  EXPECT_TRUE(world.IsInside({0.3, 0.01, 0.02}, BodyFilter::kObject));
  EXPECT_FALSE(world.IsInside({0.3, 0.01, 0.02}, BodyFilter::kObstacles));
  EXPECT_FALSE(world.IsInside({0.36, 0, 0}));
  EXPECT_EQ(world.object_index(), 1);
}

TEST(Contacts, PenetrationDepthOfABoxIntoABox) {
  // A unit-ish slab with its top at z = 0; a 2 cm cube whose bottom is 3 mm below it.
  World world({{PrimitiveBody(Primitive::Box({0.4, 0.4, 0.1}), "table"), At(0, 0, -0.05), false}});
  CollisionGeometry cube;
  cube.primitives.push_back({Primitive::Box({0.02, 0.02, 0.02}), Eigen::Isometry3d::Identity()});
  const CollisionShape shape(cube);
  ContactQuery query(world);
  EXPECT_NEAR(query.MaxPenetration(shape, At(0, 0, 0.01 - 0.003), BodyFilter::kAll), 0.003, 2e-4);
  EXPECT_EQ(query.MaxPenetration(shape, At(0, 0, 0.01 + 0.003), BodyFilter::kAll), 0.0);
  // With a distance threshold the near contact is reported with its gap and normal.
  const std::vector<Contact> near = query.Contacts(shape, At(0, 0, 0.013), BodyFilter::kAll, 0.01);
  ASSERT_FALSE(near.empty());
  EXPECT_NEAR(near.front().distance, 0.003, 2e-4);
  EXPECT_NEAR(near.front().n_W.z(), 1.0, 1e-6);
  // Filters: the table is an obstacle, not the object.
  EXPECT_EQ(query.MaxPenetration(shape, At(0, 0, 0.005), BodyFilter::kObject), 0.0);
}

TEST(Contacts, MeshPiecesAndPairs) {
  World world({{MeshBody(Primitive::Cylinder(0.03, 0.1), 0.003, "can"), At(0, 0, 0), true}});
  CollisionGeometry finger;
  finger.primitives.push_back({Primitive::Capsule(0.01, 0.05), Eigen::Isometry3d::Identity()});
  const CollisionShape shape(finger);
  ContactQuery query(world);
  // The capsule's side 2 mm into the can's side (x = 0.03).
  EXPECT_NEAR(query.MaxPenetration(shape, At(0.03 + 0.01 - 0.002, 0, 0), BodyFilter::kObject), 0.002, 3e-4);
  EXPECT_TRUE(query.Contacts(shape, At(0.05, 0, 0), BodyFilter::kObject).empty());
  // Pairs of shapes outside any world.
  EXPECT_FALSE(query.PairContacts(shape, At(0, 0, 0), shape, At(0.015, 0, 0)).empty());
  EXPECT_TRUE(query.PairContacts(shape, At(0, 0, 0), shape, At(0.025, 0, 0)).empty());
  EXPECT_FALSE(query.PairContacts(shape, At(0, 0, 0), shape, At(0.025, 0, 0), 0.01).empty());
}

// A U channel: a 10 x 6 x 6 cm block with a 4 cm wide, 4 cm deep slot from the top (floor at
// z = -0.01, walls' inner faces at x = ±0.02), meshed from its distance function; its one
// collision piece is the convex hull, which closes the slot.
std::shared_ptr<BodyGeometry> Channel() {
  const Sdf sdf = [](const Eigen::Vector3d& p) {
    auto box = [&](const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
      const Eigen::Vector3d q = (p - c).cwiseAbs() - h;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    };
    return std::max(box({0, 0, 0}, {0.05, 0.03, 0.03}), -box({0, 0, 0.03}, {0.02, 0.04, 0.04}));
  };
  auto g = std::make_shared<BodyGeometry>();
  g->name = "channel";
  g->surface = MeshSdf(sdf, Eigen::AlignedBox3d(Eigen::Vector3d(-0.05, -0.03, -0.03), Eigen::Vector3d(0.05, 0.03, 0.03)),
                       0.002);
  g->convex_pieces = {ConvexHull(g->surface.vertices)};
  return g;
}

CollisionShape Ball(double radius) {
  CollisionGeometry ball;
  ball.primitives.push_back({Primitive::Sphere(radius), Eigen::Isometry3d::Identity()});
  return CollisionShape(ball);
}

double Nearest(const std::vector<Contact>& contacts) {
  double d = std::numeric_limits<double>::infinity();
  for (const Contact& c : contacts) d = std::min(d, c.distance);
  return d;
}

// Bodies sharing one geometry share its Bullet shapes; every ray, inside test and contact must
// be what a world of separate copies of that geometry gives (the channel: concave, so contacts
// near its piece are decided on its triangle mesh too).
TEST(Contacts, BodiesSharingAGeometryAnswerExactlyAsSeparateCopies) {
  const std::shared_ptr<BodyGeometry> shared = Channel();
  Eigen::Isometry3d X1 = At(0.12, 0, 0), X2 = At(-0.1, 0.05, 0.02);
  X2.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const World one({{shared, At(0, 0, 0), true}, {shared, X1, false}, {shared, X2, false}});
  const World copies({{Channel(), At(0, 0, 0), true}, {Channel(), X1, false}, {Channel(), X2, false}});
  std::mt19937_64 rng(testing::UnitTest::GetInstance()->random_seed() + 5);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const CollisionShape ball = Ball(0.012);
  ContactQuery q1(one), q2(copies);
  int hits = 0, touching = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d from(u(rng), u(rng), u(rng));
    // Every other ray aimed near a body's centre.
    const Eigen::Vector3d centre = k % 3 == 0 ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(k % 3 == 1 ? X1.translation() : X2.translation());
    const Eigen::Vector3d toward = k % 2 ? Eigen::Vector3d(u(rng), u(rng), u(rng)) : Eigen::Vector3d(centre + 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng)) - from);
    const Eigen::Vector3d d = toward.normalized();
    const RayHit a = one.CastRay(from, d, 0.5, BodyFilter::kAll), b = copies.CastRay(from, d, 0.5, BodyFilter::kAll);
    ASSERT_EQ(a.hit, b.hit);
    hits += a.hit;
    if (a.hit) {
      EXPECT_EQ(a.distance, b.distance);
      EXPECT_EQ(a.body, b.body);
    }
    EXPECT_EQ(one.IsInside(from, BodyFilter::kAll), copies.IsInside(from, BodyFilter::kAll));
    const std::vector<Contact> ca = q1.Contacts(ball, At(from.x(), from.y(), from.z()), BodyFilter::kAll, 0.002);
    const std::vector<Contact> cb = q2.Contacts(ball, At(from.x(), from.y(), from.z()), BodyFilter::kAll, 0.002);
    ASSERT_EQ(ca.size(), cb.size());
    for (size_t i = 0; i < ca.size(); ++i) {
      EXPECT_EQ(ca[i].body, cb[i].body);
      EXPECT_EQ(ca[i].distance, cb[i].distance);
    }
    touching += !ca.empty();
  }
  EXPECT_GT(hits, 50);
  EXPECT_GT(touching, 10);
}

// Pieces inscribed in a curved surface (a coarse prism with its vertices on a finely meshed
// cylinder) lie inside it between their vertices; a shape that touches the surface there, clear
// of the pieces, touches the body (the verifier found a palm 0.15 mm into a mug this way).
TEST(Contacts, ASurfaceBulgingOutOfInscribedPiecesIsStillTouched) {
  auto g = std::make_shared<BodyGeometry>();
  g->name = "can";
  g->surface = Tessellate(Primitive::Cylinder(0.05, 0.1), 0.001);
  Mesh prism;  // 8 sides, vertices on the circle: 1.9 mm inside it at the middle of each side
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k)
    for (double z : {-0.05, 0.05}) corners.emplace_back(0.05 * std::cos(M_PI * k / 4), 0.05 * std::sin(M_PI * k / 4), z);
  g->convex_pieces = {ConvexHull(corners)};
  const World world({{g, At(0, 0, 0), false}});
  ContactQuery query(world);
  const CollisionShape ball = Ball(0.005);
  // The middle of a side (angle pi/8): the surface at r 0.05, the prism's face at r 0.04619.
  const Eigen::Vector3d out(std::cos(M_PI / 8), std::sin(M_PI / 8), 0);
  for (double gap : {-0.0005, -0.0001, 0.0001, 0.001}) {
    const Eigen::Vector3d c = (0.05 + 0.005 + gap) * out;
    const double depth = query.MaxPenetration(ball, At(c.x(), c.y(), c.z()), BodyFilter::kAll, Against::kSolid);
    if (gap < 0) EXPECT_GT(depth, 0.5 * -gap) << gap;  // touching the surface: seen
    else EXPECT_EQ(depth, 0.0) << gap;                   // clear of it: nothing
    // And the reported distance is never above the true gap (a lower bound at most).
    const std::vector<Contact> near = query.Contacts(ball, At(c.x(), c.y(), c.z()), BodyFilter::kAll, 0.003, Against::kSurface);
    ASSERT_FALSE(near.empty()) << gap;
    EXPECT_LE(Nearest(near), gap + 2e-4) << gap;
  }
}

TEST(Contacts, AConcaveBodyIsTouchedOnItsSurfaceNotOnItsPiece) {
  World world({{Channel(), At(0, 0, 0), true}});
  const CollisionShape ball = Ball(0.005);
  ContactQuery query(world);
  // In the slot, 1 cm above its floor and 1.5 cm from each wall: inside the hull, touching nothing.
  EXPECT_TRUE(query.Contacts(ball, At(0, 0, 0.005 + 0.01 - 0.01), BodyFilter::kObject).empty());
  const std::vector<Contact> near = query.Contacts(ball, At(0, 0, 0.005), BodyFilter::kObject, 0.02);
  ASSERT_FALSE(near.empty());
  EXPECT_LE(Nearest(near), 0.01 + 2e-4);  // never more than the true distance
  // 1 mm into the floor: a contact on the floor, with the floor's depth and normal.
  const std::vector<Contact> floor = query.Contacts(ball, At(0, 0, -0.01 + 0.004), BodyFilter::kObject);
  ASSERT_FALSE(floor.empty());
  EXPECT_NEAR(Nearest(floor), -0.001, 2e-4);
  // Every point on the floor; the deepest along its normal (the others, on triangles the ball's
  // centre is not over, may take an internal edge's direction: Bullet's mesh normals are not the
  // surface's, which is why validation takes its normals from the mesh).
  for (const Contact& c : floor) EXPECT_NEAR(c.p_body_W.z(), -0.01, 2e-4);
  const Contact deepest = *std::min_element(floor.begin(), floor.end(),
                                            [](const Contact& a, const Contact& b) { return a.distance < b.distance; });
  EXPECT_GT(deepest.n_W.z(), 0.99);
  // 1 mm from a wall's inner face, inside the slot: the exact gap (within the band).
  const std::vector<Contact> wall = query.Contacts(ball, At(0.02 - 0.006, 0, 0.01), BodyFilter::kObject, 0.02);
  EXPECT_NEAR(Nearest(wall), 0.001, 2e-4);
  // Wholly inside the solid base, far from every triangle: in collision.
  EXPECT_FALSE(query.Contacts(ball, At(0, 0, -0.02), BodyFilter::kObject).empty());
  // Above the slot's top, 5 mm clear of the hull's lid: the lid's distance, a lower bound.
  const std::vector<Contact> above = query.Contacts(ball, At(0, 0, 0.03 + 0.005 + 0.005), BodyFilter::kObject, 0.02);
  ASSERT_FALSE(above.empty());
  EXPECT_NEAR(Nearest(above), 0.005, 2e-4);
}

TEST(Contacts, TouchingAgreesWithTheBruteForceDistanceToTheSurface) {
  // A ball at random places around the channel: touching exactly when the brute-force signed
  // distance from its centre to the surface is below its radius; reported gaps never above the
  // true one, and equal to it within the 2 mm band.
  const std::shared_ptr<BodyGeometry> channel = Channel();
  World world({{channel, At(0, 0, 0), true}});
  const double r = 0.004;
  const CollisionShape ball = Ball(r);
  ContactQuery query(world);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-0.06, 0.06), y(-0.04, 0.04), z(-0.04, 0.04);
  int touching = 0, in_slot_gap = 0, checked = 0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector3d c(x(rng), y(rng), z(rng));
    const double unsigned_distance = DistanceToMesh(channel->surface, c);
    const bool inside = WindingNumber(channel->surface, c) > 0.5;
    const double gap = (inside ? -unsigned_distance : unsigned_distance) - r;
    if (std::abs(gap) < 3e-4) continue;  // too close to call against Bullet's 0.1 mm margins
    ++checked;
    const std::vector<Contact> contacts = query.Contacts(ball, At(c.x(), c.y(), c.z()), BodyFilter::kObject);
    EXPECT_EQ(!contacts.empty(), gap < 0) << "centre " << c.transpose() << " gap " << gap;
    touching += gap < 0;
    in_slot_gap += gap > 0 && std::abs(c.x()) < 0.02 && c.z() > -0.01 && c.z() < 0.03;
    if (gap > 0 && gap < 0.02) {
      const double reported = Nearest(query.Contacts(ball, At(c.x(), c.y(), c.z()), BodyFilter::kObject, 0.02));
      EXPECT_LE(reported, gap + 3e-4) << "centre " << c.transpose();
      if (gap < kExactBand - 3e-4) EXPECT_NEAR(reported, gap, 3e-4) << "centre " << c.transpose();
    }
  }
  EXPECT_GT(checked, 2500);
  EXPECT_GT(touching, 300);
  EXPECT_GT(in_slot_gap, 100);  // the places the hull alone would call touching
}

}  // namespace
}  // namespace graspsynth
