// Reading meshes through assimp (OBJ, STL, PLY, glTF/GLB, DAE, and whatever else it reads) and
// writing OBJ files.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/diagnostics.h"
#include "geometry/mesh.h"

namespace graspsynth {

/// Where a mesh file was referenced from, so that problems are reported at the YAML key.
struct MeshSource {
  SourceLocation where;  ///< location of the referencing key (or just the file)
  std::string key_path;  ///< "object.mesh"
};

/// The triangles of every mesh in the file, node transforms applied, coordinates multiplied by
/// `scale`; one entry per mesh of the file (an OBJ object/group, a glTF primitive). Problems go
/// to `diagnostics`: a file assimp cannot read, no triangles, NaN/inf coordinates (errors).
/// Returns nullopt on error.
///
/// With a `cache` folder, a file read before is not parsed again: its parts are kept there in
/// binary, under a hash of the file's bytes, its extension (which picks assimp's reader), the
/// scale and the cache's format, and a hit returns exactly the parts a parse returns. An entry
/// that does not read back whole (cut off, another format) is ignored and written again; a
/// cache that cannot be written is no error. Files with a problem are never cached.
std::optional<std::vector<Mesh>> LoadMeshParts(const std::filesystem::path& path, double scale,
                                               const MeshSource& source, Diagnostics& diagnostics,
                                               const std::filesystem::path& cache);
/// The same without a cache.
std::optional<std::vector<Mesh>> LoadMeshParts(const std::filesystem::path& path, double scale,
                                               const MeshSource& source, Diagnostics& diagnostics);

/// The file as one cleaned mesh (see CleanMesh): degenerate triangles are dropped with a
/// warning, a mesh that is not watertight is accepted with a warning, an empty mesh is an error.
/// `cache` as for LoadMeshParts (the cleaning and its warnings are done on every load).
std::optional<Mesh> LoadMesh(const std::filesystem::path& path, double scale, const MeshSource& source,
                             Diagnostics& diagnostics, const std::filesystem::path& cache);
/// The same without a cache.
std::optional<Mesh> LoadMesh(const std::filesystem::path& path, double scale, const MeshSource& source,
                             Diagnostics& diagnostics);

/// Where scenes keep their loaded meshes: CacheDir()/meshes, or none (empty) when the
/// environment sets GRASPSYNTH_MESH_CACHE=off.
std::filesystem::path DefaultMeshCache();

/// OBJ text of named parts (one `o name` each), coordinates with 6 decimals (micrometres), so
/// that the same meshes always give the same bytes.
std::string ObjText(const std::vector<std::pair<std::string, Mesh>>& parts, const std::string& header);

}  // namespace graspsynth
