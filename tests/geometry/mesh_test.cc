// Meshes, CleanMesh, the brute-force queries, primitives and their tessellations.
#include "geometry/mesh.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/pose.h"
#include "geometry/primitive.h"

namespace graspsynth {
namespace {

using V = Eigen::Vector3d;
using T = Eigen::Vector3i;

TEST(MeshTest, AreaVolumeBoundsOfABox) {
  const Mesh box = Tessellate(Primitive::Box(V(0.1, 0.2, 0.3)));
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_NEAR(box.Area(), 2 * (0.02 + 0.03 + 0.06), 1e-15);
  EXPECT_NEAR(box.SignedVolume(), 0.006, 1e-15);
  EXPECT_TRUE(box.Bounds().min().isApprox(V(-0.05, -0.1, -0.15)));
  EXPECT_TRUE(box.Bounds().max().isApprox(V(0.05, 0.1, 0.15)));
  // Every triangle's normal is one of the six axes and points away from the centre.
  for (size_t t = 0; t < box.triangles.size(); ++t) {
    const V n = box.TriangleNormal(t);
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-15);
    EXPECT_GT(n.dot(box.vertices[box.triangles[t][0]]), 0);
  }
}

TEST(MeshTest, TransformAndAppend) {
  Mesh a = Tessellate(Primitive::Box(V(1, 1, 1)));
  Mesh b = a;
  b.Transform(MakePose(V(5, 0, 0), Eigen::Quaterniond(Eigen::AngleAxisd(0.3, V::UnitY()))));
  EXPECT_NEAR(b.SignedVolume(), 1.0, 1e-12);
  a.Append(b);
  EXPECT_EQ(a.vertices.size(), 16u);
  EXPECT_EQ(a.triangles.size(), 24u);
  EXPECT_NEAR(a.SignedVolume(), 2.0, 1e-12);
  EXPECT_EQ(a.triangles[12], b.triangles[0] + Eigen::Vector3i::Constant(8));
}

TEST(CleanMeshTest, WeldsDuplicatePositions) {
  // Two triangles of a square, each with its own copies of the shared edge's vertices.
  Mesh m;
  m.vertices = {V(0, 0, 0), V(1, 0, 0), V(1, 1, 0), V(0, 0, 0), V(1, 1, 0), V(0, 1, 0)};
  m.triangles = {T(0, 1, 2), T(3, 4, 5)};
  const MeshReport r = CleanMesh(&m);
  EXPECT_EQ(r.welded_vertices, 2);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(r.degenerate_dropped, 0);
  // The square's outline: 4 boundary edges, the diagonal is shared.
  EXPECT_EQ(r.boundary_edges, 4);
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_EQ(r.misoriented_edges, 0);
  EXPECT_FALSE(r.watertight());
  EXPECT_FALSE(r.flipped);
}

TEST(CleanMeshTest, DropsDegenerateTriangles) {
  Mesh m = Tessellate(Primitive::Box(V(1, 1, 1)));
  const int n = static_cast<int>(m.vertices.size());
  m.vertices.push_back(V(0.5, 0.5, 0.5));  // the corner (0.5, 0.5, 0.5) again: it is welded
  m.vertices.push_back(V(2, 0, 0));
  m.vertices.push_back(V(3, 0, 0));
  m.vertices.push_back(V(4, 0, 0));
  m.triangles.push_back(T(0, 0, 1));          // repeated index
  m.triangles.push_back(T(7, n, 3));          // repeated after welding (vertex 7 is (0.5, 0.5, 0.5))
  m.triangles.push_back(T(n + 1, n + 2, n + 3));  // collinear: zero area
  m.triangles.push_back(T(0, 1, 2));          // a valid triangle, but a duplicate of a face: kept
  const MeshReport r = CleanMesh(&m);
  EXPECT_EQ(r.welded_vertices, 1);
  EXPECT_EQ(r.degenerate_dropped, 3);
  EXPECT_EQ(m.triangles.size(), 13u);
  for (size_t t = 0; t < m.triangles.size(); ++t) EXPECT_GT(m.TriangleArea(t), 0);
}

TEST(CleanMeshTest, TinyTrianglesBelowMinAreaAreDropped) {
  Mesh m;
  m.vertices = {V(0, 0, 0), V(1e-8, 0, 0), V(0, 1e-8, 0), V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)};
  m.triangles = {T(0, 1, 2), T(3, 4, 5)};
  EXPECT_EQ(CleanMesh(&m).degenerate_dropped, 1);
  EXPECT_EQ(m.triangles.size(), 1u);
  Mesh again;
  again.vertices = {V(0, 0, 0), V(1e-8, 0, 0), V(0, 1e-8, 0)};
  again.triangles = {T(0, 1, 2)};
  EXPECT_EQ(CleanMesh(&again, 1e-20).degenerate_dropped, 0);
}

TEST(CleanMeshTest, OpenBoxReportsItsBoundary) {
  Mesh m = Tessellate(Primitive::Box(V(1, 1, 1)));
  m.triangles.erase(m.triangles.begin(), m.triangles.begin() + 2);  // remove one face (two triangles)
  const MeshReport r = CleanMesh(&m);
  EXPECT_EQ(r.boundary_edges, 4);
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_EQ(r.misoriented_edges, 0);
  EXPECT_FALSE(r.watertight());
  EXPECT_FALSE(r.flipped);
}

TEST(CleanMeshTest, NonManifoldAndMisorientedEdges) {
  // Three triangles on one edge.
  Mesh fan;
  fan.vertices = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0, -1, 0), V(0, 0, 1)};
  fan.triangles = {T(0, 1, 2), T(1, 0, 3), T(0, 1, 4)};
  EXPECT_EQ(CleanMesh(&fan).nonmanifold_edges, 1);
  // A cube with one face turned over: its 4 outline edges are traversed the same way twice.
  Mesh cube = Tessellate(Primitive::Box(V(1, 1, 1)));
  std::swap(cube.triangles[0][1], cube.triangles[0][2]);
  std::swap(cube.triangles[1][1], cube.triangles[1][2]);
  const MeshReport r = CleanMesh(&cube);
  EXPECT_EQ(r.misoriented_edges, 4);
  EXPECT_EQ(r.boundary_edges, 0);
  EXPECT_FALSE(r.watertight());
  EXPECT_FALSE(r.flipped);
}

TEST(CleanMeshTest, FlipsAnInwardCube) {
  Mesh m = Tessellate(Primitive::Box(V(1, 2, 3)));
  for (Eigen::Vector3i& f : m.triangles) std::swap(f[0], f[1]);
  ASSERT_NEAR(m.SignedVolume(), -6.0, 1e-12);
  const MeshReport r = CleanMesh(&m);
  EXPECT_TRUE(r.watertight());
  EXPECT_TRUE(r.flipped);
  EXPECT_NEAR(m.SignedVolume(), 6.0, 1e-12);
  // An outward cube is left as it is.
  Mesh out = Tessellate(Primitive::Box(V(1, 2, 3)));
  EXPECT_FALSE(CleanMesh(&out).flipped);
}

TEST(WindingNumberTest, OneInsideZeroOutsideASphere) {
  const double r = 0.05;
  const Mesh sphere = Tessellate(Primitive::Sphere(r), 0.005);
  Rng rng(11);
  for (int i = 0; i < 100; ++i) {
    const V dir = rng.UniformRotation() * V::UnitZ();
    const V inside = dir * r * 0.9 * std::cbrt(rng.Uniform());
    const V outside = dir * r * rng.Uniform(1.1, 3.0);
    EXPECT_NEAR(WindingNumber(sphere, inside), 1.0, 1e-9) << inside.transpose();
    EXPECT_NEAR(WindingNumber(sphere, outside), 0.0, 1e-9) << outside.transpose();
  }
  // An inside-out mesh winds -1.
  Mesh inverted = sphere;
  for (Eigen::Vector3i& f : inverted.triangles) std::swap(f[1], f[2]);
  EXPECT_NEAR(WindingNumber(inverted, V::Zero()), -1.0, 1e-9);
}

// The analytic volume of each primitive.
double Volume(const Primitive& p) {
  switch (p.type) {
    case PrimitiveType::kBox: return p.size.prod();
    case PrimitiveType::kSphere: return 4.0 / 3.0 * M_PI * std::pow(p.radius, 3);
    case PrimitiveType::kCylinder: return M_PI * p.radius * p.radius * p.length;
    case PrimitiveType::kCapsule: return M_PI * p.radius * p.radius * p.length + 4.0 / 3.0 * M_PI * std::pow(p.radius, 3);
    case PrimitiveType::kCone: return M_PI * p.radius * p.radius * p.length / 3.0;
  }
  return 0;
}

std::vector<Primitive> SomePrimitives() {
  return {Primitive::Box(V(0.1, 0.06, 0.04)), Primitive::Sphere(0.05), Primitive::Cylinder(0.03, 0.1),
          Primitive::Capsule(0.02, 0.06), Primitive::Cone(0.03, 0.08)};
}

TEST(TessellateTest, ClosedOutwardAndVolumeWithinOnePercent) {
  for (const Primitive& p : SomePrimitives()) {
    Mesh m = Tessellate(p, 0.002);
    const size_t vertices = m.vertices.size(), triangles = m.triangles.size();
    const double volume_before = m.SignedVolume();
    const MeshReport r = CleanMesh(&m);
    EXPECT_TRUE(r.watertight()) << p.TypeName() << ": " << r.boundary_edges << " boundary, " << r.nonmanifold_edges
                                << " non-manifold, " << r.misoriented_edges << " misoriented";
    EXPECT_FALSE(r.flipped) << p.TypeName();
    EXPECT_EQ(r.welded_vertices, 0) << p.TypeName();
    EXPECT_EQ(r.degenerate_dropped, 0) << p.TypeName();
    EXPECT_EQ(m.vertices.size(), vertices);
    EXPECT_EQ(m.triangles.size(), triangles);
    EXPECT_GT(volume_before, 0) << p.TypeName();
    EXPECT_NEAR(m.SignedVolume() / Volume(p), 1.0, 0.01) << p.TypeName();
    // Every vertex is on the exact surface (inscribed tessellation).
    for (const V& v : m.vertices) {
      V s, n;
      p.ProjectToSurface(v, &s, &n);
      ASSERT_LT((s - v).norm(), 1e-12) << p.TypeName() << " " << v.transpose();
      ASSERT_NEAR(n.norm(), 1.0, 1e-12) << p.TypeName() << " " << v.transpose();
    }
    // The bounding radius bounds every vertex and is attained.
    double far = 0;
    for (const V& v : m.vertices) far = std::max(far, v.norm());
    EXPECT_LE(far, p.BoundingRadius() + 1e-12) << p.TypeName();
    EXPECT_GT(far, p.BoundingRadius() * 0.99) << p.TypeName();
  }
}

TEST(TessellateTest, EdgesAreAtMostAboutMaxEdgeOnCurvedParts) {
  const double max_edge = 0.004;
  const Mesh m = Tessellate(Primitive::Sphere(0.05), max_edge);
  double longest = 0;
  for (const Eigen::Vector3i& f : m.triangles)
    for (int k = 0; k < 3; ++k) longest = std::max(longest, (m.vertices[f[k]] - m.vertices[f[(k + 1) % 3]]).norm());
  EXPECT_LT(longest, 1.5 * max_edge);
}

TEST(PrimitiveTest, NamesRoundTrip) {
  for (const Primitive& p : SomePrimitives()) EXPECT_EQ(PrimitiveTypeFromName(p.TypeName()), p.type);
  EXPECT_FALSE(PrimitiveTypeFromName("torus").has_value());
  EXPECT_FALSE(PrimitiveTypeFromName("Box").has_value());
}

void ExpectProjection(const Primitive& prim, const V& p, const V& surface, const V& normal) {
  V s, n;
  prim.ProjectToSurface(p, &s, &n);
  EXPECT_TRUE(s.isApprox(surface, 1e-12) || (s - surface).norm() < 1e-15)
      << prim.TypeName() << " p=" << p.transpose() << " got " << s.transpose() << " expected " << surface.transpose();
  EXPECT_TRUE(n.isApprox(normal, 1e-12)) << prim.TypeName() << " p=" << p.transpose() << " got n=" << n.transpose()
                                         << " expected " << normal.transpose();
}

TEST(PrimitiveTest, ProjectionAnalyticCases) {
  // Sphere: radial.
  const Primitive sphere = Primitive::Sphere(0.05);
  const V p(0.1, 0.2, -0.3);
  ExpectProjection(sphere, p, 0.05 * p.normalized(), p.normalized());
  ExpectProjection(sphere, 0.01 * p, 0.05 * p.normalized(), p.normalized());
  // Box: a point above the +z face, a point inside nearest the +x face, a point outside a corner.
  const Primitive box = Primitive::Box(V(0.1, 0.2, 0.3));
  ExpectProjection(box, V(0.01, 0.02, 0.5), V(0.01, 0.02, 0.15), V::UnitZ());
  ExpectProjection(box, V(0.04, 0.01, -0.02), V(0.05, 0.01, -0.02), V::UnitX());
  ExpectProjection(box, V(0.01, -0.095, 0.0), V(0.01, -0.1, 0.0), -V::UnitY());
  ExpectProjection(box, V(1.05, 1.1, 1.15), V(0.05, 0.1, 0.15), V(1, 1, 1).normalized());
  // Cylinder (r 0.03, length 0.1): side outside and inside, top and bottom caps.
  const Primitive cyl = Primitive::Cylinder(0.03, 0.1);
  ExpectProjection(cyl, V(0.05, 0, 0.01), V(0.03, 0, 0.01), V::UnitX());
  ExpectProjection(cyl, V(0, -0.025, 0.0), V(0, -0.03, 0.0), -V::UnitY());
  ExpectProjection(cyl, V(0.01, 0, 0.2), V(0.01, 0, 0.05), V::UnitZ());
  ExpectProjection(cyl, V(0.01, 0.01, -0.07), V(0.01, 0.01, -0.05), -V::UnitZ());
  ExpectProjection(cyl, V(0.001, 0.002, 0.048), V(0.001, 0.002, 0.05), V::UnitZ());
  // Capsule (r 0.02, length 0.06): beside the cylinder part and above the top sphere.
  const Primitive capsule = Primitive::Capsule(0.02, 0.06);
  ExpectProjection(capsule, V(0, 0.05, 0.01), V(0, 0.02, 0.01), V::UnitY());
  ExpectProjection(capsule, V(0.03, 0, 0.07), V(0, 0, 0.03) + 0.02 * V(0.03, 0, 0.04).normalized(),
                   V(0.03, 0, 0.04).normalized());
  // Cone (base r 0.03 at z = -0.04, apex at z = 0.04): the slant's outward normal is (L, r)/|.|.
  const Primitive cone = Primitive::Cone(0.03, 0.08);
  const Eigen::Vector2d slant_n = Eigen::Vector2d(0.08, 0.03).normalized();
  for (double azimuth : {0.0, 0.7, 2.5}) {
    const V radial(std::cos(azimuth), std::sin(azimuth), 0);
    const V on = 0.015 * radial;  // the middle of the slant, at z = 0
    const V n = slant_n.x() * radial + V(0, 0, slant_n.y());
    ExpectProjection(cone, on + 0.005 * n, on, n);
    ExpectProjection(cone, on - 0.002 * n, on, n);
  }
  ExpectProjection(cone, V(0.01, 0, -0.06), V(0.01, 0, -0.04), -V::UnitZ());
}

// A uniform point in the primitive's bounding box (for rejection sampling of interiors).
V InBounds(const Primitive& p, Rng& rng) {
  const double r = p.BoundingRadius();
  return V(rng.Uniform(-r, r), rng.Uniform(-r, r), rng.Uniform(-r, r));
}

TEST(PrimitiveTest, ProjectionLandsOnTheSurfaceWithOutwardSupportingNormals) {
  Rng rng(5);
  for (const Primitive& prim : SomePrimitives()) {
    // Interior points: the oracle for "outward" (every primitive is convex, so the outward normal
    // at a surface point supports the whole solid).
    std::vector<V> interior;
    while (interior.size() < 300) {
      const V x = InBounds(prim, rng);
      if (prim.Contains(x)) interior.push_back(x);
    }
    // A fine tessellation is the oracle for "closest": its distance to p is within its sagitta.
    const Mesh fine = Tessellate(prim, 0.001);
    for (int i = 0; i < 100; ++i) {
      const V p = 1.5 * InBounds(prim, rng);
      V s, n;
      prim.ProjectToSurface(p, &s, &n);
      ASSERT_NEAR(n.norm(), 1.0, 1e-12) << prim.TypeName();
      // On the boundary: shrinking towards the centre goes inside, growing goes outside.
      ASSERT_TRUE(prim.Contains(s * (1 - 1e-9))) << prim.TypeName() << " " << s.transpose();
      ASSERT_FALSE(prim.Contains(s * (1 + 1e-9))) << prim.TypeName() << " " << s.transpose();
      ASSERT_FALSE(prim.Contains(s + 1e-6 * n)) << prim.TypeName() << " " << s.transpose();
      for (const V& x : interior) ASSERT_LE(n.dot(x - s), 1e-12) << prim.TypeName() << " " << s.transpose();
      // Outside points project along the normal.
      // Outside points project along the normal where the surface is smooth (everywhere on the
      // sphere and capsule; the box returns the direction to the point at edges and corners by
      // construction). At the rims of cylinders and cones the face normal of either side is
      // returned, which the supporting-plane check above already covers.
      const bool smooth = prim.type == PrimitiveType::kSphere || prim.type == PrimitiveType::kCapsule ||
                          prim.type == PrimitiveType::kBox;
      if (smooth && !prim.Contains(p)) {
        ASSERT_GE(n.dot(p - s), 0.99 * (p - s).norm()) << prim.TypeName() << " " << p.transpose();
      }
      // Closest: within the sagitta of the fine tessellation (edge²/(2·radius) ≈ 2.5e-5 m for the
      // smallest radius here, 0.02 m; a wrong projection is off by millimetres).
      ASSERT_NEAR((p - s).norm(), DistanceToMesh(fine, p), 3e-5) << prim.TypeName() << " " << p.transpose();
    }
  }
}

TEST(RayMeshTest, BruteForceMatchesTheAnalyticBox) {
  const Mesh box = Tessellate(Primitive::Box(V(0.1, 0.2, 0.3)));
  EXPECT_NEAR(RayMeshBruteForce(box, V(0, 0, -1), V::UnitZ(), 10), 0.85, 1e-12);
  EXPECT_NEAR(RayMeshBruteForce(box, V(0.01, 0.02, 0), V::UnitX(), 10), 0.04, 1e-12);  // from inside
  const V d = V(1, 0.1, 0).normalized();
  EXPECT_NEAR(RayMeshBruteForce(box, V(-1, 0, 0), d, 10), 0.95 * std::sqrt(1.01), 1e-12);
  EXPECT_EQ(RayMeshBruteForce(box, V(0, 0, -1), -V::UnitZ(), 10), -1.0);  // pointing away
  EXPECT_EQ(RayMeshBruteForce(box, V(0, 0, -1), V::UnitZ(), 0.8), -1.0);   // beyond max_distance
  EXPECT_EQ(RayMeshBruteForce(box, V(0.2, 0, -1), V::UnitZ(), 10), -1.0);  // passes beside
  // Random rays from outside towards random points inside: the analytic slab distance.
  Rng rng(8);
  const V half(0.05, 0.1, 0.15);
  for (int i = 0; i < 200; ++i) {
    const V origin = rng.UniformRotation() * V(0, 0, 1.0);
    const V target(rng.Uniform(-0.04, 0.04), rng.Uniform(-0.09, 0.09), rng.Uniform(-0.14, 0.14));
    const V dir = (target - origin).normalized();
    double enter = -1e9;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(dir[k]) < 1e-15) continue;
      const double t1 = (-half[k] - origin[k]) / dir[k], t2 = (half[k] - origin[k]) / dir[k];
      enter = std::max(enter, std::min(t1, t2));
    }
    ASSERT_NEAR(RayMeshBruteForce(box, origin, dir, 10), enter, 1e-12);
  }
}

TEST(DistanceToMeshTest, PointsAroundABox) {
  const Mesh box = Tessellate(Primitive::Box(V(0.1, 0.2, 0.3)));
  EXPECT_NEAR(DistanceToMesh(box, V(0.01, 0.02, 0.22)), 0.07, 1e-12);       // above the +z face
  EXPECT_NEAR(DistanceToMesh(box, V(0.05, 0.1, 0.15)), 0.0, 1e-12);         // a corner
  EXPECT_NEAR(DistanceToMesh(box, V(0.08, 0.14, 0.15)), 0.05, 1e-12);       // beside an edge (3-4-5)
  EXPECT_NEAR(DistanceToMesh(box, V(1.05, 1.1, 1.15)), std::sqrt(3.0), 1e-12);  // beyond a corner
  EXPECT_NEAR(DistanceToMesh(box, V(0.04, 0, 0)), 0.01, 1e-12);             // inside, nearest +x
}

}  // namespace
}  // namespace graspsynth
