// Surface and hull sampling: normals, spacing, coverage, density and determinism, checked by brute
// force over every pair of samples.
#include "geometry/sampling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/convex_hull.h"
#include "geometry/primitive.h"

namespace graspsynth {
namespace {

using V = Eigen::Vector3d;

// The exact projector SampleSceneObject uses for primitives.
SurfaceProjector Projector(const Primitive& shape) {
  return [shape](DirectedPoint* dp) { shape.ProjectToSurface(dp->p, &dp->p, &dp->n); };
}

// The smallest distance between two samples whose normals are within 60° (what the spacing rule
// forbids below s).
double ClosestConflictingPair(const DirectedPoints& samples) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < samples.size(); ++i)
    for (size_t j = i + 1; j < samples.size(); ++j)
      if (samples[i].n.dot(samples[j].n) > 0.5) best = std::min(best, (samples[i].p - samples[j].p).norm());
  return best;
}

TEST(SampleSurfaceTest, SphereNormalsSpacingCoverageAndCount) {
  const double r = 0.05, s = 0.005;
  const Primitive sphere = Primitive::Sphere(r);
  const Mesh mesh = Tessellate(sphere);
  Rng rng(20080101);
  const DirectedPoints samples = SampleSurface(mesh, s, rng, Projector(sphere));
  ASSERT_FALSE(samples.empty());

  // Normals radial, points on the sphere.
  for (const DirectedPoint& dp : samples) {
    ASSERT_NEAR(dp.p.norm(), r, 1e-12);
    ASSERT_LT((dp.n - dp.p.normalized()).norm(), 1e-3);
  }
  // Spacing: no two samples with similar normals closer than s.
  EXPECT_GE(ClosestConflictingPair(samples), s);
  // Coverage: every random surface point has a sample within 1.6·s.
  Rng probe(5);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const V x = r * (probe.UniformRotation() * V::UnitZ());
    double nearest = std::numeric_limits<double>::infinity();
    for (const DirectedPoint& dp : samples) nearest = std::min(nearest, (dp.p - x).norm());
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 1.6 * s);
  // Count: random sequential adsorption at 12 candidates per s² ends below the jamming density
  // (about 0.7 per s²). Measured on this sphere: 760 samples for 0.7·area/s² = 880 with seed
  // 20080101, and 743-773 for seeds 1-3, i.e. 0.84-0.88 of the estimate. The ±25% tolerance
  // covers that with room for other seeds, and still catches a wrong spacing (a factor 2 in s is
  // a factor 4 in count).
  const double expected = 0.7 * 4 * M_PI * r * r / (s * s);
  EXPECT_NEAR(samples.size() / expected, 1.0, 0.25) << samples.size() << " samples, expected about " << expected;
}

TEST(SampleSurfaceTest, DeterministicForASeed) {
  const Primitive sphere = Primitive::Sphere(0.03);
  const Mesh mesh = Tessellate(sphere);
  Rng a(42), b(42), c(43);
  const DirectedPoints sa = SampleSurface(mesh, 0.004, a, Projector(sphere));
  const DirectedPoints sb = SampleSurface(mesh, 0.004, b, Projector(sphere));
  const DirectedPoints sc = SampleSurface(mesh, 0.004, c, Projector(sphere));
  ASSERT_EQ(sa.size(), sb.size());
  for (size_t i = 0; i < sa.size(); ++i) {
    ASSERT_EQ(sa[i].p, sb[i].p);
    ASSERT_EQ(sa[i].n, sb[i].n);
  }
  ASSERT_FALSE(sc.empty());
  EXPECT_NE(sa[0].p, sc[0].p);
}

TEST(SampleSurfaceTest, ExistingSamplesSuppressNewOnesButAreNotReturned) {
  const Mesh box = Tessellate(Primitive::Box(V(0.04, 0.04, 0.04)));
  Rng rng(1);
  const DirectedPoints first = SampleSurface(box, 0.005, rng);
  const DirectedPoints second = SampleSurface(box, 0.005, rng, {}, first);
  // The surface is (nearly) saturated by the first pass, so the second adds only gap fillers,
  // and none of them violates the spacing against the first.
  EXPECT_LT(second.size(), first.size() / 10 + 1);
  DirectedPoints all = first;
  all.insert(all.end(), second.begin(), second.end());
  EXPECT_GE(ClosestConflictingPair(all), 0.005);
}

// SampleObject documents hull samples "only where it is away from the surface". On a cube the hull
// is the surface, so there should be (almost) none. Measured: the hull pass fills the gaps the
// surface pass left (candidates more than s from any surface sample), giving hull samples lying
// exactly on the surface: 12-27 per ~400 surface samples (3-7%) over seeds 1-8.
TEST(SampleObjectTest, CubeHasAlmostNoHullSamples) {
  const Mesh cube = Tessellate(Primitive::Box(V(0.05, 0.05, 0.05)));
  Rng rng(7);
  const ObjectSamples samples = SampleObject(cube, 0.005, rng);
  ASSERT_GT(samples.surface.size(), 300u);
  EXPECT_EQ(samples.combined.size(), samples.surface.size() + samples.hull.size());
  int on_surface = 0;
  for (const DirectedPoint& dp : samples.hull) on_surface += DistanceToMesh(cube, dp.p) < 1e-9;
  EXPECT_LE(on_surface, samples.surface.size() / 100)
      << on_surface << " of " << samples.hull.size() << " hull samples lie on the surface (" << samples.surface.size()
      << " surface samples)";
}

TEST(SampleObjectTest, ProjectedSamplesOfEveryPrimitiveHaveUnitNormals) {
  // Face points a rounding error outside a box once got a zero normal (p minus its clamp).
  for (const Primitive& shape : {Primitive::Box(V(0.05, 0.05, 0.05)), Primitive::Box(V(0.1, 0.03, 0.07)),
                                 Primitive::Cylinder(0.03, 0.1), Primitive::Cone(0.04, 0.1), Primitive::Sphere(0.03),
                                 Primitive::Capsule(0.02, 0.06)}) {
    Rng rng(3);
    const ObjectSamples samples = SampleObject(Tessellate(shape), 0.005, rng, Projector(shape));
    for (const DirectedPoint& dp : samples.surface) ASSERT_NEAR(dp.n.norm(), 1.0, 1e-12) << shape.TypeName() << " " << dp.p.transpose();
  }
}

// A U-shaped solid, extruded along y: the polygon (in x, z, units of `u`) runs counter-clockwise
// around a notch x in [1, 2], z in [1, 3]; the caps are triangulated by hand without T-junctions.
Mesh UShape(double u, double depth) {
  const std::vector<Eigen::Vector2d> polygon{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 3},
                                             {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  const std::vector<Eigen::Vector3i> cap{{0, 1, 7}, {0, 7, 8}, {0, 8, 9}, {1, 2, 6}, {1, 6, 7},
                                         {3, 4, 5}, {3, 5, 6}, {3, 6, 2}};
  const int n = static_cast<int>(polygon.size());
  Mesh m;
  for (double y : {0.0, depth})
    for (const auto& q : polygon) m.vertices.emplace_back(u * q.x(), y, u * q.y());
  // Counter-clockwise in (x, z) faces -y: the front cap as listed, the back cap reversed.
  for (const auto& t : cap) {
    m.triangles.emplace_back(t[0], t[1], t[2]);
    m.triangles.emplace_back(n + t[0], n + t[2], n + t[1]);
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.emplace_back(i, n + i, n + j);
    m.triangles.emplace_back(i, n + j, j);
  }
  return m;
}

TEST(SampleObjectTest, ConcaveSolidGetsHullSamplesOverItsNotch) {
  const double u = 0.02, depth = 0.04, s = 0.004;
  Mesh shape = UShape(u, depth);
  const MeshReport report = CleanMesh(&shape);
  ASSERT_TRUE(report.watertight());
  ASSERT_FALSE(report.flipped);
  ASSERT_NEAR(shape.SignedVolume(), 7 * u * u * depth, 1e-12);

  Rng rng(3);
  const ObjectSamples samples = SampleObject(shape, s, rng);
  ASSERT_FALSE(samples.hull.empty());
  const Mesh hull = ConvexHull(shape.vertices);
  const HalfSpaces planes = HullPlanes(hull);
  // The region of the hull away from the surface: the lid over the notch (z = 3u) and the notch's
  // front and back faces (y = 0, y = depth), all with x in [u, 2u]. Hull samples that lie on the
  // surface itself (gap fillers, see CubeHasAlmostNoHullSamples) are counted apart.
  int off_surface = 0, over_notch = 0, on_lid = 0;
  for (const DirectedPoint& dp : samples.hull) {
    // On the hull: inside every plane and on one of them.
    ASSERT_TRUE(planes.Contains(dp.p, 1e-12));
    double closest_plane = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < planes.normals.size(); ++k)
      closest_plane = std::min(closest_plane, std::abs(planes.normals[k].dot(dp.p) - planes.offsets[k]));
    ASSERT_LT(closest_plane, 1e-12);
    if (DistanceToMesh(shape, dp.p) < 1e-9) continue;
    ++off_surface;
    const bool in_notch_x = dp.p.x() > u && dp.p.x() < 2 * u;
    const bool lid = std::abs(dp.p.z() - 3 * u) < 1e-12 && in_notch_x;
    const bool sides =
        (std::abs(dp.p.y()) < 1e-12 || std::abs(dp.p.y() - depth) < 1e-12) && in_notch_x && dp.p.z() > u;
    over_notch += lid || sides;
    if (lid) {
      ++on_lid;
      EXPECT_TRUE(dp.n.isApprox(V::UnitZ(), 1e-12)) << dp.n.transpose();
    }
  }
  // Every hull sample away from the surface is over the notch.
  EXPECT_EQ(over_notch, off_surface);
  EXPECT_GT(off_surface, 0);
  // The lid (u × depth) is covered at about the surface density 0.7/s² (50 samples); at least
  // half of that must be there.
  EXPECT_GE(on_lid, 0.5 * 0.7 * u * depth / (s * s)) << on_lid;
}

TEST(SampleSurfaceTest, BothSidesOfAThinWallAreSampled) {
  // A plate 3 mm thick sampled at 5 mm: the faces are closer than s but their normals are
  // opposite, so neither suppresses the other.
  const double s = 0.005, side = 0.05;
  const Mesh plate = Tessellate(Primitive::Box(V(side, side, 0.003)));
  Rng rng(9);
  const DirectedPoints samples = SampleSurface(plate, s, rng);
  int top = 0, bottom = 0;
  for (const DirectedPoint& dp : samples) {
    top += dp.n.z() > 0.99;
    bottom += dp.n.z() < -0.99;
  }
  const double expected = 0.7 * side * side / (s * s);  // about 70 per face
  EXPECT_GT(top, 0.75 * expected) << top;
  EXPECT_GT(bottom, 0.75 * expected) << bottom;
  EXPECT_LT(std::abs(top - bottom), 0.25 * expected) << top << " vs " << bottom;
}

}  // namespace
}  // namespace graspsynth
