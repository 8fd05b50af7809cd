// graspsynth export: a scene and the grasps of its grasp file as binary glTF, and as a viewer page.
#include <cstdlib>
#include <ostream>

#include "cli.h"
#include "core/files.h"
#include "export/scene_export.h"
#include "io/grasp_file.h"

namespace graspsynth::cli {
namespace {

const char kExportHelp[] =
    "usage: graspsynth export SCENE.yaml GRASPS.json [--valid | --all | --rank N]\n"
    "                         [--out FILE.glb] [--html FILE.html]\n"
    "\n"
    "Writes the scene (object, clutter, support) and the hand posed at each chosen grasp of a grasp\n"
    "file from 'graspsynth run --out GRASPS.json' as one binary glTF 2.0 file: the hand at the end\n"
    "of the grasping controller and, translucent, where it started; the contacts as 2 mm spheres\n"
    "with their normals as 1 cm lines. Nodes are named (obstacle names, grasp-3/f1_distal); each\n"
    "grasp node carries its rank, cost, reason, epsilon and contacts. The world's z axis is glTF's\n"
    "y (up); metres.\n"
    "\n"
    "  --valid        the grasps validation called valid (the default)\n"
    "  --all          every grasp the run proposed, valid or not\n"
    "  --rank N       the grasp of rank N only\n"
    "  --out FILE     the .glb file\n"
    "  --html FILE    a viewer page with the model and the scripts inside (three.js from Debian's\n"
    "                 libjs-three, or $GRASPSYNTH_THREE): opens offline by double-clicking;\n"
    "                 orbit with the mouse, pick a grasp from the list, toggle clutter, contacts\n"
    "                 and the open hand. At least one of --out and --html.\n"
    "\n"
    "The grasp file must come from a run on this scene (its scene digest is checked). Nothing is\n"
    "written on bad input. Exit status: 0 written, 1 a file could not be written, 2 bad input.\n";

// The viewer's scripts, in load order: three.js, its glTF loader and orbit controls, the viewer.
std::vector<std::filesystem::path> ViewerScripts() {
  const char* env = std::getenv("GRASPSYNTH_THREE");
  const std::filesystem::path three = env && *env ? env : "/usr/share/javascript/three";
  return {three / "three.min.js", three / "examples/js/loaders/GLTFLoader.js", three / "examples/js/controls/OrbitControls.js",
          DataDir() / "viewer" / "viewer.js"};
}

}  // namespace

int ExportCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedOptions options =
      ParseOptions(args, {{"help"}, {"valid"}, {"all"}, {"rank", true}, {"out", true}, {"html", true}});
  auto usage_error = [&](const std::string& message) {
    err << "graspsynth export: " << message << "\n\n" << kExportHelp;
    return 2;
  };
  if (!options.error.empty()) return usage_error(options.error);
  if (options.Has("help")) {
    out << kExportHelp;
    return 0;
  }
  if (options.positional.size() != 2) return usage_error("expected SCENE.yaml and GRASPS.json");
  if (options.Has("valid") + options.Has("all") + options.Has("rank") > 1) return usage_error("give one of --valid, --all and --rank");
  GraspSelection selection = options.Has("all") ? GraspSelection::kAll : GraspSelection::kValid;
  uint64_t rank = 0;
  if (options.Has("rank")) {
    if (!ParseUnsigned(options.values.at("rank"), &rank) || rank < 1 || rank > 1000000)
      return usage_error("--rank '" + options.values.at("rank") + "' is not an integer in [1, 1000000]");
    selection = GraspSelection::kRank;
  }
  const std::filesystem::path glb_path = options.Has("out") ? options.values.at("out") : "";
  const std::filesystem::path html_path = options.Has("html") ? options.values.at("html") : "";
  if (glb_path.empty() && html_path.empty()) return usage_error("give --out FILE.glb, --html FILE.html or both");
  if (!glb_path.empty() && glb_path.extension() != ".glb") return usage_error("--out '" + glb_path.string() + "' must end in .glb");
  if (!html_path.empty() && html_path.extension() != ".html")
    return usage_error("--html '" + html_path.string() + "' must end in .html");

  const std::filesystem::path scene_path = options.positional[0], grasps_path = options.positional[1];
  std::string glb, page;
  ExportCounts counts;
  std::vector<size_t> chosen;
  GraspFile file;
  try {
    if (!std::filesystem::is_regular_file(grasps_path)) throw std::invalid_argument(grasps_path.string() + ": no such file");
    file = ReadGraspJson(ReadFile(grasps_path), grasps_path.string());
    chosen = SelectGrasps(file, selection, static_cast<int>(rank), grasps_path.string());
    Diagnostics diagnostics;
    const std::optional<Scene> scene = LoadScene(scene_path, Params{}, diagnostics);
    if (!scene) {
      err << diagnostics.FormatAll();
      return 2;
    }
    CheckGraspFileScene(file, *scene, grasps_path.string());
    glb = ExportGlb(*scene, file, chosen, &counts);
    if (!html_path.empty()) {
      const std::filesystem::path page_template = DataDir() / "viewer" / "viewer.html";
      std::vector<std::string> scripts;
      try {
        for (const std::filesystem::path& s : ViewerScripts()) scripts.push_back(ReadFile(s));
        page = ViewerPage(ReadFile(page_template), scripts, glb, counts,
                          scene_path.filename().string() + " — " + grasps_path.filename().string());
      } catch (const std::exception& e) {
        err << "graspsynth export: the viewer page needs three.js (Debian's libjs-three, or set GRASPSYNTH_THREE to a folder "
               "with three.min.js and examples/js/) and "
            << page_template.string() << ": " << e.what() << "\n";
        return 1;
      }
    }
  } catch (const std::exception& e) {
    err << "graspsynth export: " << e.what() << "\n";
    return 2;
  }
  try {
    if (!glb_path.empty()) WriteFileAtomically(glb_path, glb);
    if (!html_path.empty()) WriteFileAtomically(html_path, page);
  } catch (const std::exception& e) {
    err << "graspsynth export: " << e.what() << "\n";
    return 1;
  }
  out << "graspsynth export: " << chosen.size() << " grasp" << (chosen.size() == 1 ? "" : "s") << " (ranks";
  for (size_t k : chosen) out << " " << file.grasps[k].rank;
  out << "), " << counts.nodes << " nodes, " << counts.meshes << " meshes, " << counts.triangles << " triangles, " << counts.contacts
      << " contacts\n";
  if (!glb_path.empty()) out << "  wrote " << glb_path.string() << "\n";
  if (!html_path.empty()) out << "  wrote " << html_path.string() << " (open it in a browser)\n";
  return 0;
}

}  // namespace graspsynth::cli
