// graspsynth run: plans grasps in one scene and writes the grasp file (SPEC §8).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <sstream>

#include "cli.h"
#include "core/files.h"
#include "run/run.h"

namespace graspsynth::cli {
namespace {

const char kHelp[] =
    "usage: graspsynth run SCENE.yaml [--hand FILE] [--preshape NAME] [--method ga|random|table|primitives]\n"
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
    "  --method M        ga (default), random (random sampling), table (grasp tables: built once\n"
    "                    per object and hand, cached, the best 16 by CylCM replayed) or primitives\n"
    "                    (shape-primitive rule grasps, all tested); the baselines use no snap and\n"
    "                    no refinement\n"
    "  --seed N          the run's random seed (default 1)\n"
    "  --threads N       threads for the clearance maps and validation (default 1; results do\n"
    "                    not depend on it)\n"
    "  --validate N      validate the top N candidates (default: the method's 10 %: 16 for the GA,\n"
    "                    1008 for random sampling); 0 plans only and writes them not validated\n"
    "  --table-cache DIR where grasp tables are kept (default $GRASPSYNTH_CACHE, else\n"
    "                    $XDG_CACHE_HOME/graspsynth, else ~/.cache/graspsynth)\n"
    "  --params FILE     parameters (default: built-in, = configs/paper.yaml); the scene's\n"
    "                    params: block applies on top\n"
    "  --out FILE        the grasp file (.json or .csv); nothing is written on bad input\n";

std::string Num(double x) { return std::isfinite(x) ? FormatDouble(x) : "null"; }

std::string Vec(const Eigen::Vector3d& v) {
  // Appended piece by piece: "[" + std::string trips GCC 12's false -Wrestrict.
  std::string s = "[";
  s += Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "]";
  return s;
}

std::string PoseJson(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q = CanonicalQuat(X);
  return "{\"position\": " + Vec(X.translation()) + ", \"orientation\": [" + Num(q.w()) + ", " + Num(q.x()) + ", " +
         Num(q.y()) + ", " + Num(q.z()) + "]}";
}

// A JSON string: quotes, backslashes and control characters escaped.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
      out += buffer;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// A parameter value as JSON: numbers as they are, anything else as a string.
std::string ParamJson(const std::string& value) {
  char* end = nullptr;
  std::strtod(value.c_str(), &end);
  const bool number = !value.empty() && end == value.c_str() + value.size() && value.find_first_of("xXnN") == std::string::npos;
  return number ? value : Quoted(value);
}

struct Context {
  std::string scene_path;
  const Scene* scene;
  const RunOptions* options;
};

std::string GraspJson(const Context& c, const RunResult& r) {
  const Scene& scene = *c.scene;
  const Hand& hand = *scene.hand;
  std::ostringstream out;
  // Every SPEC §8 key on every grasp, so that readers of the fixed shape can load any file.
  out << "{\n  \"schema\": \"graspsynth.grasps/1\", \"validated\": " << (r.validated ? "true" : "false") << ",\n";
  out << "  \"scene\": " << Quoted(c.scene_path) << ", \"hand\": " << Quoted(hand.name())
      << ", \"urdf\": " << Quoted(hand.sidecar().urdf.string()) << ",\n";
  out << "  \"preshape\": " << Quoted(scene.preshape) << ", \"method\": " << Quoted(MethodName(c.options->method))
      << ", \"seed\": " << c.options->seed << ",\n";
  out << "  \"params\": {";
  bool first = true;
  for (const auto& [key, value] : FlattenParams(scene.params)) {
    out << (first ? "" : ", ") << Quoted(key) << ": " << ParamJson(value);
    first = false;
  }
  out << "},\n";
  out << "  \"object\": {\"mesh\": " << Quoted(scene.object.mesh.string()) << ", \"pose\": " << PoseJson(scene.object.X_WB)
      << ", \"centroid\": " << Vec(r.object_centroid) << ", \"max_radius\": " << Num(r.object_max_radius) << "},\n";
  out << "  \"planner\": {\"seeds\": " << r.seeds << ", \"eligible_samples\": " << r.eligible_samples
      << ", \"object_samples\": " << r.object_samples << ", \"hand_samples\": " << r.hand_samples
      << ", \"generations\": " << r.generations << ", \"hit_generation_cap\": " << (r.hit_generation_cap ? "true" : "false")
      << ", \"evaluations\": " << r.evaluations << ", \"rays\": " << r.rays << ", \"best_cost\": " << Num(r.best_cost)
      << ", \"median_cost\": " << Num(r.median_cost) << ", \"to_validate\": " << r.to_validate << "},\n";
  out << "  \"timings\": {\"sampling_s\": " << Num(r.timings.sampling_s) << ", \"cylcm_s\": " << Num(r.timings.cylcm_s)
      << ", \"concm_s\": " << Num(r.timings.concm_s) << ", \"cost_s\": " << Num(r.timings.cost_s)
      << ", \"snap_s\": " << Num(r.timings.snap_s) << ", \"total_s\": " << Num(r.timings.total_s)
      << ", \"validation_s\": " << Num(r.timings.validation_s) << "},\n";
  out << "  \"grasps\": [";
  const KinematicModel& m = hand.model();
  auto joints_json = [&](const Eigen::VectorXd& q) {
    std::string text = "{";
    for (int d = 0; d < m.num_dofs(); ++d) text += (d ? ", " : "") + Quoted(m.dof_joint(d).name) + ": " + Num(q[d]);
    return text + "}";
  };
  const Eigen::Isometry3d X_HR = hand.ApproachFrame(r.preshape_q).inverse();
  for (int k = 0; k < r.to_validate; ++k) {
    out << (k ? ",\n" : "\n");
    if (k >= static_cast<int>(r.grasps.size())) {
      out << "    {\"rank\": " << k + 1 << ", \"cost\": null, \"cost_terms\": null, \"planner_hpo\": null, \"hpo\": null, "
          << "\"root_pose\": null, \"joints\": " << joints_json(r.preshape_q) << ", \"validated\": " << (r.validated ? "true" : "false")
          << ", \"valid\": false, \"reason\": \"no_candidate\", \"epsilon\": 0, \"contacts\": []}";
      continue;
    }
    const PlannedGrasp& g = r.grasps[k];
    const CostTerms& t = g.candidate.terms;
    out << "    {\"rank\": " << g.rank << ", \"cost\": " << Num(t.cost) << ", \"cost_terms\": {\"F\": " << Num(t.fit)
        << ", \"S\": " << Num(t.safety) << ", \"X\": " << Num(t.approach) << ", \"set\": \""
        << (t.distal_set ? "distal" : "all") << "\"},\n"
        << "     \"planner_hpo\": " << PoseJson(g.candidate.hpo.Pose()) << ",\n"
        << "     \"snapped_hpo\": " << PoseJson(g.snapped.Pose()) << ",\n"
        << "     \"preshape\": " << Quoted(g.preshape) << (g.rule.empty() ? "" : ", \"rule\": " + Quoted(g.rule))
        << (c.options->method == Method::kTable ? ", \"cylcm_score\": " + Num(g.score) : std::string()) << ",\n";
    if (!g.validated) {
      const Eigen::Isometry3d X_WH = g.snapped.Pose();
      out << "     \"hpo\": " << PoseJson(X_WH) << ",\n"
          << "     \"root_pose\": " << PoseJson(X_WH * X_HR) << ",\n"
          << "     \"joints\": " << joints_json(r.preshape_q) << ",\n"
          << "     \"validated\": false, \"valid\": false, \"reason\": \"not_validated\", \"epsilon\": 0, \"contacts\": []}";
      continue;
    }
    const Validation& v = g.validation;
    out << "     \"hpo\": " << PoseJson(v.X_WH) << ",\n"
        << "     \"root_pose\": " << PoseJson(v.X_WR) << ",\n"
        << "     \"joints\": " << joints_json(v.q) << ",\n"
        << "     \"validated\": true, \"valid\": " << (v.valid ? "true" : "false") << ", \"reason\": " << Quoted(v.reason)
        << ", \"epsilon\": " << Num(v.epsilon) << ", \"backoff\": " << Num(v.backoff)
        << ", \"controller_steps\": " << v.controller_steps << ", \"validation_s\": " << Num(v.timings.total_s) << ",\n"
        << "     \"obstacle_touches\": [";
    for (size_t i = 0; i < v.obstacle_touches.size(); ++i) {
      out << (i ? ", " : "") << "{\"link\": " << Quoted(m.links()[v.obstacle_touches[i].link].name)
          << ", \"body\": " << Quoted(r.body_names[v.obstacle_touches[i].body]) << "}";
    }
    out << "],\n     \"contacts\": [";
    for (size_t i = 0; i < v.contacts.size(); ++i) {
      const GraspContact& c = v.contacts[i];
      out << (i ? ",\n                  " : "") << "{\"position\": " << Vec(c.position) << ", \"normal\": " << Vec(c.normal)
          << ", \"link\": " << Quoted(m.links()[c.link].name) << "}";
    }
    out << "]}";
  }
  out << "\n  ]\n}\n";
  return out.str();
}

std::string GraspCsv(const RunResult& r) {
  std::ostringstream out;
  out << "rank,cost,F,S,X,set,px,py,pz,qw,qx,qy,qz,planner_px,planner_py,planner_pz,planner_qw,planner_qx,planner_qy,"
         "planner_qz,valid,reason,epsilon,contacts\n";
  for (int k = 0; k < r.to_validate; ++k) {
    if (k >= static_cast<int>(r.grasps.size())) {
      out << k + 1 << ",,,,,,,,,,,,,,,,,,,,false,no_candidate,0,0\n";
      continue;
    }
    const PlannedGrasp& g = r.grasps[k];
    const CostTerms& t = g.candidate.terms;
    auto pose = [&](const Hpo& h) {
      const Eigen::Quaterniond q = CanonicalQuat(h.Pose());
      return Num(h.p.x()) + "," + Num(h.p.y()) + "," + Num(h.p.z()) + "," + Num(q.w()) + "," + Num(q.x()) + "," +
             Num(q.y()) + "," + Num(q.z());
    };
    out << g.rank << "," << Num(t.cost) << "," << Num(t.fit) << "," << Num(t.safety) << "," << Num(t.approach) << ","
        << (t.distal_set ? "distal" : "all") << ","
        << pose(g.validated ? Hpo::FromPose(g.validation.X_WH) : g.snapped) << "," << pose(g.candidate.hpo);
    if (g.validated) {
      out << "," << (g.validation.valid ? "true" : "false") << "," << g.validation.reason << ","
          << Num(g.validation.epsilon) << "," << g.validation.contacts.size() << "\n";
    } else {
      out << ",false,not_validated,0,0\n";
    }
  }
  return out.str();
}

}  // namespace

int RunCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedOptions options = ParseOptions(args, {{"help", false}, {"hand", true}, {"preshape", true}, {"method", true},
                                                    {"seed", true}, {"threads", true}, {"validate", true},
                                                    {"params", true}, {"table-cache", true}, {"out", true}});
  auto usage_error = [&](const std::string& message) {
    err << "graspsynth run: " << message << "\n\n" << kHelp;
    return 2;
  };
  if (!options.error.empty()) return usage_error(options.error);
  if (options.Has("help")) {
    out << kHelp;
    return 0;
  }
  if (options.positional.size() != 1) return usage_error("expected exactly one SCENE.yaml");
  RunOptions run;
  if (options.Has("method") && !ParseMethod(options.values.at("method"), &run.method)) {
    return usage_error("unknown --method '" + options.values.at("method") + "' (expected ga, random, table or primitives)");
  }
  if (options.Has("seed") && !ParseUnsigned(options.values.at("seed"), &run.seed)) {
    return usage_error("--seed '" + options.values.at("seed") + "' is not a non-negative integer");
  }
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
  if (scene && scene->hand && run.method == Method::kPrimitives && scene->object.decomposition.empty()) {
    diagnostics.Error({}, "", "method primitives needs the object's primitive decomposition ('decomposition:' in " +
                                  options.positional[0] + ")");
  }
  err << diagnostics.FormatAll();
  if (diagnostics.HasErrors() || !scene || !scene->hand) return 2;

  const RunResult r = RunPlanner(*scene, run);

  char line[256];
  out << "graspsynth run: " << options.positional[0] << ", hand " << scene->hand->name() << ", preshape " << scene->preshape
      << ", method " << MethodName(run.method) << ", seed " << run.seed << "\n";
  out << "  object samples " << r.object_samples << " (" << r.eligible_samples << " clear the fixed part), hand samples "
      << r.hand_samples << "\n";
  const double clearance_s = r.timings.cylcm_s + r.timings.concm_s;
  std::snprintf(line, sizeof(line), "  clearance maps: CylCM %.3f s, ConCM %.3f s (%lld bundle rays, %.2f M/s, %d thread%s)\n",
                r.timings.cylcm_s, r.timings.concm_s, r.rays, clearance_s > 0 ? r.rays / clearance_s / 1e6 : 0.0,
                run.threads, run.threads == 1 ? "" : "s");
  out << line;
  if (!r.baseline_summary.empty()) out << "  " << r.baseline_summary << "\n";
  std::snprintf(line, sizeof(line), "  search: %d seeds, %d generations%s, %lld cost evaluations, %.3f s (%.1f us each)\n",
                r.seeds, r.generations, r.hit_generation_cap ? " (hit the cap)" : "", r.evaluations, r.timings.cost_s,
                r.evaluations ? 1e6 * r.timings.cost_s / r.evaluations : 0.0);
  out << line;
  std::snprintf(line, sizeof(line), "  cost: best %.6g, median %.6g; %d to validate, %d with a finite cost; snap %.4f s; total %.3f s\n",
                r.best_cost, r.median_cost, r.to_validate, static_cast<int>(r.grasps.size()), r.timings.snap_s,
                r.timings.total_s);
  out << line;
  if (r.validated) {
    int valid = 0;
    std::vector<double> per_grasp;
    double controller = 0, lp = 0, hull = 0;
    for (const PlannedGrasp& g : r.grasps) {
      valid += g.validation.valid;
      per_grasp.push_back(g.validation.timings.total_s);
      controller += g.validation.timings.controller_s;
      lp += g.validation.timings.lp_s;
      hull += g.validation.timings.hull_s;
    }
    std::sort(per_grasp.begin(), per_grasp.end());
    const double median = per_grasp.empty() ? 0.0 : per_grasp[per_grasp.size() / 2];
    std::snprintf(line, sizeof(line),
                  "  validation: %d of %d valid (%.1f %%), %.3f s (median %.2f ms per grasp; controller %.3f s, LP %.3f s, hull %.3f s)\n",
                  valid, r.to_validate, r.to_validate ? 100.0 * valid / r.to_validate : 0.0, r.timings.validation_s,
                  1e3 * median, controller, lp, hull);
    out << line << "  reasons:";
    for (const auto& [reason, n] : ReasonCounts(r)) out << " " << reason << " " << n;
    out << "\n";
  }
  if (!out_path.empty()) {
    const Context context{options.positional[0], &*scene, &run};
    try {
      WriteFileAtomically(out_path, out_path.extension() == ".json" ? GraspJson(context, r) : GraspCsv(r));
    } catch (const std::exception& e) {
      err << "graspsynth run: " << e.what() << "\n";
      return 1;
    }
    out << "  wrote " << out_path.string() << "\n";
  }
  return r.grasps.empty() ? 1 : 0;
}

}  // namespace graspsynth::cli
