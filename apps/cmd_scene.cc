// graspsynth scene: writes a generated scene to stdout.
#include <ostream>
#include <stdexcept>

#include "cli.h"
#include "core/files.h"
#include "scene/random_scene.h"

namespace graspsynth::cli {
namespace {

const char kHelp[] =
    "usage: graspsynth scene (--object X | --object-mesh FILE --preshape NAME) --seed N [--kind random]\n"
    "                        [--hand FILE] [--preshape NAME] [--objects DIR] [--out FILE | --relative-to DIR]\n"
    "\n"
    "Writes a generated scene as YAML (to stdout, or to --out FILE): the object (A-D or a library name) at the\n"
    "origin and the nine obstacles of the paper at random poses in a 0.5 m cube, rejection-\n"
    "sampled until nothing intersects. The same arguments give the same bytes.\n"
    "\n"
    "  --object X        A (T shape), B (small mug), C (large mug), D (dog statue), or a name\n"
    "  --object-mesh FILE  a mesh of one's own (any format assimp reads, metres) at the origin\n"
    "                    instead: the scene names it by 'mesh:' only, so contacts use its triangles;\n"
    "                    obstacles are kept clear of its convex hull; --preshape is then required\n"
    "  --seed N          the scene's random seed (non-negative integer)\n"
    "  --kind random     the generator (only 'random' so far)\n"
    "  --hand FILE       the hand sidecar the scene names (default: hands/barrett/barrett.yaml)\n"
    "  --preshape NAME   the preshape (default: the hand's preshape for the object's class)\n"
    "  --objects DIR     the object library (default: scenes/objects of the source tree)\n"
    "  --out FILE        write the scene to FILE, with its paths relative to FILE's folder, so that\n"
    "                    'graspsynth run FILE' finds its meshes and hand from anywhere\n"
    "  --relative-to DIR the folder the scene will be saved in (for stdout); paths are written\n"
    "                    relative to it (default: scenes/ of the data folder)\n";

}  // namespace

int SceneCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedOptions options = ParseOptions(
      args, {{"help", false}, {"object", true}, {"seed", true}, {"kind", true}, {"hand", true},
             {"preshape", true}, {"objects", true}, {"relative-to", true}, {"object-mesh", true}, {"out", true}});
  auto usage_error = [&](const std::string& message) {
    err << "graspsynth scene: " << message << "\n\n" << kHelp;
    return 2;
  };
  if (!options.error.empty()) return usage_error(options.error);
  if (options.Has("help")) {
    out << kHelp;
    return 0;
  }
  if (!options.positional.empty()) return usage_error("unexpected argument '" + options.positional[0] + "'");
  if (options.Has("object") == options.Has("object-mesh")) return usage_error("give exactly one of --object and --object-mesh");
  if (options.Has("object-mesh") && !options.Has("preshape")) return usage_error("--object-mesh needs --preshape");
  if (!options.Has("seed")) return usage_error("--seed is required");
  if (options.Has("out") && options.Has("relative-to")) return usage_error("give --out or --relative-to, not both");
  const std::filesystem::path out_path = options.Has("out") ? std::filesystem::path(options.values.at("out")) : "";
  if (options.Has("out") && (out_path.empty() || std::filesystem::is_directory(out_path)))
    return usage_error("--out '" + out_path.string() + "' must name a file");
  const std::string kind = options.Has("kind") ? options.values.at("kind") : "random";
  if (kind != "random") return usage_error("unknown --kind '" + kind + "' (expected: random)");

  RandomSceneOptions scene;
  if (options.Has("object")) scene.object = options.values.at("object");
  if (options.Has("object-mesh")) {
    scene.object_mesh = std::filesystem::absolute(options.values.at("object-mesh")).lexically_normal();
    if (!std::filesystem::is_regular_file(scene.object_mesh)) {
      err << "graspsynth scene: " << options.values.at("object-mesh") << ": no such file (expected a mesh file)\n";
      return 2;
    }
  }
  const std::string seed = options.values.at("seed");
  if (!ParseUnsigned(seed, &scene.seed)) return usage_error("--seed '" + seed + "' is not a non-negative integer");
  const std::filesystem::path data = DataDir();
  scene.objects_dir = options.Has("objects") ? std::filesystem::path(options.values.at("objects")) : data / "scenes" / "objects";
  scene.scene_dir = options.Has("relative-to") ? std::filesystem::path(options.values.at("relative-to"))
                    : options.Has("out")       ? std::filesystem::absolute(out_path).parent_path()
                                               : data / "scenes";
  scene.hand = options.Has("hand") ? std::filesystem::path(options.values.at("hand")) : data / "hands" / "barrett" / "barrett.yaml";
  scene.objects_dir = std::filesystem::absolute(scene.objects_dir).lexically_normal();
  scene.scene_dir = std::filesystem::absolute(scene.scene_dir).lexically_normal();
  scene.hand = std::filesystem::absolute(scene.hand).lexically_normal();
  if (options.Has("preshape")) scene.preshape = options.values.at("preshape");
  if (scene.object_mesh.empty() && LibraryObjectName(scene.object).empty()) {
    return usage_error("unknown --object '" + scene.object + "' (expected A, B, C, D or a library object name)");
  }
  try {
    const std::string yaml = RandomSceneYaml(scene);
    if (out_path.empty()) {
      out << yaml;
    } else {
      std::error_code ec;
      if (out_path.has_parent_path() && !std::filesystem::create_directories(out_path.parent_path(), ec) && ec) {
        throw WriteError("cannot make the folder '" + out_path.parent_path().string() + "' (" + ec.message() + ")");
      }
      WriteFileAtomically(out_path, yaml);
      out << "graspsynth scene: wrote " << out_path.string() << " (run it with: graspsynth run " << out_path.string() << ")\n";
    }
  } catch (const std::invalid_argument& e) {
    err << "graspsynth scene: " << e.what() << "\n";
    return 2;
  } catch (const std::runtime_error& e) {
    err << "graspsynth scene: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace graspsynth::cli
