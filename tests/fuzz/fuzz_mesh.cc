// Fuzz target: the mesh reader (assimp and the checks after it). The first byte picks the file's
// extension, which decides the reader: OBJ, STL, PLY, glTF, GLB or COLLADA.
#include "core/diagnostics.h"
#include "fuzz_input.h"
#include "geometry/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".obj", ".stl", ".ply", ".gltf", ".glb", ".dae"};
  const std::string name = std::string("fuzz-mesh") + kExtensions[data[0] % 6];
  const std::filesystem::path path = graspsynth::fuzz::WriteInput(name, data + 1, size - 1);
  graspsynth::Diagnostics diagnostics;
  graspsynth::LoadMesh(path, 1.0, {{path.string(), 0, 0}, ""}, diagnostics);
  return 0;
}
