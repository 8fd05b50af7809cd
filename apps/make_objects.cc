// graspsynth_make_objects OUTDIR: writes the object library (SPEC §6) to OUTDIR: NAME.obj
// (outer surface), NAME_pieces.obj (convex collision pieces) and NAME_primitives.yaml (primitive
// decomposition) for every object. Deterministic: the same bytes every run.
#include <filesystem>
#include <iostream>

#include "core/files.h"
#include "objects/object_library.h"

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: graspsynth_make_objects OUTDIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const std::vector<graspsynth::ObjectDesign> library = graspsynth::BuildObjectLibrary();
  for (const auto& [name, contents] : graspsynth::ObjectLibraryFiles(library)) {
    graspsynth::WriteFileAtomically(dir / name, contents);
  }
  for (const graspsynth::ObjectDesign& o : library) {
    std::cout << o.name << ": " << o.surface.triangles.size() << " triangles, " << o.convex_pieces.size()
              << " convex pieces, " << o.primitives.size() << " primitives\n";
  }
  return 0;
}
