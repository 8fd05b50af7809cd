// Surface nets of signed distance functions: closed, on the zero set, outer surface only.
#include "geometry/surface_nets.h"

#include <gtest/gtest.h>

#include <cmath>

namespace graspsynth {
namespace {

using V = Eigen::Vector3d;

TEST(MeshSdfTest, SphereIsClosedOnTheSurfaceAndHasItsVolume) {
  const double r = 0.05;
  const Sdf sphere = [r](const V& p) { return p.norm() - r; };
  Mesh mesh = MeshSdf(sphere, Eigen::AlignedBox3d(V::Constant(-r), V::Constant(r)), 0.004);
  ASSERT_FALSE(mesh.empty());
  const MeshReport report = CleanMesh(&mesh);
  EXPECT_TRUE(report.watertight()) << report.boundary_edges << " boundary, " << report.nonmanifold_edges
                                   << " non-manifold, " << report.misoriented_edges << " misoriented";
  EXPECT_FALSE(report.flipped);  // outward as produced
  for (const V& v : mesh.vertices) ASSERT_LT(std::abs(v.norm() - r), 1e-4) << v.transpose();
  EXPECT_NEAR(mesh.SignedVolume() / (4.0 / 3.0 * M_PI * r * r * r), 1.0, 0.01);
  // Off-centre and a box that is not a cube: same properties.
  const V c(0.013, -0.007, 0.021);
  const Sdf moved = [c, r](const V& p) { return (p - c).norm() - r; };
  Mesh other = MeshSdf(moved, Eigen::AlignedBox3d(c - V(r, r, r), c + V(r, 1.5 * r, r)), 0.0035);
  EXPECT_TRUE(CleanMesh(&other).watertight());
  for (const V& v : other.vertices) ASSERT_LT(std::abs((v - c).norm() - r), 1e-4);
  EXPECT_NEAR(other.SignedVolume() / (4.0 / 3.0 * M_PI * r * r * r), 1.0, 0.01);
}

TEST(MeshSdfTest, UnionOfTwoSpheresHasOnlyItsOuterSurface) {
  const double r = 0.03;
  const V a(-0.02, 0, 0), b(0.02, 0.005, 0);
  const auto da = [a, r](const V& p) { return (p - a).norm() - r; };
  const auto db = [b, r](const V& p) { return (p - b).norm() - r; };
  const Sdf both = [&](const V& p) { return std::min(da(p), db(p)); };
  Eigen::AlignedBox3d box(V(-0.05, -0.03, -0.03), V(0.05, 0.035, 0.03));
  // A cell of 3.1 mm puts no grid node exactly on either sphere (see GridNodesOnTheSurface below).
  Mesh mesh = MeshSdf(both, box, 0.0031);
  const MeshReport report = CleanMesh(&mesh);
  EXPECT_TRUE(report.watertight()) << report.boundary_edges << " boundary, " << report.nonmanifold_edges
                                   << " non-manifold, " << report.misoriented_edges << " misoriented";
  // No vertex lies inside either sphere: the faces where the spheres overlap are not meshed.
  int on_surface = 0;
  for (const V& v : mesh.vertices) {
    ASSERT_GT(da(v), -1e-4) << v.transpose();
    ASSERT_GT(db(v), -1e-4) << v.transpose();
    on_surface += std::abs(std::min(da(v), db(v))) < 1e-4;
  }
  EXPECT_EQ(on_surface, static_cast<int>(mesh.vertices.size()));
  // Volume of the union: two spheres minus the lens they share (distance d between centres).
  const double d = (a - b).norm();
  const double lens = M_PI * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12;
  const double exact = 2 * 4.0 / 3.0 * M_PI * r * r * r - lens;
  EXPECT_NEAR(mesh.SignedVolume() / exact, 1.0, 0.02);
}

// With r = 0.05 and a 2 mm (or 2.5 mm) cell the grid (origin -0.054, -0.055) has nodes exactly on the sphere, e.g.
// (0.03, 0.04, 0). The cells around such a node all place their vertex on the node, so the quads
// there have (near) zero area; CleanMesh drops them and the mesh is no longer closed. MeshSdf
// promises a closed mesh for any cell.
TEST(MeshSdfTest, GridNodesOnTheSurfaceDoNotOpenTheMesh) {
  const double r = 0.05;
  const Sdf sphere = [r](const V& p) { return p.norm() - r; };
  for (double cell : {0.002, 0.0025}) {
    Mesh mesh = MeshSdf(sphere, Eigen::AlignedBox3d(V::Constant(-r), V::Constant(r)), cell);
    const MeshReport report = CleanMesh(&mesh);
    EXPECT_EQ(report.degenerate_dropped, 0) << "cell " << cell;
    EXPECT_TRUE(report.watertight()) << "cell " << cell << ": " << report.boundary_edges << " boundary edges";
  }
  // The same for the union of two spheres at 3 mm, where (-0.02, -0.018, -0.024) is a node on the
  // first sphere (a 3-4-5 triangle from its centre).
  const Eigen::Vector3d a(-0.02, 0, 0), b(0.02, 0.005, 0);
  const Sdf both = [&](const V& p) { return std::min((p - a).norm() - 0.03, (p - b).norm() - 0.03); };
  Mesh mesh = MeshSdf(both, Eigen::AlignedBox3d(V(-0.05, -0.03, -0.03), V(0.05, 0.035, 0.03)), 0.003);
  const MeshReport report = CleanMesh(&mesh);
  EXPECT_TRUE(report.watertight()) << report.boundary_edges << " boundary edges, " << report.degenerate_dropped
                                   << " degenerate triangles dropped";
}

}  // namespace
}  // namespace graspsynth
