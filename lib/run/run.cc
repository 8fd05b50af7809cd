#include "run/run.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/pose.h"

namespace graspsynth {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

SceneFacts FactsOf(const Scene& scene, const SceneModels& models) {
  SceneFacts f;
  f.object_samples = static_cast<int>(models.samples.combined.size());
  f.hand_samples = static_cast<int>(models.cost->hand_samples().points.size());
  for (double c : models.maps.cylinder) f.eligible_samples += c > scene.hand->sidecar().cylinder.length;
  f.rays = models.maps.rays;
  f.object_centroid = models.object_centroid;
  f.object_max_radius = models.object_max_radius;
  f.preshape_q = models.preshape_q;
  for (int b = 0; b < models.world->num_bodies(); ++b) f.body_names.push_back(models.world->body(b).geometry->name);
  return f;
}

GraspDiagnostics Diagnose(const SceneModels& models, const ProposedGrasp& g) {
  GraspDiagnostics d;
  const CostTerms& terms = g.candidate.terms;
  if (std::isfinite(terms.fit)) {
    // The combined samples are the surface's, then the hull's.
    const int first_hull = static_cast<int>(models.samples.surface.size());
    const std::vector<int> matches = models.cost->MatchIndices(g.candidate.hpo, terms.distal_set);
    int hull = 0;
    for (int index : matches) hull += index >= first_hull;
    if (!matches.empty()) d.hull_share = static_cast<double>(hull) / matches.size();
  }
  d.snap_mm = 1e3 * (g.start.p - g.candidate.hpo.p).norm();
  d.snap_deg = g.start.q.angularDistance(g.candidate.hpo.q) * 180.0 / M_PI;
  return d;
}

RunResult RunMethod(const Scene& scene, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const SceneModels models = PrepareScene(scene, options.threads);
  const double prepare_s = SecondsSince(start);
  RunResult result = RunMethod(scene, models, options);
  result.timings.total_s += prepare_s;
  return result;
}

RunResult RunMethod(const Scene& scene, const SceneModels& models, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const GraspMethod* method = FindMethod(options.method);
  if (!method) throw std::invalid_argument("unknown method '" + options.method + "' (expected one of: " + MethodList() + ")");
  if (const std::string why = method->Unsupported(scene); !why.empty()) {
    throw std::invalid_argument("method " + method->name() + " cannot run on this scene: " + why);
  }
  RunResult result;
  result.method = method->name();
  result.facts = FactsOf(scene, models);
  result.timings.sampling_s = models.sampling_seconds;
  result.timings.cylcm_s = models.maps.cylinder_seconds;
  result.timings.concm_s = models.maps.cone_seconds;

  // Propose, then validate what was proposed: the same validation for every method.
  Rng rng(options.seed);
  result.proposal = method->Propose(scene, models, options, rng);
  // The interface's invariant: a method proposes at most what it owes (what is not validated
  // would vanish from the rows and the grasp file).
  if (static_cast<int>(result.proposal.grasps.size()) > result.proposal.to_validate) {
    throw std::logic_error("method " + method->name() + " proposed " + std::to_string(result.proposal.grasps.size()) +
                           " grasps but owes only " + std::to_string(result.proposal.to_validate));
  }
  for (const ProposedGrasp& g : result.proposal.grasps) result.diagnostics.push_back(Diagnose(models, g));
  result.timings.cost_s = result.proposal.stats.search_s;
  result.timings.snap_s = result.proposal.stats.snap_s;
  if (options.validate != 0) {
    const auto validation = std::chrono::steady_clock::now();
    std::vector<Eigen::Isometry3d> poses;
    std::vector<Eigen::VectorXd> q0;
    for (const ProposedGrasp& g : result.proposal.grasps) {
      poses.push_back(g.start.Pose());
      q0.push_back(g.q0);
    }
    result.validations = ValidateAll(models, poses, q0, result.proposal.refine, options.threads, options.progress);
    result.validated = true;
    result.timings.validation_s = SecondsSince(validation);
  }
  result.timings.total_s = SecondsSince(start);
  return result;
}

std::vector<std::pair<std::string, int>> ReasonCounts(const RunResult& result) {
  std::vector<std::pair<std::string, int>> counts;
  for (const char* reason : {"ok", "obstacle_collision", "not_force_closure", "too_few_contacts", "start_in_collision",
                             "no_candidate"}) {
    counts.emplace_back(reason, 0);
  }
  auto bump = [&](const std::string& reason) {
    for (auto& [name, n] : counts)
      if (name == reason) ++n;
  };
  for (const Validation& v : result.validations) bump(v.reason);
  for (int k = static_cast<int>(result.proposal.grasps.size()); k < result.proposal.to_validate; ++k) bump("no_candidate");
  return counts;
}

GraspFile MakeGraspFile(const Scene& scene, const std::string& scene_path, const RunOptions& options, const RunResult& r) {
  const Hand& hand = *scene.hand;
  const KinematicModel& m = hand.model();
  const SceneFacts& facts = r.facts;
  const MethodStats& stats = r.proposal.stats;
  GraspFile f;
  f.validated = r.validated;
  f.scene = scene_path;
  f.scene_digest = SceneDigest(scene);
  f.hand = hand.name();
  f.urdf = hand.sidecar().urdf.string();
  f.preshape = scene.preshape;
  f.method = r.method;
  f.seed = options.seed;
  f.params = FlattenParams(scene.params);
  f.object.mesh = scene.object.mesh.string();
  f.object.X_WO = FilePose::Of(scene.object.X_WB);
  f.object.centroid_W = facts.object_centroid;
  f.object.max_radius = facts.object_max_radius;
  f.planner = {stats.seeds, facts.eligible_samples, facts.object_samples, facts.hand_samples, stats.generations,
               stats.hit_generation_cap, stats.evaluations, facts.rays, stats.best_cost, stats.median_cost,
               r.proposal.to_validate};
  const RunTimings& t = r.timings;
  f.timings = {t.sampling_s, t.cylcm_s, t.concm_s, t.cost_s, t.snap_s, t.total_s, t.validation_s};

  auto joints = [&](const Eigen::VectorXd& q) {
    std::vector<std::pair<std::string, double>> out;
    for (int d = 0; d < m.num_dofs(); ++d) out.emplace_back(m.dof_joint(d).name, q[d]);
    return out;
  };
  const Eigen::Isometry3d X_HR = hand.ApproachFrame(facts.preshape_q).inverse();
  // Every SPEC §8 key on every grasp, so that readers of the fixed shape can load any file (the
  // keys added since, reason_detail and diagnostics, where they apply).
  for (int k = 0; k < r.proposal.to_validate; ++k) {
    GraspFileEntry e;
    e.rank = k + 1;
    if (k >= static_cast<int>(r.proposal.grasps.size())) {
      e.has_candidate = false;
      e.joints = joints(facts.preshape_q);
      e.validated = r.validated;
      e.reason = "no_candidate";
      f.grasps.push_back(std::move(e));
      continue;
    }
    const ProposedGrasp& g = r.proposal.grasps[k];
    const CostTerms& terms = g.candidate.terms;
    e.cost = terms.cost, e.F = terms.fit, e.S = terms.safety, e.X = terms.approach;
    e.fit_set = terms.distal_set ? "distal" : "all";
    e.planner_hpo = FilePose::Of(g.candidate.hpo.Pose());
    e.snapped_hpo = FilePose::Of(g.start.Pose());
    e.preshape = g.preshape;
    e.rule = g.rule;
    e.cylcm_score = g.score;
    const GraspDiagnostics& d = r.diagnostics[k];
    e.hull_share = d.hull_share, e.snap_mm = d.snap_mm, e.snap_deg = d.snap_deg;
    if (!r.validated) {
      e.X_WH = FilePose::Of(g.start.Pose());
      e.X_WR = FilePose::Of(g.start.Pose() * X_HR);
      e.joints = joints(facts.preshape_q);
      e.reason = "not_validated";
      f.grasps.push_back(std::move(e));
      continue;
    }
    const Validation& v = r.validations[k];
    e.X_WH = FilePose::Of(v.X_WH);
    e.X_WR = FilePose::Of(v.X_WR);
    e.joints = joints(v.q);
    e.validated = true;
    e.valid = v.valid;
    e.reason = v.reason;
    e.reason_detail = v.reason_detail;
    e.epsilon = v.epsilon;
    e.backoff = v.backoff;
    e.controller_steps = v.controller_steps;
    for (const Eigen::VectorXd& q : v.path) e.path.emplace_back(q.data(), q.data() + q.size());
    e.validation_s = v.timings.total_s;
    for (const auto& touch : v.obstacle_touches) e.obstacle_touches.push_back({m.links()[touch.link].name, facts.body_names[touch.body]});
    for (const GraspContact& c : v.contacts) e.contacts.push_back({c.position, c.normal, m.links()[c.link].name});
    f.grasps.push_back(std::move(e));
  }
  return f;
}

}  // namespace graspsynth
