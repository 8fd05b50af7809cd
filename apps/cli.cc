#include "cli.h"

#include <getopt.h>

#include <cstdlib>
#include <ostream>
#include <system_error>

#include "protocol/bench.h"

namespace graspsynth::cli {
namespace {

const char kUsage[] =
    "usage: graspsynth COMMAND [OPTIONS] [ARGS]\n"
    "\n"
    "Finds collision-free force-closure grasps for dexterous hands in cluttered scenes\n"
    "(Berenson & Srinivasa, Humanoids 2008).\n"
    "\n"
    "commands:\n"
    "  run SCENE.yaml    plan grasps in a scene and write the grasp file\n"
    "  check FILE...     validate scene, hand sidecar, preshape set, params and URDF files\n"
    "  scene             write a generated clutter scene (YAML) to stdout\n"
    "  bench             run the paper's benchmark protocol (sharded, resumable), raw rows\n"
    "  tables DIR...     the paper's tables (CSV) from the raw rows of benches/shards\n"
    "  verify SCENE GRASPS  re-check valid grasps with the independent verifier (or --bench DIR)\n"
    "  export SCENE GRASPS  the scene and its grasps as binary glTF and a viewer page\n"
    "\n"
    "Run 'graspsynth COMMAND --help' for a command's options; 'graspsynth --version' for what\n"
    "built it. Exit status: 0 ok, 1 the job failed, 2 bad usage or bad input.\n";

}  // namespace

std::filesystem::path DataDir() {
  if (const char* env = std::getenv("GRASPSYNTH_DATA"); env && *env) return env;
  // An installed binary: PREFIX/bin/graspsynth with its data in PREFIX/share/graspsynth.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "graspsynth";
    if (std::filesystem::is_regular_file(installed / "configs" / "paper.yaml", ec)) return installed;
  }
  return GRASPSYNTH_SOURCE_DIR;
}

ParsedOptions ParseOptions(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs) {
  ParsedOptions parsed;
  std::vector<std::string> storage(args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::vector<option> options;
  for (size_t i = 0; i < specs.size(); ++i) {
    options.push_back({specs[i].name.c_str(), specs[i].has_value ? required_argument : no_argument, nullptr,
                       static_cast<int>(1000 + i)});
  }
  options.push_back({nullptr, 0, nullptr, 0});
  auto short_name = [&](const std::string& name) {
    for (size_t i = 0; i < specs.size(); ++i)
      if (specs[i].name == name) return static_cast<int>(1000 + i);
    return -1;
  };
  optind = 0;  // GNU: full re-initialisation, so that parsing can run more than once
  opterr = 0;
  const int argc = static_cast<int>(storage.size());
  for (;;) {
    int c = getopt_long(argc, argv.data(), ":hv", options.data(), nullptr);
    if (c == -1) break;
    if (c == 'h') c = short_name("help");
    else if (c == 'v') c = short_name("verbose");
    if (c >= 1000) {
      const OptionSpec& spec = specs[c - 1000];
      parsed.values[spec.name] = spec.has_value ? optarg : "";
    } else if (c == ':') {
      parsed.error = "option '" + std::string(argv[optind - 1]) + "' needs a value";
      break;
    } else {
      parsed.error = "unknown option '" + std::string(optind > 0 && optind <= argc ? argv[optind - 1] : "?") + "'";
      break;
    }
  }
  // GNU getopt permutes argv (not the strings behind it): read the positionals through argv.
  for (int i = optind; i < argc; ++i) parsed.positional.push_back(argv[i]);
  return parsed;
}

bool ParseUnsigned(const std::string& text, uint64_t* value) {
  if (text.empty() || text.size() > 19) return false;
  uint64_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<uint64_t>(c - '0');
  }
  *value = v;
  return true;
}

int Main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << kUsage;
    return 2;
  }
  const std::string& command = args[0];
  if (command == "--help" || command == "-h" || command == "help") {
    out << kUsage;
    return 0;
  }
  if (command == "--version" || command == "-V" || command == "version") {
    const BuildIdentity build = ThisBuild();
    out << build.tool << "\n"
        << "git " << build.git << ", " << build.build_type << " build\n"
        << "data " << DataDir().string() << "\n"
        << "with " << build.dependencies << "\n";
    return 0;
  }
  if (command == "run") return RunCommand(args, out, err);
  if (command == "check") return Check(args, out, err);
  if (command == "scene") return SceneCommand(args, out, err);
  if (command == "bench") return BenchCommand(args, out, err);
  if (command == "tables") return TablesCommand(args, out, err);
  if (command == "verify") return VerifyCommand(args, out, err);
  if (command == "export") return ExportCommand(args, out, err);
  err << "graspsynth: unknown command '" << command << "' (expected one of: run, check, scene, bench, tables, verify, export)\n\n" << kUsage;
  return 2;
}

}  // namespace graspsynth::cli
