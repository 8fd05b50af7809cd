// graspsynth check: validates files and reports every problem found.
#include <ostream>

#include "cli.h"
#include "core/yaml_reader.h"
#include "io/protocol_file.h"
#include "methods/method.h"
#include "scene/scene.h"

namespace graspsynth::cli {
namespace {

const char kHelp[] =
    "usage: graspsynth check [-v] [--params FILE] FILE...\n"
    "\n"
    "Validates scene, hand sidecar, preshape set, params, protocol and URDF files, and prints every\n"
    "problem with file:line:column. A URDF without a sidecar is loaded for kinematics and\n"
    "collision, and check prints what its sidecar must add.\n"
    "\n"
    "  -v, --verbose    print a summary of each valid file\n"
    "  --params FILE    parameters to check with (default: built-in, = configs/paper.yaml)\n"
    "  -h, --help       this text\n"
    "\n"
    "Exit status: 0 when every file is valid, 2 otherwise.\n";

enum class FileKind { kScene, kSidecar, kPreshapes, kParams, kProtocol, kUrdf, kUnknown };

FileKind Classify(const std::filesystem::path& path, Diagnostics& diagnostics) {
  if (path.extension() == ".urdf") return FileKind::kUrdf;
  Diagnostics probe;
  auto file = YamlFile::Load(path, probe);
  if (!file) {
    diagnostics.Append(probe);
    return FileKind::kUnknown;
  }
  auto root = file->Root();
  if (!root) {
    diagnostics.Append(probe);
    return FileKind::kUnknown;
  }
  if (root->Has("object")) return FileKind::kScene;
  if (root->Has("urdf") || root->Has("pair")) return FileKind::kSidecar;  // one hand, or a two-handed pair
  // A protocol may freeze preshapes too: its own keys decide first.
  if (root->Has("table1") || root->Has("splits")) return FileKind::kProtocol;
  if (root->Has("preshapes")) return FileKind::kPreshapes;
  for (const char* section : {"sampling", "clearance", "cost", "ga", "random", "force_closure", "validation"}) {
    if (root->Has(section)) return FileKind::kParams;
  }
  diagnostics.Error({path.string(), 1, 1}, "",
                    "not a graspsynth file (expected a scene with 'object', a hand sidecar with 'urdf', a preshape "
                    "set with 'preshapes', a params file with sections such as 'clearance', or a protocol with 'table1')");
  return FileKind::kUnknown;
}

// Every preshape of the hand must be admissible.
void CheckPreshapes(const Hand& hand, const std::vector<Preshape>& preshapes, const Params& params,
                    Diagnostics& diagnostics, std::ostream& out, bool verbose) {
  for (const Preshape& p : preshapes) {
    const Admissibility a = CheckAdmissible(hand, p, params);
    if (!a.admissible) {
      diagnostics.Error(p.where, "preshapes." + p.name, "preshape '" + p.name + "' is not admissible: " + a.explanation);
    } else if (verbose) {
      out << "  preshape " << p.name << ": admissible (" << a.explanation << ")\n";
    }
  }
}

}  // namespace

int Check(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedOptions options = ParseOptions(args, {{"help", false}, {"verbose", false}, {"params", true}});
  if (!options.error.empty()) {
    err << "graspsynth check: " << options.error << "\n\n" << kHelp;
    return 2;
  }
  if (options.Has("help")) {
    out << kHelp;
    return 0;
  }
  if (options.positional.empty()) {
    err << "graspsynth check: no FILE given\n\n" << kHelp;
    return 2;
  }
  const bool verbose = options.Has("verbose");
  Params params;
  if (options.Has("params")) {
    Diagnostics d;
    LoadParamsFile(options.values.at("params"), &params, d);
    err << d.FormatAll();
    if (d.HasErrors()) return 2;
  }

  int failed = 0;
  for (const std::string& name : options.positional) {
    const std::filesystem::path path(name);
    Diagnostics diagnostics;
    const FileKind kind = Classify(path, diagnostics);
    std::ostringstream summary;
    switch (kind) {
      case FileKind::kUrdf: {
        auto hand = Hand::LoadUrdfOnly(path, diagnostics);
        if (hand) summary << SuggestSidecar(*hand);
        break;
      }
      case FileKind::kSidecar: {
        auto hand = Hand::Load(path, diagnostics);
        if (hand) {
          if (verbose) {
            summary << "  hand " << hand->name() << ": " << hand->model().links().size() << " links, "
                    << hand->model().num_dofs() << " joints, " << hand->ActuatedJoints().size() << " actuated, "
                    << hand->preshapes().size() << " preshapes\n";
          }
          CheckPreshapes(*hand, hand->preshapes(), params, diagnostics, summary, verbose);
        }
        break;
      }
      case FileKind::kPreshapes: {
        // The set names its hand's sidecar; load the hand, then this set against it.
        Diagnostics probe;
        auto file = YamlFile::Load(path, probe);
        std::filesystem::path hand_path;
        if (auto root = file->Root()) {
          if (auto v = root->Get("hand", true)) v->AsExistingPath(&hand_path);
        }
        diagnostics.Append(probe);
        if (diagnostics.HasErrors()) break;
        auto hand = Hand::Load(hand_path, diagnostics);
        if (!hand) break;
        const std::vector<Preshape> preshapes = LoadPreshapes(path, *hand, diagnostics);
        CheckPreshapes(*hand, preshapes, params, diagnostics, summary, verbose);
        break;
      }
      case FileKind::kScene: {
        auto scene = LoadScene(path, params, diagnostics);
        if (scene && verbose) summary << SceneSummary(*scene);
        break;
      }
      case FileKind::kParams: {
        Params loaded;
        LoadParamsFile(path, &loaded, diagnostics);
        if (verbose && !diagnostics.HasErrors()) summary << ParamsToYaml(loaded);
        break;
      }
      case FileKind::kProtocol: {
        const std::optional<Protocol> protocol = LoadProtocol(path, MethodNames(), diagnostics);
        if (protocol && verbose) summary << ProtocolYaml(*protocol, 2);
        break;
      }
      case FileKind::kUnknown:
        break;
    }
    err << diagnostics.FormatAll();
    if (diagnostics.HasErrors()) {
      ++failed;
      err << name << ": " << diagnostics.error_count() << " error" << (diagnostics.error_count() == 1 ? "" : "s") << "\n";
    } else {
      // A URDF's verdict is a YAML comment, so that `check X.urdf > sidecar.yaml` saves a skeleton
      // that loads as it is.
      if (kind == FileKind::kUrdf) out << "# " << name << ": ok (URDF without a sidecar)\n";
      else out << name << ": ok\n";
      out << summary.str();
    }
  }
  return failed > 0 ? 2 : 0;
}

}  // namespace graspsynth::cli
