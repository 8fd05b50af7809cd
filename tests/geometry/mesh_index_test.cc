// The mesh index's closest point equals brute force over every triangle.
#include <gtest/gtest.h>

#include <random>

#include "geometry/mesh_index.h"
#include "geometry/primitive.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

TEST(MeshIndex, ClosestPointEqualsBruteForce) {
  std::mt19937_64 rng(testing::TestSeed(5));
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  // A closed tessellated capsule plus random loose triangles: big and small, near and far.
  Mesh mesh = Tessellate(Primitive::Capsule(0.03, 0.1), 0.004);
  for (int i = 0; i < 200; ++i) {
    const int base = static_cast<int>(mesh.vertices.size());
    for (int k = 0; k < 3; ++k) mesh.vertices.emplace_back(u(rng), u(rng), u(rng));
    mesh.triangles.emplace_back(base, base + 1, base + 2);
  }
  const MeshIndex index(mesh);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng));
    const MeshIndex::Closest c = index.ClosestPoint(p);
    EXPECT_NEAR(c.distance, DistanceToMesh(mesh, p), 1e-12);
    const Eigen::Vector3i& t = mesh.triangles[c.triangle];
    EXPECT_NEAR((ClosestPointOnTriangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]) - c.point).norm(),
                0.0, 1e-15);
  }
}

}  // namespace
}  // namespace graspsynth
