// Whole runs: the GA finds lower-cost candidates than random sampling at the paper's budgets,
// and a run is a function of its seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "run/run.h"
#include "scene/random_scene.h"
#include "util/test_util.h"

namespace graspsynth {
namespace {

std::optional<Scene> Load(const std::filesystem::path& path) {
  Diagnostics d;
  auto scene = LoadScene(path, Params{}, d);
  EXPECT_TRUE(scene.has_value()) << (d.items().empty() ? "" : d.items().front().Format());
  return scene;
}

std::filesystem::path Generated(const std::string& object, uint64_t seed) {
  RandomSceneOptions o;
  o.object = object;
  o.seed = seed;
  o.objects_dir = testing::SourceDir() / "scenes/objects";
  const auto dir = testing::FreshTempDir("run");
  o.scene_dir = dir;
  o.hand = testing::SourceDir() / "hands/barrett/barrett.yaml";
  return testing::WriteText(dir / "scene.yaml", RandomSceneYaml(o));
}

double MeanTopCost(const std::vector<Candidate>& ranked, size_t k) {
  double sum = 0;
  size_t n = 0;
  for (; n < k && n < ranked.size() && std::isfinite(ranked[n].terms.cost); ++n) sum += ranked[n].terms.cost;
  return n == k ? sum / k : std::numeric_limits<double>::infinity();
}

// Per scene: the models once, then 10 seeds of each method at the paper's seed budgets (160 vs
// 10,080). The GA must always improve on its own seeds. With the stopping rule watching the mean
// cost of the top 16 (the candidates that are validated), the GA's top 16 must have a lower mean
// cost than random sampling's. With the paper's rule (the best individual alone, the default) the
// GA stops after about 10 generations; those numbers are printed, not asserted (see docs/design.md).
TEST(GaVersusRandom, PaperBudgets) {
  const std::vector<std::filesystem::path> scenes{testing::SourceDir() / "scenes/4B-seed7.yaml", Generated("B", 21),
                                                  Generated("D", 22)};
  for (const auto& path : scenes) {
    auto scene = Load(path);
    ASSERT_TRUE(scene.has_value());
    const Params& p = scene->params;
    const SceneModels models = PrepareScene(*scene, 2);
    const CostModel& model = *models.cost;
    ContactQuery query(*models.world);
    GaParams paper = p.ga, top16 = p.ga;
    paper.convergence_top = 1;  // the paper's literal rule: the best individual
    top16.convergence_top = 16;  // the default: the mean of the 16 that are validated
    double paper_rule = 0, top_rule = 0, own_seeds = 0, random = 0;
    double paper_generations = 0, top_generations = 0;
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      Rng master(seed);
      Rng seeds_rng = master.Child(1);
      const auto ga_seeds = SceneSeeds(*scene, models, p.ga.population, seeds_rng);
      Rng a = master.Child(2), b = master.Child(2);
      const GaResult with_paper_rule = RunGa(model, ga_seeds, paper, a, query);
      const GaResult with_top_rule = RunGa(model, ga_seeds, top16, b, query);
      paper_rule += MeanTopCost(with_paper_rule.population, 16);
      top_rule += MeanTopCost(with_top_rule.population, 16);
      paper_generations += with_paper_rule.generations;
      top_generations += with_top_rule.generations;
      own_seeds += MeanTopCost(RankSeeds(model, ga_seeds, query), 16);
      Rng random_rng = master.Child(3);
      random += MeanTopCost(RankSeeds(model, SceneSeeds(*scene, models, p.random.seed_multiplier * p.ga.population, random_rng),
                                      query),
                            16);
    }
    std::printf("%s: mean top-16 cost over 10 seeds: random sampling (10,080) %.5f; GA seeds %.5f; GA, paper's rule "
                "%.5f (%.1f generations); GA, top-16 rule %.5f (%.1f generations)\n",
                path.filename().string().c_str(), random / 10, own_seeds / 10, paper_rule / 10, paper_generations / 10,
                top_rule / 10, top_generations / 10);
    // Elitism makes the first nearly certain; it fails only if the GA's ranking is broken.
    EXPECT_LT(paper_rule, own_seeds) << path;
    EXPECT_LT(top_rule, random) << path;
  }
}

TEST(Run, ASeedDeterminesTheRun) {
  auto scene = Load(testing::SourceDir() / "scenes/4B-seed7.yaml");
  ASSERT_TRUE(scene.has_value());
  const RunResult a = RunMethod(*scene, {"ga", 3, 1});
  const RunResult b = RunMethod(*scene, {"ga", 3, 2});
  const RunResult c = RunMethod(*scene, {"ga", 4, 1});
  const auto& ga = a.proposal.grasps;
  ASSERT_EQ(ga.size(), 16u);
  ASSERT_EQ(ga.size(), b.proposal.grasps.size());
  for (size_t i = 0; i < ga.size(); ++i) {
    EXPECT_EQ(ga[i].candidate.terms.cost, b.proposal.grasps[i].candidate.terms.cost);
    EXPECT_EQ(ga[i].start.p, b.proposal.grasps[i].start.p);
    EXPECT_EQ(ga[i].start.q.coeffs(), b.proposal.grasps[i].start.q.coeffs());
    EXPECT_EQ(a.validations[i].reason, b.validations[i].reason);
  }
  EXPECT_NE(ga[0].candidate.hpo.p, c.proposal.grasps[0].candidate.hpo.p);
  EXPECT_EQ(a.proposal.to_validate, 16);
  EXPECT_GE(a.proposal.stats.generations, scene->params.ga.convergence_generations);
}

TEST(Run, ProgressIsToldEveryValidationAndChangesNothing) {
  auto scene = Load(testing::SourceDir() / "scenes/4B-seed7.yaml");
  ASSERT_TRUE(scene.has_value());
  const RunResult quiet = RunMethod(*scene, {"ga", 3, 2});
  std::mutex mutex;
  std::vector<long> done;
  long total = 0;
  RunOptions options{"ga", 3, 2};
  options.progress = [&](const char* step, long d, long t) {
    const std::lock_guard<std::mutex> lock(mutex);
    EXPECT_STREQ(step, "validating");
    done.push_back(d);
    total = t;
  };
  const RunResult told = RunMethod(*scene, options);
  ASSERT_EQ(done.size(), 16u);
  EXPECT_EQ(total, 16);
  std::sort(done.begin(), done.end());
  for (long k = 0; k < 16; ++k) EXPECT_EQ(done[k], k + 1);  // each count once, from any thread
  ASSERT_EQ(told.validations.size(), quiet.validations.size());
  for (size_t k = 0; k < told.validations.size(); ++k) {
    EXPECT_EQ(told.validations[k].reason, quiet.validations[k].reason);
    EXPECT_EQ(told.validations[k].epsilon, quiet.validations[k].epsilon);
  }
}

}  // namespace
}  // namespace graspsynth

namespace graspsynth {
namespace {

// A two-handed run (paper §VI) on scene 5: the default method of a pair is two_handed; its
// every valid grasp has contacts of both hands; the one-hand methods refuse the pair, and two_handed one hand.
TEST(Run, TwoHandedPlansWithBothHandsAndTheOneHandMethodsRefuseAPair) {
  Params params;
  params.force_closure.solver = "glpk";
  Diagnostics d;
  auto scene = LoadScene(testing::SourceDir() / "scenes/5-carton.yaml", params, d);
  ASSERT_TRUE(scene.has_value()) << d.FormatAll();
  ASSERT_TRUE(scene->hand->is_pair());
  EXPECT_EQ(DefaultMethod(*scene->hand), "two_handed");
  for (const char* one_hand : {"ga", "random", "table", "primitives", "seed"}) {
    EXPECT_NE(FindMethod(one_hand)->Unsupported(*scene).find("two-handed pair"), std::string::npos) << one_hand;
  }
  RunOptions options;
  options.method = "two_handed";
  options.seed = 1;
  const RunResult r = RunMethod(*scene, options);
  ASSERT_EQ(r.proposal.to_validate, 16);
  const KinematicModel& m = scene->hand->model();
  int valid = 0;
  for (const Validation& v : r.validations) {
    if (!v.valid) continue;
    ++valid;
    bool left = false, right = false;
    for (const GraspContact& c : v.contacts) {
      const std::string& link = m.links()[c.link].name;
      left |= link.rfind("l_", 0) == 0;
      right |= link.rfind("r_", 0) == 0;
    }
    EXPECT_TRUE(left && right) << "a valid two-handed grasp touches the object with both hands";
  }
  EXPECT_GE(valid, 1);
  Diagnostics d2;
  auto one = LoadScene(testing::SourceDir() / "scenes/4A-seed7.yaml", params, d2);
  ASSERT_TRUE(one.has_value());
  EXPECT_NE(FindMethod("two_handed")->Unsupported(*one).find("is one hand"), std::string::npos);
}

}  // namespace
}  // namespace graspsynth
