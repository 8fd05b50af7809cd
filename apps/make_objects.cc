// graspsynth_make_objects OUTDIR: writes the object library (SPEC §6) to OUTDIR:
// NAME.obj (outer surface), NAME_pieces.obj (convex collision pieces, one object each) and
// NAME_primitives.yaml (primitive decomposition). Deterministic: the same bytes every run.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "core/files.h"
#include "core/pose.h"
#include "geometry/mesh_io.h"
#include "objects/object_library.h"

namespace {

std::string Vec(const Eigen::Vector3d& v) {
  return "[" + graspsynth::FormatDouble(v.x()) + ", " + graspsynth::FormatDouble(v.y()) + ", " +
         graspsynth::FormatDouble(v.z()) + "]";
}

std::string PrimitivesYaml(const graspsynth::ObjectDesign& o) {
  std::ostringstream out;
  out << "# Primitive decomposition of " << o.name << " for the shape-primitives baseline.\n"
      << "# Written by graspsynth_make_objects; do not edit.\n"
      << "primitives:\n";
  for (const graspsynth::PosedPrimitive& p : o.primitives) {
    const Eigen::Quaterniond q = graspsynth::CanonicalQuat(p.X_BP);
    out << "  - {type: " << p.shape.TypeName();
    if (p.shape.type == graspsynth::PrimitiveType::kBox) out << ", size: " << Vec(p.shape.size);
    if (p.shape.type != graspsynth::PrimitiveType::kBox) out << ", radius: " << graspsynth::FormatDouble(p.shape.radius);
    if (p.shape.type != graspsynth::PrimitiveType::kBox && p.shape.type != graspsynth::PrimitiveType::kSphere) {
      out << ", length: " << graspsynth::FormatDouble(p.shape.length);
    }
    out << ", pose: {position: " << Vec(p.X_BP.translation()) << ", orientation: ["
        << graspsynth::FormatDouble(q.w()) << ", " << graspsynth::FormatDouble(q.x()) << ", "
        << graspsynth::FormatDouble(q.y()) << ", " << graspsynth::FormatDouble(q.z()) << "]}}\n";
  }
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: graspsynth_make_objects OUTDIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  for (const graspsynth::ObjectDesign& o : graspsynth::BuildObjectLibrary()) {
    const std::string header = o.description + "\nWritten by graspsynth_make_objects; do not edit.";
    graspsynth::WriteFileAtomically(dir / (o.name + ".obj"), graspsynth::ObjText({{o.name, o.surface}}, header));
    std::vector<std::pair<std::string, graspsynth::Mesh>> pieces;
    for (size_t i = 0; i < o.convex_pieces.size(); ++i) pieces.emplace_back("piece_" + std::to_string(i), o.convex_pieces[i]);
    graspsynth::WriteFileAtomically(dir / (o.name + "_pieces.obj"),
                                    graspsynth::ObjText(pieces, "Convex collision pieces of " + o.name + "\n" +
                                                                    "Written by graspsynth_make_objects; do not edit."));
    graspsynth::WriteFileAtomically(dir / (o.name + "_primitives.yaml"), PrimitivesYaml(o));
    std::cout << o.name << ": " << o.surface.triangles.size() << " triangles, " << o.convex_pieces.size()
              << " convex pieces, " << o.primitives.size() << " primitives\n";
  }
  return 0;
}
