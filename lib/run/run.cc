#include "run/run.h"

#include "baselines/baselines.h"
#include "core/parallel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace graspsynth {

bool ParseMethod(const std::string& text, Method* method) {
  if (text == "ga") *method = Method::kGa;
  else if (text == "random") *method = Method::kRandom;
  else if (text == "table") *method = Method::kTable;
  else if (text == "primitives") *method = Method::kPrimitives;
  else return false;
  return true;
}

std::string MethodName(Method method) {
  switch (method) {
    case Method::kGa: return "ga";
    case Method::kRandom: return "random";
    case Method::kTable: return "table";
    case Method::kPrimitives: return "primitives";
  }
  return "?";
}

std::filesystem::path DefaultTableCache() {
  if (const char* dir = std::getenv("GRASPSYNTH_CACHE"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "graspsynth";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "graspsynth";
  return std::filesystem::temp_directory_path() / "graspsynth-cache";
}

SceneModels PrepareScene(const Scene& scene, int threads) {
  const auto start = std::chrono::steady_clock::now();
  const Params& params = scene.params;
  const Hand& hand = *scene.hand;
  const HandSidecar& sc = hand.sidecar();
  const Preshape* preshape = hand.FindPreshape(scene.preshape);
  if (preshape == nullptr) throw std::invalid_argument("PrepareScene: the scene's preshape '" + scene.preshape + "' is not the hand's");
  SceneModels m;
  m.world = MakeWorld(scene);
  m.samples = SampleSceneObject(scene);
  m.preshape_q = hand.Configuration(*preshape);
  HandSamples hand_samples = SampleHandSurface(hand, m.preshape_q, params.sampling);
  m.sampling_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.maps = ComputeClearanceMaps(*m.world, m.samples.combined, sc.cylinder.radius, sc.cylinder.length, sc.l_max,
                                params.clearance, threads);
  m.cost = std::make_unique<CostModel>(m.samples.combined, m.maps.unsafe, std::move(hand_samples), sc.cylinder, params.cost);
  for (const DirectedPoint& s : m.samples.surface) m.object_centroid += s.p;
  m.object_centroid /= static_cast<double>(std::max<size_t>(1, m.samples.surface.size()));
  for (const Eigen::Vector3d& v : scene.object.geometry->surface.vertices) {
    m.object_max_radius = std::max(m.object_max_radius, (scene.object.X_WB * v - m.object_centroid).norm());
  }
  m.validator = std::make_unique<Validator>(hand, *m.world, params, m.object_centroid, m.object_max_radius);
  return m;
}

std::vector<Hpo> SceneSeeds(const Scene& scene, const SceneModels& models, int count, Rng& rng) {
  const HandSidecar& sc = scene.hand->sidecar();
  return DrawSeeds(models.samples.combined, models.maps.cylinder, sc.cylinder.length, sc.l_max, count, rng);
}

namespace {

// Validates every planned grasp of `result` from its pose (snapped, or placed for a baseline)
// and its own preshape, and records the time.
void ValidatePlanned(const SceneModels& models, bool refine, int threads, RunResult* result) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Eigen::VectorXd> q0;
  for (const PlannedGrasp& g : result->grasps) {
    poses.push_back(g.snapped.Pose());
    q0.push_back(g.q0);
  }
  std::vector<Validation> checked = ValidateAll(models, poses, q0, refine, threads);
  for (size_t k = 0; k < checked.size(); ++k) {
    result->grasps[k].validated = true;
    result->grasps[k].validation = std::move(checked[k]);
  }
  result->validated = true;
  result->timings.validation_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

RunResult RunPlanner(const Scene& scene, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const SceneModels models = PrepareScene(scene, options.threads);
  const double prepare_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RunResult result = RunPlanner(scene, models, options);
  result.timings.total_s += prepare_s;
  return result;
}

RunResult RunPlanner(const Scene& scene, const SceneModels& models, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); };
  const auto start = Clock::now();
  RunResult result;
  const Params& params = scene.params;
  const HandSidecar& sc = scene.hand->sidecar();

  const ObjectSamples& samples = models.samples;
  const ClearanceMaps& maps = models.maps;
  const CostModel& model = *models.cost;
  result.preshape_q = models.preshape_q;
  result.object_samples = static_cast<int>(samples.combined.size());
  result.hand_samples = static_cast<int>(model.hand_samples().points.size());
  for (int b = 0; b < models.world->num_bodies(); ++b) result.body_names.push_back(models.world->body(b).geometry->name);
  result.object_centroid = models.object_centroid;
  result.object_max_radius = models.object_max_radius;
  result.timings.sampling_s = models.sampling_seconds;
  result.timings.cylcm_s = maps.cylinder_seconds;
  result.timings.concm_s = maps.cone_seconds;
  result.rays = maps.rays;
  for (double c : maps.cylinder) result.eligible_samples += c > sc.cylinder.length;

  auto t = Clock::now();
  ContactQuery query(*models.world);
  if (options.method == Method::kTable || options.method == Method::kPrimitives) {
    // The baselines (SPEC §5): placed grasps, each closed from its own preshape, no snap and no
    // refinement.
    std::vector<BaselineGrasp> placed;
    std::vector<double> scores;
    const Hand& hand = *scene.hand;
    if (options.method == Method::kTable) {
      bool rebuilt = false;
      const auto build = Clock::now();
      const GraspTable table = CachedGraspTable(scene, params, options.table_cache.empty() ? DefaultTableCache() : options.table_cache,
                                                options.threads, &rebuilt);
      const double build_s = seconds(build);
      const auto ranked = RankTable(table, *models.world, scene.object.X_WB, samples.combined, maps.cylinder);
      result.to_validate = options.validate > 0 ? options.validate : params.baselines.table_replay;
      for (const auto& [index, score] : ranked) {
        if (static_cast<int>(placed.size()) >= result.to_validate) break;
        placed.push_back(table.grasps[index]);
        scores.push_back(score);
      }
      char line[256];
      std::snprintf(line, sizeof(line), "grasp table %s: %zu force-closure grasps of %d tried (%s, %.2f s)", table.key.c_str(),
                    table.grasps.size(), table.tried, rebuilt ? "built" : "from the cache", build_s);
      result.baseline_summary = line;
    } else {
      if (scene.object.decomposition.empty()) {
        throw std::invalid_argument("the object has no primitive decomposition (give 'decomposition:' in the scene)");
      }
      const std::vector<PrimitiveRule> rules = PrimitiveRules(scene.object.decomposition, params.baselines);
      int dropped = 0;
      placed = PlaceRules(rules, hand, *models.validator, scene.object.X_WB, scene.preshape, query, &dropped);
      scores.assign(placed.size(), 0.0);
      result.to_validate = static_cast<int>(placed.size());
      if (options.validate > 0) result.to_validate = std::min(result.to_validate, options.validate);
      placed.resize(result.to_validate);
      result.baseline_summary = std::to_string(rules.size()) + " primitive rule grasps of " +
                                std::to_string(scene.object.decomposition.size()) + " primitives, " +
                                std::to_string(rules.size() - dropped) + " placed (" + std::to_string(dropped) +
                                " never met the object)";
    }
    result.timings.cost_s = seconds(t);
    for (size_t k = 0; k < placed.size(); ++k) {
      PlannedGrasp g;
      g.rank = static_cast<int>(k) + 1;
      g.candidate.hpo = Hpo::FromPose(scene.object.X_WB * placed[k].X_OH);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      g.candidate.terms = {nan, nan, 1, nan, false};
      g.snapped = g.candidate.hpo;
      g.preshape = placed[k].preshape;
      g.q0 = hand.Configuration(*hand.FindPreshape(g.preshape));
      g.rule = placed[k].rule;
      g.score = scores[k];
      result.grasps.push_back(std::move(g));
    }
    result.seeds = static_cast<int>(placed.size());
    result.best_cost = result.median_cost = std::numeric_limits<double>::quiet_NaN();
    // No snap and no refinement for the baselines (SPEC §5).
    if (options.validate != 0) ValidatePlanned(models, /*refine=*/false, options.threads, &result);
    result.timings.total_s = seconds(start);
    return result;
  }

  // Seeds and the search.
  Rng master(options.seed);
  Rng seed_rng = master.Child(1);
  Rng search_rng = master.Child(2);
  std::vector<Candidate> ranked;
  const int population = params.ga.population;
  if (options.method == Method::kGa) {
    const std::vector<Hpo> seeds = SceneSeeds(scene, models, population, seed_rng);
    result.seeds = static_cast<int>(seeds.size());
    GaResult ga = RunGa(model, seeds, params.ga, search_rng, query);
    result.generations = ga.generations;
    result.hit_generation_cap = ga.hit_cap;
    result.evaluations = ga.evaluations;
    ranked = std::move(ga.population);
    result.to_validate = static_cast<int>(std::round(params.ga.validate_fraction * population));
    if (options.validate > 0) result.to_validate = options.validate;
  } else {
    const int count = params.random.seed_multiplier * population;
    const std::vector<Hpo> seeds = SceneSeeds(scene, models, count, seed_rng);
    result.seeds = static_cast<int>(seeds.size());
    ranked = RankSeeds(model, seeds, query);
    result.evaluations = static_cast<long long>(seeds.size());
    result.to_validate = static_cast<int>(std::round(params.random.validate_fraction * count));
    if (options.validate > 0) result.to_validate = options.validate;
  }
  result.timings.cost_s = seconds(t);

  std::vector<double> finite;
  for (const Candidate& c : ranked)
    if (std::isfinite(c.terms.cost)) finite.push_back(c.terms.cost);
  if (!finite.empty()) {
    result.best_cost = finite.front();
    result.median_cost = finite[finite.size() / 2];
  } else {
    result.best_cost = result.median_cost = std::numeric_limits<double>::infinity();
  }

  // Snap the candidates to validate (finite cost only; the missing ones are no_candidate).
  t = Clock::now();
  for (const Candidate& c : ranked) {
    if (static_cast<int>(result.grasps.size()) >= result.to_validate || !std::isfinite(c.terms.cost)) break;
    PlannedGrasp g;
    g.rank = static_cast<int>(result.grasps.size()) + 1;
    g.candidate = c;
    g.snapped = Snap(model, c);
    g.preshape = scene.preshape;
    g.q0 = models.preshape_q;
    result.grasps.push_back(std::move(g));
  }
  result.timings.snap_s = seconds(t);

  // Validation of the snapped candidates, with refinement (SPEC §4).
  if (options.validate != 0) ValidatePlanned(models, /*refine=*/true, options.threads, &result);
  result.timings.total_s = seconds(start);
  return result;
}

std::vector<Validation> ValidateAll(const SceneModels& models, const std::vector<Eigen::Isometry3d>& X_WH,
                                    const std::vector<Eigen::VectorXd>& q0, bool refine, int threads) {
  std::vector<Validation> out(X_WH.size());
  const int n = static_cast<int>(X_WH.size());
  const int workers = std::max(1, std::min(threads, n));
  RunWorkers(workers, [&](int w) {
    ContactQuery query(*models.world);
    for (int k = w; k < n; k += workers) {
      out[k] = models.validator->Validate(X_WH[k], q0.empty() ? models.preshape_q : q0[k], refine, query);
    }
  });
  return out;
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
  for (const PlannedGrasp& g : result.grasps)
    if (g.validated) bump(g.validation.reason);
  for (int k = static_cast<int>(result.grasps.size()); k < result.to_validate; ++k) bump("no_candidate");
  return counts;
}

}  // namespace graspsynth
