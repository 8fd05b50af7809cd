// Loading meshes through assimp (every format the planner is documented to read) and writing OBJ.
#include "geometry/mesh_io.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <sstream>

#include "util/test_util.h"

namespace graspsynth {
namespace {

using ::testing::HasSubstr;
using V = Eigen::Vector3d;

// The unit cube [0, 1]^3 with outward (counter-clockwise from outside) triangles, 1-based as in OBJ.
const char* const kCubeObj =
    "# unit cube\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 3 2\nf 1 4 3\n"   // z = 0
    "f 5 6 7\nf 5 7 8\n"   // z = 1
    "f 1 2 6\nf 1 6 5\n"   // y = 0
    "f 4 8 7\nf 4 7 3\n"   // y = 1
    "f 1 5 8\nf 1 8 4\n"   // x = 0
    "f 2 3 7\nf 2 7 6\n";  // x = 1

const std::array<std::array<int, 3>, 8> kCorners{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
const std::array<std::array<int, 3>, 12> kFaces{{{1, 3, 2}, {1, 4, 3}, {5, 6, 7}, {5, 7, 8}, {1, 2, 6}, {1, 6, 5},
                                                {4, 8, 7}, {4, 7, 3}, {1, 5, 8}, {1, 8, 4}, {2, 3, 7}, {2, 7, 6}}};

// The same cube as ASCII STL (one facet per triangle, vertices repeated).
std::string CubeStl() {
  std::ostringstream out;
  out << "solid cube\n";
  for (const auto& f : kFaces) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (int i : f) {
      const auto& c = kCorners[i - 1];
      out << "      vertex " << c[0] << " " << c[1] << " " << c[2] << "\n";
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid cube\n";
  return out.str();
}

// The same cube as ASCII PLY, with an extra per-vertex property nobody asked for.
std::string CubePly() {
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
         "property float confidence\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& c : kCorners) out << c[0] << " " << c[1] << " " << c[2] << " 0.5\n";
  for (const auto& f : kFaces) out << "3 " << f[0] - 1 << " " << f[1] - 1 << " " << f[2] - 1 << "\n";
  return out.str();
}

const MeshSource kSource{{"scene.yaml", 3, 9}, "object.mesh"};

// Loads with LoadMesh and checks the cube: 12 triangles, closed, volume scale³, no diagnostics.
void ExpectCube(const std::filesystem::path& path, double scale) {
  Diagnostics diag;
  auto mesh = LoadMesh(path, scale, kSource, diag);
  ASSERT_TRUE(mesh) << diag.FormatAll();
  EXPECT_TRUE(diag.items().empty()) << path << ": " << diag.FormatAll();
  EXPECT_EQ(mesh->triangles.size(), 12u) << path;
  EXPECT_EQ(mesh->vertices.size(), 8u) << path;
  EXPECT_NEAR(mesh->SignedVolume(), scale * scale * scale, 1e-12) << path;
  EXPECT_NEAR(mesh->Area(), 6 * scale * scale, 1e-12) << path;
  Mesh copy = *mesh;
  EXPECT_TRUE(CleanMesh(&copy).watertight()) << path;
}

TEST(MeshIoTest, ObjStlPlyCubes) {
  const auto dir = testing::FreshTempDir("mesh_io");
  const auto obj = testing::WriteText(dir / "cube.obj", kCubeObj);
  const auto stl = testing::WriteText(dir / "cube.stl", CubeStl());
  const auto ply = testing::WriteText(dir / "cube.ply", CubePly());
  for (const auto& path : {obj, stl, ply}) {
    ExpectCube(path, 1.0);
    ExpectCube(path, 0.5);
  }
}

TEST(MeshIoTest, ScaleIsApplied) {
  const auto dir = testing::FreshTempDir("mesh_io_scale");
  const auto obj = testing::WriteText(dir / "cube.obj", kCubeObj);
  Diagnostics diag;
  auto mesh = LoadMesh(obj, 0.5, kSource, diag);
  ASSERT_TRUE(mesh);
  EXPECT_NEAR(mesh->SignedVolume(), 0.125, 1e-15);
  EXPECT_TRUE(mesh->Bounds().max().isApprox(V(0.5, 0.5, 0.5)));
}

// Exports a scene read from `source` in assimp format `format_id` and returns the new file.
std::filesystem::path ExportWithAssimp(const std::filesystem::path& source, const std::string& format_id,
                                       const std::filesystem::path& target) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(source.string(), 0);
  EXPECT_NE(scene, nullptr) << importer.GetErrorString();
  if (!scene) return target;
  Assimp::Exporter exporter;
  const aiReturn status = exporter.Export(scene, format_id, target.string());
  EXPECT_EQ(status, aiReturn_SUCCESS) << format_id << ": " << exporter.GetErrorString();
  return target;
}

// The cache of loaded meshes: a hit gives exactly the parts a parse gives; an entry is keyed by
// the file's bytes and the scale; a damaged entry is ignored and written again; a file with a
// problem is never cached and gives the same error every time.
TEST(MeshIoTest, CachedLoadsAreExactlyTheParsedParts) {
  const auto dir = testing::FreshTempDir("mesh_io_cache");
  const auto cache = dir / "cache";
  // Two objects with awkward coordinates, so that any rounding would show.
  std::string text = "o first\n";
  for (int i = 0; i < 8; ++i) text += "v " + std::to_string(0.1 * i + 1.0 / 3) + " " + std::to_string(std::sqrt(2.0) * i) + " " + std::to_string(-0.7 * i * i) + "\n";
  text += "f 1 2 3\nf 1 3 4\nf 5 6 7\nf 5 7 8\no second\nv 0 0 0\nv 1e-7 0 0\nv 0 3.14159265358979 0\nf 9 10 11\n";
  const auto obj = testing::WriteText(dir / "two.obj", text);
  auto load = [&](const std::filesystem::path& c, double scale) {
    Diagnostics d;
    auto parts = LoadMeshParts(obj, scale, kSource, d, c);
    EXPECT_FALSE(d.HasErrors()) << d.FormatAll();
    return parts;
  };
  auto same = [](const std::vector<Mesh>& a, const std::vector<Mesh>& b) {
    if (a.size() != b.size()) return false;
    for (size_t k = 0; k < a.size(); ++k)
      if (a[k].vertices != b[k].vertices || a[k].triangles != b[k].triangles) return false;
    return true;
  };
  auto entries = [&] {
    std::set<std::filesystem::path> found;
    if (std::filesystem::exists(cache))
      for (const auto& e : std::filesystem::directory_iterator(cache)) found.insert(e.path());
    return found;
  };
  const auto parsed = load({}, 0.5);
  ASSERT_TRUE(parsed);
  ASSERT_EQ(parsed->size(), 2u);
  EXPECT_EQ(entries().size(), 0u);
  const auto first = load(cache, 0.5);
  const auto half_entries = entries();
  ASSERT_EQ(half_entries.size(), 1u);
  const auto hit = load(cache, 0.5);
  ASSERT_TRUE(first && hit);
  EXPECT_TRUE(same(*parsed, *first));
  EXPECT_TRUE(same(*parsed, *hit));
  // Another scale is another entry.
  const auto scaled = load(cache, 2.0);
  auto all = entries();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_TRUE(same(*scaled, *load({}, 2.0)));
  // A hit is read from its entry: the scale-2 entry copied over the scale-0.5 one comes back.
  const std::filesystem::path half = *half_entries.begin();
  all.erase(half);
  const std::filesystem::path two = *all.begin();
  const std::string half_bytes = testing::ReadText(half);
  testing::WriteText(half, testing::ReadText(two));
  EXPECT_TRUE(same(*load(cache, 0.5), *scaled));
  testing::WriteText(half, half_bytes);
  // A damaged entry (cut off) is ignored, the file parsed and the entry written whole again.
  for (const auto& e : std::filesystem::directory_iterator(cache)) {
    const std::string whole = testing::ReadText(e.path());
    testing::WriteText(e.path(), whole.substr(0, whole.size() / 2));
  }
  const auto after_damage = load(cache, 0.5);
  ASSERT_TRUE(after_damage);
  EXPECT_TRUE(same(*parsed, *after_damage));
  // Changed bytes: a new entry, the new parts.
  testing::WriteText(obj, text + "f 1 2 4\n");
  const auto changed = load(cache, 0.5);
  ASSERT_TRUE(changed);
  EXPECT_FALSE(same(*changed, *parsed));
  EXPECT_TRUE(same(*changed, *load({}, 0.5)));
  EXPECT_EQ(entries().size(), 3u);
  // A file with a problem: the same error each time, nothing cached.
  const auto bad = testing::WriteText(dir / "nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  for (int k = 0; k < 2; ++k) {
    Diagnostics d;
    EXPECT_FALSE(LoadMeshParts(bad, 1.0, kSource, d, cache));
    EXPECT_NE(d.FormatAll().find("NaN or infinite"), std::string::npos) << d.FormatAll();
  }
  EXPECT_EQ(entries().size(), 3u);
}

TEST(MeshIoTest, GltfGlbAndColladaCubes) {
  const auto dir = testing::FreshTempDir("mesh_io_export");
  const auto obj = testing::WriteText(dir / "cube.obj", kCubeObj);
  for (const auto& [format, name] : std::vector<std::pair<std::string, std::string>>{
           {"gltf2", "cube.gltf"}, {"glb2", "cube.glb"}, {"collada", "cube.dae"}}) {
    SCOPED_TRACE(format);
    const auto path = ExportWithAssimp(obj, format, dir / name);
    ASSERT_TRUE(std::filesystem::exists(path));
    ExpectCube(path, 0.5);
  }
}

TEST(MeshIoTest, MissingMaterialLibraryStillLoads) {
  const auto dir = testing::FreshTempDir("mesh_io_mtl");
  const auto obj = testing::WriteText(dir / "cube.obj", std::string("mtllib missing.mtl\nusemtl x\n") + kCubeObj);
  ExpectCube(obj, 1.0);
}

TEST(MeshIoTest, DegenerateTriangleIsDroppedWithAWarning) {
  const auto dir = testing::FreshTempDir("mesh_io_degenerate");
  // A collinear extra face (0,0,0), (1,0,0), (2,0,0): zero area.
  const auto obj = testing::WriteText(dir / "cube.obj", std::string(kCubeObj) + "v 2 0 0\nf 1 2 9\n");
  Diagnostics diag;
  auto mesh = LoadMesh(obj, 1.0, kSource, diag);
  ASSERT_TRUE(mesh) << diag.FormatAll();
  EXPECT_FALSE(diag.HasErrors());
  ASSERT_EQ(diag.items().size(), 1u) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(), "scene.yaml:3:9: warning: at 'object.mesh': mesh '" + obj.string() +
                                          "': dropped 1 degenerate triangle(s)");
  EXPECT_EQ(mesh->triangles.size(), 12u);
  EXPECT_NEAR(mesh->SignedVolume(), 1.0, 1e-12);
}

TEST(MeshIoTest, OpenMeshLoadsWithAWarning) {
  const auto dir = testing::FreshTempDir("mesh_io_open");
  std::string text = kCubeObj;
  // Remove the two x = 1 faces (the last two lines).
  text = text.substr(0, text.find("f 2 3 7"));
  const auto obj = testing::WriteText(dir / "open.obj", text);
  Diagnostics diag;
  auto mesh = LoadMesh(obj, 1.0, kSource, diag);
  ASSERT_TRUE(mesh) << diag.FormatAll();
  EXPECT_EQ(mesh->triangles.size(), 10u);
  ASSERT_EQ(diag.items().size(), 1u) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].severity, Severity::kWarning);
  EXPECT_THAT(diag.items()[0].Format(),
              HasSubstr("mesh '" + obj.string() + "': is not watertight (4 boundary, 0 non-manifold, 0 misoriented "
                        "edges); inside tests, normals and clearance maps may be unreliable"));
}

// A well-formed OBJ with points or lines but no faces is readable; it must be reported as having
// no triangles (the documented error), not as a file assimp cannot read.
TEST(MeshIoTest, FileWithoutFacesIsAnError) {
  const auto dir = testing::FreshTempDir("mesh_io_nofaces");
  for (const std::string& text : {std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n"),
                                  std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n")}) {
    const auto obj = testing::WriteText(dir / "nofaces.obj", text);
    Diagnostics diag;
    EXPECT_FALSE(LoadMesh(obj, 1.0, kSource, diag).has_value());
    ASSERT_EQ(diag.error_count(), 1) << diag.FormatAll();
    EXPECT_EQ(diag.items()[0].Format(), "scene.yaml:3:9: error: at 'object.mesh': mesh '" + obj.string() +
                                            "': has no triangles (expected a mesh with at least one triangle)")
        << text;
  }
}

TEST(MeshIoTest, OnlyDegenerateFacesIsAnError) {
  const auto dir = testing::FreshTempDir("mesh_io_flat");
  const auto obj = testing::WriteText(dir / "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  Diagnostics diag;
  EXPECT_FALSE(LoadMesh(obj, 1.0, kSource, diag).has_value());
  ASSERT_EQ(diag.error_count(), 1) << diag.FormatAll();
  EXPECT_THAT(diag.FormatAll(), HasSubstr("has no triangles with non-zero area"));
}

TEST(MeshIoTest, MissingFileIsAnError) {
  const auto dir = testing::FreshTempDir("mesh_io_missing");
  Diagnostics diag;
  EXPECT_FALSE(LoadMesh(dir / "absent.obj", 1.0, kSource, diag).has_value());
  ASSERT_EQ(diag.error_count(), 1);
  EXPECT_EQ(diag.items()[0].Format(), "scene.yaml:3:9: error: at 'object.mesh': mesh '" + (dir / "absent.obj").string() +
                                          "': file does not exist");
}

TEST(MeshIoTest, UnreadableFileIsAnError) {
  const auto dir = testing::FreshTempDir("mesh_io_garbage");
  const auto path = testing::WriteText(dir / "garbage.xyzmesh", "this is not a mesh\n");
  Diagnostics diag;
  EXPECT_FALSE(LoadMesh(path, 1.0, kSource, diag).has_value());
  ASSERT_EQ(diag.error_count(), 1);
  EXPECT_THAT(diag.items()[0].Format(), HasSubstr("': cannot be read as a mesh ("));
  EXPECT_THAT(diag.items()[0].Format(), HasSubstr("expected a mesh file assimp reads: OBJ, STL, PLY"));
}

TEST(MeshIoTest, NanCoordinatesInObjAreAnError) {
  const auto dir = testing::FreshTempDir("mesh_io_nan_obj");
  std::string text = kCubeObj;
  text.replace(text.find("v 1 1 1"), 7, "v nan 1 1");
  const auto obj = testing::WriteText(dir / "nan.obj", text);
  Diagnostics diag;
  EXPECT_FALSE(LoadMesh(obj, 1.0, kSource, diag).has_value());
  ASSERT_EQ(diag.error_count(), 1) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(), "scene.yaml:3:9: error: at 'object.mesh': mesh '" + obj.string() +
                                          "': has vertex coordinates that are NaN or infinite (expected finite numbers)");
}

TEST(MeshIoTest, NanCoordinatesInPlyAreAnError) {
  const auto dir = testing::FreshTempDir("mesh_io_nan_ply");
  std::string text = CubePly();
  text.replace(text.find("1 1 1 0.5"), 9, "nan 1 1 0.5");
  const auto ply = testing::WriteText(dir / "nan.ply", text);
  Diagnostics diag;
  EXPECT_FALSE(LoadMesh(ply, 1.0, kSource, diag).has_value());
  ASSERT_EQ(diag.error_count(), 1) << diag.FormatAll();
  EXPECT_THAT(diag.items()[0].Format(), HasSubstr("NaN or infinite"));
}

TEST(MeshIoTest, ObjGroupsAreParts) {
  const auto dir = testing::FreshTempDir("mesh_io_parts");
  const auto obj = testing::WriteText(dir / "two.obj",
                                      "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
                                      "o second\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\nf 4 5 6\nf 5 7 6\n");
  Diagnostics diag;
  auto parts = LoadMeshParts(obj, 2.0, kSource, diag);
  ASSERT_TRUE(parts) << diag.FormatAll();
  EXPECT_TRUE(diag.items().empty()) << diag.FormatAll();
  ASSERT_EQ(parts->size(), 2u);
  EXPECT_EQ((*parts)[0].triangles.size(), 1u);
  EXPECT_EQ((*parts)[1].triangles.size(), 2u);
  EXPECT_NEAR((*parts)[0].Area(), 2.0, 1e-12);  // scaled by 2: area × 4
  EXPECT_NEAR((*parts)[1].Area(), 4.0, 1e-12);
  for (const V& v : (*parts)[1].vertices) EXPECT_EQ(v.z(), 2.0);
}

TEST(ObjTextTest, GoldenText) {
  Mesh tri;
  tri.vertices = {V(0, 0, 0), V(1.25, -1e-7, 0), V(0.0000004, 0.1234567, -2)};
  tri.triangles = {Eigen::Vector3i(0, 1, 2)};
  Mesh tri2 = tri;
  EXPECT_EQ(ObjText({{"a", tri}, {"b", tri2}}, "made by a test\nsecond line"),
            "# made by a test\n# second line\n"
            "o a\nv 0.000000 0.000000 0.000000\nv 1.250000 0.000000 0.000000\nv 0.000000 0.123457 -2.000000\n"
            "f 1 2 3\n"
            "o b\nv 0.000000 0.000000 0.000000\nv 1.250000 0.000000 0.000000\nv 0.000000 0.123457 -2.000000\n"
            "f 4 5 6\n");
}

TEST(ObjTextTest, ReloadsToTheSameGeometry) {
  // Two parts with coordinates that need all six decimals.
  Mesh a, b;
  a.vertices = {V(0.0123456, -0.1, 0.2), V(0.3, 0.4000004, -0.5), V(-0.6, 0.7, 0.8), V(0.9, -0.95, 0.05)};
  a.triangles = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 2, 3)};
  b.vertices = {V(1, 1, 1), V(1.5, 1, 1), V(1, 1.5, 1)};
  b.triangles = {Eigen::Vector3i(0, 1, 2)};
  const auto dir = testing::FreshTempDir("obj_text");
  const auto path = testing::WriteText(dir / "out.obj", ObjText({{"a", a}, {"b", b}}, "test"));
  Diagnostics diag;
  auto parts = LoadMeshParts(path, 1.0, kSource, diag);
  ASSERT_TRUE(parts) << diag.FormatAll();
  ASSERT_EQ(parts->size(), 2u);
  const std::vector<const Mesh*> originals{&a, &b};
  for (size_t k = 0; k < 2; ++k) {
    const Mesh& in = *originals[k];
    const Mesh& out = (*parts)[k];
    ASSERT_EQ(out.triangles.size(), in.triangles.size());
    EXPECT_EQ(out.vertices.size(), in.vertices.size());
    // Triangle by triangle, corner by corner (assimp may renumber vertices, not faces).
    for (size_t t = 0; t < in.triangles.size(); ++t)
      for (int c = 0; c < 3; ++c) {
        const V& p = in.vertices[in.triangles[t][c]];
        const V& q = out.vertices[out.triangles[t][c]];
        EXPECT_LT((p - q).cwiseAbs().maxCoeff(), 1e-6) << p.transpose() << " vs " << q.transpose();
      }
  }
}

}  // namespace
}  // namespace graspsynth
