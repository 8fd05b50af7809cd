// graspsynth export: a scene and the grasps of its grasp file as binary glTF, and as a viewer page.
#include <cmath>
#include <cstdlib>
#include <ostream>

#include "cli.h"
#include "core/files.h"
#include "export/scene_export.h"
#include "io/grasp_file.h"
#include "methods/scene_models.h"

namespace graspsynth::cli {
namespace {

const char kExportHelp[] =
    "usage: graspsynth export SCENE.yaml GRASPS.json [--valid | --all | --rank N[,N...]]\n"
    "                         [--samples] [--threads N] [--out FILE.glb] [--html FILE.html]\n"
    "                         [--planner-yaml FILE.yaml [--standoff M]]\n"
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
    "  --rank N,...   the grasps of these ranks only (valid or not)\n"
    "  --samples      the object samples too, coloured by ConCM safety (red: unsafe, ConCM below\n"
    "                 beta; yellow to green: safe) and, as a second layer, by CylCM (paper Figs. 8\n"
    "                 and 3); computes the scene's clearance maps with its own parameters\n"
    "  --threads N    threads for the clearance maps (default 1; the maps do not depend on it)\n"
    "  --out FILE     the .glb file\n"
    "  --html FILE    a viewer page with the model and the scripts inside (three.js from Debian's\n"
    "                 libjs-three, or $GRASPSYNTH_THREE): opens offline by double-clicking;\n"
    "                 orbit with the mouse, pick a grasp from the list, toggle clutter, contacts\n"
    "                 and the open hand.\n"
    "  --planner-yaml FILE  the grasps for a motion planner: in the scene's robot_base frame (the\n"
    "                 world without one), each grasp's URDF root pose where the fingers close, a\n"
    "                 pre-grasp pose --standoff metres back along the approach (default 0.1), the\n"
    "                 joints at both, and whether the straight approach between them is clear of the\n"
    "                 clutter (checked every millimetre with the open hand). The convention is\n"
    "                 written at the file's top.\n"
    "At least one of --out, --html and --planner-yaml.\n"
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
      ParseOptions(args, {{"help"}, {"valid"}, {"all"}, {"rank", true}, {"samples"}, {"threads", true}, {"out", true}, {"html", true}, {"planner-yaml", true}, {"standoff", true}});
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
  std::vector<int> ranks;
  if (options.Has("rank")) {
    const std::string& text = options.values.at("rank");
    size_t start = 0;
    while (true) {
      const size_t comma = text.find(',', start);
      const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      uint64_t rank = 0;
      if (!ParseUnsigned(item, &rank) || rank < 1 || rank > 1000000)
        return usage_error("--rank '" + text + "': '" + item + "' is not an integer in [1, 1000000]");
      ranks.push_back(static_cast<int>(rank));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    selection = GraspSelection::kRank;
  }
  uint64_t threads = 1;
  if (options.Has("threads") && (!ParseUnsigned(options.values.at("threads"), &threads) || threads < 1 || threads > 256))
    return usage_error("--threads '" + options.values.at("threads") + "' is not an integer in [1, 256]");
  const std::filesystem::path glb_path = options.Has("out") ? options.values.at("out") : "";
  const std::filesystem::path html_path = options.Has("html") ? options.values.at("html") : "";
  const std::filesystem::path planner_path = options.Has("planner-yaml") ? options.values.at("planner-yaml") : "";
  if (glb_path.empty() && html_path.empty() && planner_path.empty())
    return usage_error("give --out FILE.glb, --html FILE.html or --planner-yaml FILE.yaml");
  if (!planner_path.empty() && planner_path.extension() != ".yaml")
    return usage_error("--planner-yaml '" + planner_path.string() + "' must end in .yaml");
  double standoff = 0.1;
  if (options.Has("standoff")) {
    if (planner_path.empty()) return usage_error("--standoff goes with --planner-yaml");
    char* end = nullptr;
    const std::string& text = options.values.at("standoff");
    standoff = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(standoff) || standoff < 0 || standoff > 1)
      return usage_error("--standoff '" + text + "' is not a number of metres in [0, 1]");
  }
  if (!glb_path.empty() && glb_path.extension() != ".glb") return usage_error("--out '" + glb_path.string() + "' must end in .glb");
  if (!html_path.empty() && html_path.extension() != ".html")
    return usage_error("--html '" + html_path.string() + "' must end in .html");
  for (const auto& [option, path] : {std::pair<const char*, std::filesystem::path>{"--out", glb_path}, {"--html", html_path}}) {
    if (path.empty()) continue;
    if (const std::string problem = OutputFileProblem(path); !problem.empty()) {
      err << "graspsynth export: cannot write " << option << " '" << path.string() << "': " << problem << "\n";
      return 1;
    }
  }

  const std::filesystem::path scene_path = options.positional[0], grasps_path = options.positional[1];
  std::string glb, page, planner;
  int clear = 0;
  ExportCounts counts;
  std::vector<size_t> chosen;
  GraspFile file;
  try {
    if (!std::filesystem::is_regular_file(grasps_path)) throw std::invalid_argument(grasps_path.string() + ": no such file");
    file = ReadGraspJson(ReadFile(grasps_path), grasps_path.string());
    chosen = SelectGrasps(file, selection, ranks, grasps_path.string());
    Diagnostics diagnostics;
    const std::optional<Scene> scene = LoadScene(scene_path, Params{}, diagnostics);
    if (!scene) {
      err << diagnostics.FormatAll();
      return 2;
    }
    CheckGraspFileScene(file, *scene, grasps_path.string());
    SampleLayer samples;
    if (options.Has("samples")) {
      const SceneModels models = PrepareScene(*scene, static_cast<int>(threads));
      const HandSidecar& sidecar = scene->hand->sidecar();
      for (const DirectedPoint& p : models.samples.combined) samples.points.push_back(p.p);
      samples.cone = models.maps.cone;
      samples.cylinder = models.maps.cylinder;
      samples.unsafe = models.maps.unsafe;
      samples.cone_cap = sidecar.l_max;
      samples.cylinder_cap = sidecar.l_max + sidecar.cylinder.length;
      samples.beta = scene->params.clearance.safety_threshold;
    }
    glb = ExportGlb(*scene, file, chosen, &counts, options.Has("samples") ? &samples : nullptr);
    if (!planner_path.empty()) planner = MotionPlannerYaml(*scene, file, chosen, standoff, &clear);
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
    if (!planner_path.empty()) WriteFileAtomically(planner_path, planner);
  } catch (const std::exception& e) {
    err << "graspsynth export: " << e.what() << "\n";
    return 1;
  }
  out << "graspsynth export: " << chosen.size() << " grasp" << (chosen.size() == 1 ? "" : "s") << " (ranks";
  for (size_t k : chosen) out << " " << file.grasps[k].rank;
  out << "), " << counts.nodes << " nodes, " << counts.meshes << " meshes, " << counts.triangles << " triangles, " << counts.contacts
      << " contacts";
  if (counts.samples) out << ", " << counts.samples << " samples";
  out << "\n";
  if (!glb_path.empty()) out << "  wrote " << glb_path.string() << "\n";
  if (!html_path.empty()) out << "  wrote " << html_path.string() << " (open it in a browser)\n";
  if (!planner_path.empty()) {
    out << "  wrote " << planner_path.string() << " (" << clear << " of " << chosen.size() << " approaches clear from " << standoff
        << " m back)\n";
  }
  return 0;
}

}  // namespace graspsynth::cli
