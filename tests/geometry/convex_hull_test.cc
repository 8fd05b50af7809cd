// Convex hulls through qhull, checked against the points they were built from.
#include "geometry/convex_hull.h"

#include <gtest/gtest.h>

#include "core/pose.h"

namespace graspsynth {
namespace {

using V = Eigen::Vector3d;

TEST(ConvexHullTest, RandomPointsInACube) {
  Rng rng(13);
  std::vector<V> points;
  for (int i = 0; i < 500; ++i) points.emplace_back(rng.Uniform(), rng.Uniform(), rng.Uniform());
  Mesh hull = ConvexHull(points);
  ASSERT_FALSE(hull.empty());
  const HalfSpaces planes = HullPlanes(hull);
  EXPECT_EQ(planes.normals.size(), hull.triangles.size());
  for (const V& p : points) ASSERT_TRUE(planes.Contains(p, 1e-9)) << p.transpose();
  // Normals are unit; the hull is outward and its volume is at most the cube's.
  for (const V& n : planes.normals) ASSERT_NEAR(n.norm(), 1.0, 1e-12);
  EXPECT_GT(hull.SignedVolume(), 0.9);
  EXPECT_LE(hull.SignedVolume(), 1.0);
  // Hull vertices are input points, and the extreme point in any direction is a hull vertex.
  for (const V& v : hull.vertices) ASSERT_NE(std::find(points.begin(), points.end(), v), points.end());
  for (int i = 0; i < 200; ++i) {
    const V d = rng.UniformRotation() * V::UnitZ();
    const V* best = &points[0];
    for (const V& p : points)
      if (p.dot(d) > best->dot(d)) best = &p;
    ASSERT_NE(std::find(hull.vertices.begin(), hull.vertices.end(), *best), hull.vertices.end());
  }
  // Euler: a closed triangulated sphere has V - E + F = 2, E = 3F/2.
  Mesh copy = hull;
  const MeshReport report = CleanMesh(&copy);
  EXPECT_TRUE(report.watertight());
  EXPECT_FALSE(report.flipped);
  EXPECT_EQ(2 * static_cast<int>(hull.vertices.size()) - static_cast<int>(hull.triangles.size()), 4);
  // Points outside are outside.
  EXPECT_FALSE(planes.Contains(V(0.5, 0.5, 1.01)));
  EXPECT_FALSE(planes.Contains(V(-0.01, 0.5, 0.5)));
  EXPECT_TRUE(planes.Contains(V(0.5, 0.5, 0.5)));
}

TEST(ConvexHullTest, CubeCornersAndInteriorPoints) {
  std::vector<V> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  Rng rng(2);
  for (int i = 0; i < 100; ++i) points.emplace_back(rng.Uniform(0.1, 0.9), rng.Uniform(0.1, 0.9), rng.Uniform(0.1, 0.9));
  // Points on faces (not corners) are not hull vertices either.
  points.emplace_back(0.5, 0.5, 1.0);
  points.emplace_back(0.0, 0.3, 0.6);
  const Mesh hull = ConvexHull(points);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);
  EXPECT_NEAR(hull.SignedVolume(), 1.0, 1e-12);
  EXPECT_NEAR(hull.Area(), 6.0, 1e-12);
  Mesh copy = hull;
  EXPECT_TRUE(CleanMesh(&copy).watertight());
}

TEST(ConvexHullTest, DegenerateInputGivesAnEmptyHull) {
  EXPECT_TRUE(ConvexHull({V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)}).empty());
  // Coplanar points.
  std::vector<V> flat;
  Rng rng(4);
  for (int i = 0; i < 50; ++i) flat.emplace_back(rng.Uniform(), rng.Uniform(), 0.25);
  EXPECT_TRUE(ConvexHull(flat).empty());
  // A tetrahedron is its own hull.
  const Mesh tet = ConvexHull({V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0, 0, 1)});
  EXPECT_EQ(tet.triangles.size(), 4u);
  EXPECT_NEAR(tet.SignedVolume(), 1.0 / 6.0, 1e-15);
}

}  // namespace
}  // namespace graspsynth
