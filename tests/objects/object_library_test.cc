// The object library: the committed files are the generator's output, the surfaces are closed
// and outward, the dimensions are the paper's, mugs are real mugs, the pieces cover the solid.
#include <gtest/gtest.h>

#include "geometry/convex_hull.h"
#include "geometry/mesh_io.h"
#include "geometry/sampling.h"
#include "objects/object_library.h"
#include "util/test_util.h"
#include "world/world.h"

namespace graspsynth {
namespace {

using testing::SourceDir;

// Building the library takes seconds; build it once.
const std::vector<ObjectDesign>& Library() {
  static const std::vector<ObjectDesign> library = BuildObjectLibrary();
  return library;
}

const std::filesystem::path kObjects = SourceDir() / "scenes" / "objects";

Mesh LoadCommitted(const std::string& file, Diagnostics* d) {
  auto mesh = LoadMesh(kObjects / file, 1.0, {{file, 0, 0}, ""}, *d);
  EXPECT_TRUE(mesh.has_value()) << file;
  return mesh ? *mesh : Mesh{};
}

std::vector<Mesh> LoadPieces(const std::string& name) {
  Diagnostics d;
  auto parts = LoadMeshParts(kObjects / (name + "_pieces.obj"), 1.0, {{name, 0, 0}, ""}, d);
  EXPECT_TRUE(parts.has_value()) << name;
  return parts ? *parts : std::vector<Mesh>{};
}

TEST(ObjectLibrary, CommittedFilesAreTheGeneratorsOutput) {
  const auto files = ObjectLibraryFiles(Library());
  EXPECT_EQ(files.size(), 8u * 3u);
  for (const auto& [name, contents] : files) {
    EXPECT_TRUE(testing::ReadText(kObjects / name) == contents) << name << " differs from the generator's output; run "
                                                                   "scripts/make_objects.sh";
  }
}

TEST(ObjectLibrary, SurfacesAreClosedWithoutDegenerateTriangles) {
  for (const ObjectDesign& o : Library()) {
    Diagnostics d;
    const Mesh mesh = LoadCommitted(o.name + ".obj", &d);
    EXPECT_TRUE(d.items().empty()) << o.name << ": " << d.FormatWarnings();
    Mesh copy = mesh;
    const MeshReport report = CleanMesh(&copy);
    EXPECT_TRUE(report.watertight()) << o.name;
    EXPECT_FALSE(report.flipped) << o.name << " is stored inside out";
    EXPECT_GT(mesh.SignedVolume(), 0) << o.name;
  }
}

TEST(ObjectLibrary, DimensionsAreThePapers) {
  struct Expected {
    const char* name;
    Eigen::Vector3d size;
    double tolerance;
  };
  const std::vector<Expected> expected{
      {"t_shape", {0.30, 0.05, 0.30}, 1e-6},     {"mug_small", {0.137, 0.106, 0.109}, 0.002},
      {"mug_large", {0.156, 0.102, 0.136}, 0.002}, {"dog_statue", {0.14, 0.26, 0.24}, 0.01},
      {"box_big_1", {0.20, 0.10, 0.20}, 1e-6},   {"box_big_2", {0.30, 0.10, 0.10}, 1e-6},
      {"pitcher", {0.175, 0.118, 0.151}, 0.002}, {"ketchup", {0.057, 0.057, 0.155}, 0.002},
  };
  for (const Expected& e : expected) {
    Diagnostics d;
    const Eigen::Vector3d size = LoadCommitted(std::string(e.name) + ".obj", &d).Bounds().sizes();
    EXPECT_LT((size - e.size).cwiseAbs().maxCoeff(), e.tolerance) << e.name << ": " << size.transpose();
  }
}

TEST(ObjectLibrary, SampleNormalsPointOut) {
  for (const ObjectDesign& o : Library()) {
    Diagnostics d;
    auto geometry = std::make_shared<BodyGeometry>();
    geometry->surface = LoadCommitted(o.name + ".obj", &d);
    const World world({{geometry, Eigen::Isometry3d::Identity(), true}});
    Rng rng(1);
    const DirectedPoints samples = SampleSurface(geometry->surface, 0.005, rng);
    ASSERT_GT(samples.size(), 50u) << o.name;
    int outward = 0;
    for (size_t i = 0; i < samples.size(); ++i) {
      const Eigen::Vector3d probe = samples[i].p + 0.001 * samples[i].n;
      const bool inside = world.IsInsideBody(0, probe);
      outward += !inside;
      // The exact winding number on a subsample.
      if (i % 25 == 0) EXPECT_LT(WindingNumber(geometry->surface, probe), 0.5) << o.name << " sample " << i;
    }
    EXPECT_EQ(outward, static_cast<int>(samples.size())) << o.name;
  }
}

TEST(ObjectLibrary, MugsHaveAWallABottomAnOpenTopAndAHandleWithAHole) {
  struct MugSpec {
    const char* name;
    double radius, height, wall, bottom, handle_reach;
  };
  for (const MugSpec& m : {MugSpec{"mug_small", 0.053, 0.109, 0.005, 0.008, 0.084},
                           MugSpec{"mug_large", 0.051, 0.136, 0.005, 0.008, 0.105}}) {
    Diagnostics d;
    auto geometry = std::make_shared<BodyGeometry>();
    geometry->surface = LoadCommitted(std::string(m.name) + ".obj", &d);
    const World world({{geometry, Eigen::Isometry3d::Identity(), true}});
    const double h = 0.5 * m.height, tol = 3e-4;
    // Open top: straight down the axis onto the inside of the bottom.
    RayHit hit = world.CastRay({0, 0, 0.3}, -Eigen::Vector3d::UnitZ(), 1.0);
    ASSERT_TRUE(hit.hit) << m.name;
    EXPECT_NEAR(hit.p_W.z(), -h + m.bottom, tol) << m.name;
    // The wall has its thickness: from the axis outward along -x, the inner wall; from outside, the outer.
    hit = world.CastRay({0, 0, 0}, -Eigen::Vector3d::UnitX(), 1.0);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.distance, m.radius - m.wall, tol) << m.name;
    hit = world.CastRay({-0.3, 0, 0}, Eigen::Vector3d::UnitX(), 1.0);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.p_W.x(), -m.radius, tol) << m.name;
    // The handle reaches out along +x ...
    hit = world.CastRay({0.3, 0, 0.004}, -Eigen::Vector3d::UnitX(), 1.0);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.p_W.x(), m.handle_reach, 0.002) << m.name;
    // ... and has a hole: a ray along y between the wall and the handle's loop passes through.
    const double hole_x = m.radius + 0.006;
    EXPECT_FALSE(world.CastRay({hole_x, -0.3, 0.004}, Eigen::Vector3d::UnitY(), 0.6).hit) << m.name;
    // The bottom is solid: a ray up from below stops at the outside of the bottom.
    hit = world.CastRay({0.01, 0, -0.3}, Eigen::Vector3d::UnitZ(), 1.0);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.p_W.z(), -h, tol) << m.name;
  }
}

TEST(ObjectLibrary, ConvexPiecesCoverTheSurface) {
  for (const ObjectDesign& o : Library()) {
    Diagnostics d;
    const Mesh surface = LoadCommitted(o.name + ".obj", &d);
    std::vector<HalfSpaces> pieces;
    for (const Mesh& piece : LoadPieces(o.name)) pieces.push_back(HullPlanes(ConvexHull(piece.vertices)));
    ASSERT_FALSE(pieces.empty()) << o.name;
    // Analytic pieces approximate curved walls by chords (< 1 mm); block pieces cover exactly.
    const double tolerance = o.name == "dog_statue" || o.name == "ketchup" || o.name == "t_shape" || o.name.rfind("box", 0) == 0 ? 2e-6 : 1e-3;
    int outside = 0;
    for (const Eigen::Vector3d& v : surface.vertices) {
      bool covered = false;
      for (const HalfSpaces& piece : pieces) covered = covered || piece.Contains(v, tolerance);
      outside += !covered;
    }
    EXPECT_EQ(outside, 0) << o.name << ": " << outside << " of " << surface.vertices.size() << " vertices outside every piece";
  }
}

TEST(ObjectLibrary, EveryObjectHasAPrimitiveDecompositionNearItsBounds) {
  for (const ObjectDesign& o : Library()) {
    ASSERT_FALSE(o.primitives.empty()) << o.name;
    Eigen::AlignedBox3d box;
    for (const PosedPrimitive& p : o.primitives) {
      Mesh m = Tessellate(p.shape, 0.005);
      m.Transform(p.X_BP);
      box.extend(m.Bounds());
    }
    const Eigen::AlignedBox3d surface = o.surface.Bounds();
    EXPECT_LT((box.min() - surface.min()).cwiseAbs().maxCoeff(), 0.02) << o.name;
    EXPECT_LT((box.max() - surface.max()).cwiseAbs().maxCoeff(), 0.02) << o.name;
  }
}

}  // namespace
}  // namespace graspsynth
