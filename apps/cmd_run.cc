// graspsynth run: plans grasps in one scene and writes the grasp file (SPEC §8).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <ostream>
#include <sstream>
#include <thread>

#include "cli.h"
#include "core/files.h"
#include "io/grasp_file.h"
#include "run/run.h"

namespace graspsynth::cli {
namespace {

const char kHelpHead[] =
    "usage: graspsynth run SCENE.yaml [--hand FILE] [--preshape NAME] [--method NAME]\n"
    "                      [--seed N] [--threads N] [--validate N] [--params FILE] [--table-cache DIR]\n"
    "                      [--out FILE.json|FILE.csv]\n"
    "\n"
    "Plans grasps in one scene (paper section IV): clearance maps, seeds, the GA (or random\n"
    "sampling), snap of the top candidates, and their validation (section V: refinement, the\n"
    "grasping controller, contacts, force closure); prints a summary and writes every validated\n"
    "grasp (final pose, joints, contacts, valid, reason, epsilon, cost and its parts, timings) as\n"
    "JSON or CSV by the file's extension.\n"
    "\n"
    "  --hand FILE       a hand sidecar to use instead of the scene's\n"
    "  --preshape NAME   a preshape to use instead of the scene's\n"
    "  --method NAME     how to propose grasps (default ga; two_handed for a pair of hands); the\n"
    "                    registered methods:\n";

const char kHelpTail[] =
    "                    (the baselines, table and primitives, use no snap and no refinement)\n"
    "  --seed N          the run's random seed (default 1)\n"
    "  --threads N       threads for the clearance maps and validation (default: this machine's\n"
    "                    cores; results do not depend on it)\n"
    "  --validate N      validate the top N candidates (default: the method's 10 %: 16 for the GA,\n"
    "                    1008 for random sampling); 0 plans only and writes them not validated\n"
    "  --table-cache DIR where grasp tables are kept (default $GRASPSYNTH_CACHE, else\n"
    "                    $XDG_CACHE_HOME/graspsynth, else ~/.cache/graspsynth)\n"
    "  --params FILE     parameters (default: built-in, = configs/paper.yaml); the scene's\n"
    "                    params: block applies on top\n"
    "  --out FILE        the grasp file (.json or .csv); nothing is written on bad input\n"
    "  --quiet           no progress line (there is none anyway when stderr is not a terminal)\n";

std::string Help() { return kHelpHead + MethodHelp() + kHelpTail; }

}  // namespace

int RunCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedOptions options = ParseOptions(args, {{"help", false}, {"hand", true}, {"preshape", true}, {"method", true},
                                                    {"seed", true}, {"threads", true}, {"validate", true},
                                                    {"params", true}, {"table-cache", true}, {"out", true}, {"quiet", false}});
  auto usage_error = [&](const std::string& message) {
    err << "graspsynth run: " << message << "\n\n" << Help();
    return 2;
  };
  if (!options.error.empty()) return usage_error(options.error);
  if (options.Has("help")) {
    out << Help();
    return 0;
  }
  if (options.positional.size() != 1) return usage_error("expected exactly one SCENE.yaml");
  RunOptions run;
  if (options.Has("method")) {
    run.method = options.values.at("method");
    if (!FindMethod(run.method)) return usage_error("unknown --method '" + run.method + "' (expected one of: " + MethodList() + ")");
  }
  if (options.Has("seed") && !ParseUnsigned(options.values.at("seed"), &run.seed)) {
    return usage_error("--seed '" + options.values.at("seed") + "' is not a non-negative integer");
  }
  run.threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 256u));
  if (options.Has("threads")) {
    uint64_t threads = 0;
    if (!ParseUnsigned(options.values.at("threads"), &threads) || threads < 1 || threads > 256) {
      return usage_error("--threads '" + options.values.at("threads") + "' is not an integer in [1, 256]");
    }
    run.threads = static_cast<int>(threads);
  }
  if (options.Has("validate")) {
    uint64_t count = 0;
    if (!ParseUnsigned(options.values.at("validate"), &count) || count > 1000000) {
      return usage_error("--validate '" + options.values.at("validate") + "' is not an integer in [0, 1000000]");
    }
    run.validate = static_cast<int>(count);
  }
  if (options.Has("table-cache")) run.table_cache = options.values.at("table-cache");
  std::filesystem::path out_path;
  if (options.Has("out")) {
    out_path = options.values.at("out");
    if (out_path.extension() != ".json" && out_path.extension() != ".csv") {
      return usage_error("--out '" + out_path.string() + "' must end in .json or .csv");
    }
    if (const std::string problem = OutputFileProblem(out_path); !problem.empty()) {
      err << "graspsynth run: cannot write --out '" << out_path.string() << "': " << problem << "\n";
      return 1;
    }
  }

  // Inputs, strictly; nothing is written if any is bad.
  Diagnostics diagnostics;
  Params params;
  if (options.Has("params")) LoadParamsFile(options.values.at("params"), &params, diagnostics);
  std::optional<Scene> scene;
  if (!diagnostics.HasErrors()) scene = LoadScene(options.positional[0], params, diagnostics);
  if (scene && options.Has("hand")) {
    scene->hand = Hand::Load(options.values.at("hand"), diagnostics);
  }
  if (scene && scene->hand && options.Has("preshape")) scene->preshape = options.values.at("preshape");
  if (scene && scene->hand && (options.Has("hand") || options.Has("preshape"))) {
    const Preshape* preshape = scene->hand->FindPreshape(scene->preshape);
    if (!preshape) {
      diagnostics.Error({}, "", "preshape '" + scene->preshape + "' is not a preshape of hand '" + scene->hand->name() + "'");
    } else if (const Admissibility a = CheckAdmissible(*scene->hand, *preshape, scene->params); !a.admissible) {
      diagnostics.Error({}, "", "preshape '" + scene->preshape + "' is not admissible: " + a.explanation);
    }
  }
  if (scene && scene->hand) {
    if (!options.Has("method")) run.method = DefaultMethod(*scene->hand);
    if (const std::string why = FindMethod(run.method)->Unsupported(*scene); !why.empty()) {
      diagnostics.Error({}, "", "method " + run.method + " cannot run on " + options.positional[0] + ": " + why);
    }
  }
  err << diagnostics.FormatAll();
  if (diagnostics.HasErrors() || !scene || !scene->hand) return 2;

  // A progress line on a terminal for the long steps (building a grasp table, validating many
  // grasps): count, rate and time left, redrawn at most five times a second.
  std::mutex progress_mutex;
  auto progress_start = std::chrono::steady_clock::now();
  auto last_drawn = progress_start - std::chrono::seconds(1);
  std::string progress_step;
  if (::isatty(2) && !options.Has("quiet")) {
    run.progress = [&](const char* step, long done, long total) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      const auto now = std::chrono::steady_clock::now();
      if (progress_step != step) progress_step = step, progress_start = now;
      if (done < total && now - last_drawn < std::chrono::milliseconds(200)) return;
      last_drawn = now;
      const double elapsed = std::chrono::duration<double>(now - progress_start).count();
      const double rate = elapsed > 0 ? done / elapsed : 0;
      const long left = rate > 0 ? std::lround((total - done) / rate) : 0;
      char text[160];
      std::snprintf(text, sizeof(text), "\r  %s: %ld/%ld (%.0f %%), %.1f/s, %ld:%02ld left   ", step, done, total,
                    total ? 100.0 * done / total : 100.0, rate, left / 60, left % 60);
      err << text << (done >= total ? "\n" : "") << std::flush;
    };
  }
  const RunResult r = RunMethod(*scene, run);
  const MethodStats& stats = r.proposal.stats;
  const RunTimings& t = r.timings;

  char line[256];
  out << "graspsynth run: " << options.positional[0] << ", hand " << scene->hand->name() << ", preshape " << scene->preshape
      << ", method " << r.method << ", seed " << run.seed << "\n";
  out << "  object samples " << r.facts.object_samples << " (" << r.facts.eligible_samples << " clear the fixed part), hand samples "
      << r.facts.hand_samples << "\n";
  const double clearance_s = t.cylcm_s + t.concm_s;
  std::snprintf(line, sizeof(line), "  clearance maps: CylCM %.3f s, ConCM %.3f s (%lld bundle rays, %.2f M/s, %d thread%s)\n",
                t.cylcm_s, t.concm_s, r.facts.rays, clearance_s > 0 ? r.facts.rays / clearance_s / 1e6 : 0.0, run.threads,
                run.threads == 1 ? "" : "s");
  out << line;
  if (!stats.summary.empty()) out << "  " << stats.summary << "\n";
  const std::string repeats = stats.repeats ? " (+" + std::to_string(stats.repeats) + " repeated, not re-evaluated)" : "";
  std::snprintf(line, sizeof(line), "  search: %d seeds, %d generations%s, %lld cost evaluations%s, %.3f s (%.1f us each)\n",
                stats.seeds, stats.generations, stats.hit_generation_cap ? " (hit the cap)" : "", stats.evaluations, repeats.c_str(),
                t.cost_s, stats.evaluations ? 1e6 * t.cost_s / stats.evaluations : 0.0);
  out << line;
  if (std::isfinite(stats.best_cost)) {
    std::snprintf(line, sizeof(line), "  cost: best %.6g, median %.6g; %d proposed, %d to validate; snap %.4f s\n", stats.best_cost,
                  stats.median_cost, static_cast<int>(r.proposal.grasps.size()), r.proposal.to_validate, t.snap_s);
  } else {
    std::snprintf(line, sizeof(line), "  no cost (the method ranks by its own rule); %d proposed, %d to validate\n",
                  static_cast<int>(r.proposal.grasps.size()), r.proposal.to_validate);
  }
  out << line;
  if (r.validated) {
    int valid = 0;
    std::vector<double> per_grasp;
    double controller = 0, lp = 0, hull = 0;
    for (const Validation& v : r.validations) {
      valid += v.valid;
      per_grasp.push_back(v.timings.total_s);
      controller += v.timings.controller_s;
      lp += v.timings.lp_s;
      hull += v.timings.hull_s;
    }
    std::sort(per_grasp.begin(), per_grasp.end());
    const double median = per_grasp.empty() ? 0.0 : per_grasp[per_grasp.size() / 2];
    const int owed = r.proposal.to_validate;
    std::snprintf(line, sizeof(line),
                  "  validation: %d of %d valid (%.1f %%), %.3f s (median %.2f ms per grasp; controller %.3f s, LP %.3f s, hull %.3f s)\n",
                  valid, owed, owed ? 100.0 * valid / owed : 0.0, t.validation_s, 1e3 * median, controller, lp, hull);
    out << line << "  reasons:";
    for (const auto& [reason, n] : ReasonCounts(r)) out << " " << reason << " " << n;
    out << "\n";
  }
  if (!out_path.empty()) {
    const GraspFile file = MakeGraspFile(*scene, options.positional[0], run, r);
    try {
      WriteFileAtomically(out_path, out_path.extension() == ".json" ? WriteGraspJson(file) : WriteGraspCsv(file));
    } catch (const std::exception& e) {
      err << "graspsynth run: " << e.what() << "\n";
      return 1;
    }
    out << "  wrote " << out_path.string() << "\n";
  }
  std::snprintf(line, sizeof(line), "  total %.3f s (planning %.3f s, validation %.3f s)\n", t.total_s, t.total_s - t.validation_s,
                t.validation_s);
  out << line;
  if (out_path.empty()) out << "  no grasp file written (give --out FILE.json or FILE.csv to keep the grasps)\n";
  return r.proposal.grasps.empty() ? 1 : 0;
}

}  // namespace graspsynth::cli
