#include "geometry/mesh_io.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/content_hash.h"
#include "core/files.h"

namespace graspsynth {

namespace {

// For a file that starts like a PLY (its first line begins with "ply"), what is wrong with its header ("" if
// nothing, or if it is no PLY): it must end with an end_header line within its first megabyte.
std::string PlyHeaderProblem(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) return "";  // assimp takes any "ply..." for a PLY
  size_t read = line.size() + 1;
  while (std::getline(in, line) && read < (1u << 20)) {
    read += line.size() + 1;
    if (line == "end_header" || line == "end_header\r") return "";
  }
  return "is a PLY file whose header has no end_header line (expected the header to end with one)";
}

std::optional<std::vector<Mesh>> ParseMeshParts(const std::filesystem::path& path, double scale,
                                                const MeshSource& source, Diagnostics& diagnostics);

// ---- The mesh cache: one file per entry, "graspsynth mesh cache 1\n", then the part count and
// each part's vertex and triangle counts, doubles and indices (native byte order), then the FNV-1a
// hash of everything before it. ----

constexpr char kCacheMagic[] = "graspsynth mesh cache 1\n";

template <class T>
void Put(std::string* out, const T& value) {
  out->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

std::string CacheBytes(const std::vector<Mesh>& parts) {
  std::string out = kCacheMagic;
  Put(&out, static_cast<uint64_t>(parts.size()));
  for (const Mesh& m : parts) {
    Put(&out, static_cast<uint64_t>(m.vertices.size()));
    Put(&out, static_cast<uint64_t>(m.triangles.size()));
    for (const Eigen::Vector3d& v : m.vertices) Put(&out, v.x()), Put(&out, v.y()), Put(&out, v.z());
    for (const Eigen::Vector3i& t : m.triangles) Put(&out, static_cast<int32_t>(t[0])), Put(&out, static_cast<int32_t>(t[1])), Put(&out, static_cast<int32_t>(t[2]));
  }
  ContentHash h;
  h.Bytes(out.data(), out.size());
  out += h.Hex();
  return out;
}

// The parts of a cache entry, or nullopt unless it reads back whole and its hash matches.
std::optional<std::vector<Mesh>> FromCacheBytes(const std::string& bytes) {
  const size_t magic = sizeof(kCacheMagic) - 1;
  if (bytes.size() < magic + 8 + 16 || bytes.compare(0, magic, kCacheMagic) != 0) return std::nullopt;
  const size_t body = bytes.size() - 16;
  ContentHash h;
  h.Bytes(bytes.data(), body);
  if (bytes.compare(body, 16, h.Hex()) != 0) return std::nullopt;
  size_t at = magic;
  auto get = [&](auto* value) {
    if (at + sizeof(*value) > body) return false;
    std::memcpy(value, bytes.data() + at, sizeof(*value));
    at += sizeof(*value);
    return true;
  };
  uint64_t count = 0;
  if (!get(&count) || count > body) return std::nullopt;
  std::vector<Mesh> parts(count);
  for (Mesh& m : parts) {
    uint64_t nv = 0, nt = 0;
    if (!get(&nv) || !get(&nt) || nv > body / 24 || nt > body / 12) return std::nullopt;
    m.vertices.resize(nv);
    m.triangles.resize(nt);
    for (Eigen::Vector3d& v : m.vertices)
      if (!get(&v.x()) || !get(&v.y()) || !get(&v.z())) return std::nullopt;
    for (Eigen::Vector3i& t : m.triangles) {
      int32_t a = 0, b = 0, c = 0;
      if (!get(&a) || !get(&b) || !get(&c)) return std::nullopt;
      if (a < 0 || b < 0 || c < 0 || static_cast<uint64_t>(std::max({a, b, c})) >= nv) return std::nullopt;
      t = Eigen::Vector3i(a, b, c);
    }
  }
  if (at != body) return std::nullopt;
  return parts;
}

}  // namespace

std::filesystem::path DefaultMeshCache() {
  if (const char* off = std::getenv("GRASPSYNTH_MESH_CACHE"); off && std::string(off) == "off") return {};
  return CacheDir() / "meshes";
}

std::optional<std::vector<Mesh>> LoadMeshParts(const std::filesystem::path& path, double scale,
                                               const MeshSource& source, Diagnostics& diagnostics) {
  return ParseMeshParts(path, scale, source, diagnostics);
}

std::optional<std::vector<Mesh>> LoadMeshParts(const std::filesystem::path& path, double scale,
                                               const MeshSource& source, Diagnostics& diagnostics,
                                               const std::filesystem::path& cache) {
  std::error_code ec;
  if (cache.empty() || !std::filesystem::is_regular_file(path, ec)) return ParseMeshParts(path, scale, source, diagnostics);
  std::string bytes;
  try {
    bytes = ReadFile(path);
  } catch (const std::exception&) {
    return ParseMeshParts(path, scale, source, diagnostics);
  }
  ContentHash key;
  key.Text(kCacheMagic);
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  key.Text(extension);
  key.Bytes(&scale, sizeof(scale));
  key.Bytes(bytes.data(), bytes.size());
  const std::filesystem::path entry = cache / (key.Hex() + ".mesh");
  if (std::filesystem::is_regular_file(entry, ec)) {
    try {
      if (auto parts = FromCacheBytes(ReadFile(entry))) return parts;
    } catch (const std::exception&) {
      // unreadable: parsed and written again below
    }
  }
  auto parts = ParseMeshParts(path, scale, source, diagnostics);
  if (parts) {
    try {
      std::filesystem::create_directories(cache);
      WriteFileAtomically(entry, CacheBytes(*parts));
    } catch (const std::exception&) {
      // a cache that cannot be written only costs the next load a parse
    }
  }
  return parts;
}

namespace {

std::optional<std::vector<Mesh>> ParseMeshParts(const std::filesystem::path& path, double scale,
                                                const MeshSource& source, Diagnostics& diagnostics) {
  auto error = [&](const std::string& message) {
    diagnostics.Error(source.where, source.key_path, "mesh '" + path.string() + "': " + message);
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    error("file does not exist");
    return std::nullopt;
  }
  // assimp 5.2's PLY reader loops for ever on a header without its end_header line (found by
  // fuzzing): such a header is refused before assimp sees it.
  if (const std::string problem = PlyHeaderProblem(path); !problem.empty()) {
    error(problem);
    return std::nullopt;
  }
  // Points and lines end up in meshes of their own (SortByPType) whose faces are skipped below:
  // removing them in assimp would fail the whole import of a file that has no triangles.
  // The file is read and checked before any post-processing step, which assimp 5.2 runs on
  // trust: ValidateDataStructure refuses faces that name vertices the file lacks (a truncated
  // binary PLY crashed Triangulate), and the checks below what it lets through (found by
  // fuzzing). Then triangulation, the split by primitive type and the joining of vertices.
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
  auto unreadable = [&] {
    error(std::string("cannot be read as a mesh (") + importer.GetErrorString() +
          "; expected a mesh file assimp reads: OBJ, STL, PLY, glTF/GLB, DAE, ...)");
  };
  if (scene == nullptr || scene->mRootNode == nullptr) {
    unreadable();
    return std::nullopt;
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* ai = scene->mMeshes[m];
    // Non-finite coordinates, before vertices are joined: joining may fold a NaN vertex into
    // another and leave only a degenerate triangle to show for it.
    for (unsigned v = 0; v < ai->mNumVertices; ++v) {
      const aiVector3D& p = ai->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        error("has vertex coordinates that are NaN or infinite (expected finite numbers)");
        return std::nullopt;
      }
    }
    // Every face has vertices, and the primitive types the mesh claims are those of its faces
    // (Triangulate aborts on faces without vertices under a polygon flag, which a malformed PLY
    // header gives).
    unsigned types = 0;
    for (unsigned f = 0; f < ai->mNumFaces; ++f) {
      const unsigned n = ai->mFaces[f].mNumIndices;
      if (n == 0) {
        error("is malformed: it has a face without vertices (expected a well-formed file)");
        return std::nullopt;
      }
      types |= n == 1 ? aiPrimitiveType_POINT : n == 2 ? aiPrimitiveType_LINE : n == 3 ? aiPrimitiveType_TRIANGLE : aiPrimitiveType_POLYGON;
    }
    const unsigned kinds = aiPrimitiveType_POINT | aiPrimitiveType_LINE | aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON;
    if ((ai->mPrimitiveTypes & kinds) != types) {
      error("is malformed: a mesh's faces are not of the kinds it declares (expected a well-formed file)");
      return std::nullopt;
    }
  }
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType);
  if (scene != nullptr) scene = importer.ApplyPostProcessing(aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    unreadable();
    return std::nullopt;
  }

  // Walk the node tree so that node transforms apply and every mesh stays its own part.
  std::vector<Mesh> parts;
  bool non_finite = false;
  std::function<void(const aiNode*, const aiMatrix4x4&)> walk = [&](const aiNode* node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 transform = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* ai = scene->mMeshes[node->mMeshes[m]];
      Mesh part;
      part.vertices.reserve(ai->mNumVertices);
      for (unsigned v = 0; v < ai->mNumVertices; ++v) {
        const aiVector3D p = transform * ai->mVertices[v];
        const Eigen::Vector3d q(p.x * scale, p.y * scale, p.z * scale);
        if (!q.allFinite()) non_finite = true;
        part.vertices.push_back(q);
      }
      for (unsigned f = 0; f < ai->mNumFaces; ++f) {
        const aiFace& face = ai->mFaces[f];
        if (face.mNumIndices != 3) continue;
        part.triangles.emplace_back(face.mIndices[0], face.mIndices[1], face.mIndices[2]);
      }
      if (!part.triangles.empty()) parts.push_back(std::move(part));
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) walk(node->mChildren[c], transform);
  };
  walk(scene->mRootNode, aiMatrix4x4());

  if (non_finite) {
    error("has vertex coordinates that are NaN or infinite (expected finite numbers)");
    return std::nullopt;
  }
  if (parts.empty()) {
    error("has no triangles (expected a mesh with at least one triangle)");
    return std::nullopt;
  }
  return parts;
}

}  // namespace

std::optional<Mesh> LoadMesh(const std::filesystem::path& path, double scale, const MeshSource& source,
                             Diagnostics& diagnostics) {
  return LoadMesh(path, scale, source, diagnostics, std::filesystem::path());
}

std::optional<Mesh> LoadMesh(const std::filesystem::path& path, double scale, const MeshSource& source,
                             Diagnostics& diagnostics, const std::filesystem::path& cache) {
  auto parts = LoadMeshParts(path, scale, source, diagnostics, cache);
  if (!parts) return std::nullopt;
  Mesh mesh;
  for (const Mesh& part : *parts) mesh.Append(part);
  const MeshReport report = CleanMesh(&mesh);
  const std::string name = "mesh '" + path.string() + "': ";
  if (report.degenerate_dropped > 0) {
    diagnostics.Warning(source.where, source.key_path,
                        name + "dropped " + std::to_string(report.degenerate_dropped) + " degenerate triangle(s)");
  }
  if (mesh.empty()) {
    diagnostics.Error(source.where, source.key_path,
                      name + "has no triangles with non-zero area (expected a mesh with at least one)");
    return std::nullopt;
  }
  if (!report.watertight()) {
    diagnostics.Warning(source.where, source.key_path,
                        name + "is not watertight (" + std::to_string(report.boundary_edges) + " boundary, " +
                            std::to_string(report.nonmanifold_edges) + " non-manifold, " +
                            std::to_string(report.misoriented_edges) +
                            " misoriented edges); inside tests, normals and clearance maps may be unreliable");
  }
  return mesh;
}

std::string ObjText(const std::vector<std::pair<std::string, Mesh>>& parts, const std::string& header) {
  std::ostringstream out;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  int offset = 1;
  char buffer[96];
  for (const auto& [name, mesh] : parts) {
    out << "o " << name << "\n";
    for (const Eigen::Vector3d& v : mesh.vertices) {
      // Round half away from zero to micrometres; "-0.000000" is folded to "0.000000".
      auto fix = [](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; };
      std::snprintf(buffer, sizeof(buffer), "v %.6f %.6f %.6f\n", fix(v.x()), fix(v.y()), fix(v.z()));
      out << buffer;
    }
    for (const Eigen::Vector3i& f : mesh.triangles) {
      out << "f " << f[0] + offset << ' ' << f[1] + offset << ' ' << f[2] + offset << "\n";
    }
    offset += static_cast<int>(mesh.vertices.size());
  }
  return out.str();
}

}  // namespace graspsynth
