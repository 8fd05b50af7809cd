// Params: overrides from YAML, strict rejection of bad input, and the writer/reader round trip.
#include "params/params.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <map>

#include "util/test_util.h"

namespace graspsynth {
namespace {

using ::testing::HasSubstr;

// Reads inline YAML over *params the way a params file is read (root Finish included).
void ReadText(const std::string& text, Params* params, Diagnostics& diag) {
  auto file = YamlFile::Parse(text, "p.yaml", diag);
  ASSERT_TRUE(file) << diag.FormatAll();
  auto root = file->Root();
  ASSERT_TRUE(root) << diag.FormatAll();
  ReadParams(*root, params);
  root->Finish();
}

std::map<std::string, std::string> FlatMap(const Params& p) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : FlattenParams(p)) out[k] = v;
  return out;
}

TEST(ParamsTest, DefaultsAreThePapersValues) {
  const auto flat = FlatMap(Params{});
  EXPECT_EQ(flat.at("ga.population"), "160");
  EXPECT_EQ(flat.at("ga.mutation_probability"), "0.25");
  EXPECT_EQ(flat.at("force_closure.friction"), "0.75");
  EXPECT_EQ(flat.at("force_closure.pyramid_edges"), "8");
  EXPECT_EQ(flat.at("force_closure.solver"), "ipopt");
  EXPECT_EQ(flat.at("clearance.cone_half_angle"), "0.7853981633974483");
  EXPECT_EQ(flat.at("sampling.sampling_seed"), "20080101");
  // Every field once, keys unique.
  EXPECT_EQ(flat.size(), FlattenParams(Params{}).size());
}

TEST(ParamsTest, OverridesAreApplied) {
  Params p;
  Diagnostics diag;
  ReadText(
      "ga:\n"
      "  population: 50\n"
      "  mutation_probability: 0.5\n"
      "force_closure:\n"
      "  solver: glpk\n"
      "  friction: 0.3\n"
      "sampling:\n"
      "  sampling_seed: 18446744073709551615\n",
      &p, diag);
  EXPECT_TRUE(diag.items().empty()) << diag.FormatAll();
  EXPECT_EQ(p.ga.population, 50);
  EXPECT_EQ(p.ga.mutation_probability, 0.5);
  EXPECT_EQ(p.force_closure.solver, "glpk");
  EXPECT_EQ(p.force_closure.friction, 0.3);
  EXPECT_EQ(p.sampling.sampling_seed, std::numeric_limits<uint64_t>::max());
  // Untouched fields keep their defaults.
  EXPECT_EQ(p.ga.max_generations, 200);
  EXPECT_EQ(p.clearance.safety_threshold, 0.05);
}

TEST(ParamsTest, UnknownSectionNamesTheSections) {
  Params p;
  Diagnostics diag;
  ReadText("genetic:\n  population: 10\n", &p, diag);
  ASSERT_EQ(diag.error_count(), 1) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(),
            "p.yaml:1:1: error: at 'genetic': unknown key 'genetic' (expected one of: baselines, clearance, cost, "
            "force_closure, ga, random, sampling, two_handed, validation)");
  EXPECT_EQ(p.ga.population, 160);
}

TEST(ParamsTest, UnknownKeyNamesTheSectionsKeys) {
  Params p;
  Diagnostics diag;
  ReadText("force_closure:\n  friction: 0.5\n  mu: 0.5\n", &p, diag);
  ASSERT_EQ(diag.error_count(), 1) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(),
            "p.yaml:3:3: error: at 'force_closure.mu': unknown key 'mu' (expected one of: friction, "
            "interior_margin, pyramid_edges, rank_tolerance, solver)");
  // The valid key beside it is still applied.
  EXPECT_EQ(p.force_closure.friction, 0.5);
}

TEST(ParamsTest, OutOfRangeValuesAreRejected) {
  Params p;
  Diagnostics diag;
  ReadText(
      "ga:\n"
      "  mutation_probability: 1.5\n"
      "  population: 0\n"
      "  parent_fraction: 0\n"
      "clearance:\n"
      "  cone_half_angle: 1.5707963267948966\n"
      "  cone_rays_per_ring: 2\n"
      "sampling:\n"
      "  object_spacing: -0.001\n"
      "  sampling_seed: -1\n",
      &p, diag);
  ASSERT_EQ(diag.error_count(), 7) << diag.FormatAll();
  const std::string text = diag.FormatAll();
  EXPECT_THAT(text, HasSubstr("p.yaml:2:25: error: at 'ga.mutation_probability': expected a number in [0, 1], got 1.5"));
  EXPECT_THAT(text, HasSubstr("p.yaml:3:15: error: at 'ga.population': expected an integer in [2, 1000000], got 0"));
  EXPECT_THAT(text, HasSubstr("p.yaml:4:20: error: at 'ga.parent_fraction': expected a number in (0, 1], got 0"));
  EXPECT_THAT(text, HasSubstr("at 'clearance.cone_half_angle': expected a number in (0, 1.5707963267948966), got "
                              "1.5707963267948966"));
  EXPECT_THAT(text,
              HasSubstr("at 'clearance.cone_rays_per_ring': expected an integer in [3, 1024], got 2"));
  EXPECT_THAT(text, HasSubstr("at 'sampling.object_spacing': expected a number in (0, "));
  EXPECT_THAT(text, HasSubstr("at 'sampling.sampling_seed': expected a non-negative integer, got '-1'"));
  // Nothing invalid was applied.
  EXPECT_EQ(p.ga.mutation_probability, 0.25);
  EXPECT_EQ(p.ga.population, 160);
  EXPECT_EQ(p.clearance.cone_rays_per_ring, 12);
  EXPECT_EQ(p.sampling.object_spacing, 0.005);
}

TEST(ParamsTest, WrongSolverNamesTheChoices) {
  Params p;
  Diagnostics diag;
  ReadText("force_closure:\n  solver: cplex\n", &p, diag);
  ASSERT_EQ(diag.error_count(), 1) << diag.FormatAll();
  EXPECT_EQ(diag.items()[0].Format(),
            "p.yaml:2:11: error: at 'force_closure.solver': expected one of: ipopt, glpk; got 'cplex'");
  EXPECT_EQ(p.force_closure.solver, "ipopt");
}

TEST(ParamsTest, WrongTypesAreRejected) {
  Params p;
  Diagnostics diag;
  ReadText("ga: 5\ncost:\n  match_radius: far\n  safety_weight: .nan\n", &p, diag);
  ASSERT_EQ(diag.error_count(), 3) << diag.FormatAll();
  const std::string text = diag.FormatAll();
  EXPECT_THAT(text, HasSubstr("p.yaml:1:5: error: at 'ga': expected a mapping, got '5'"));
  EXPECT_THAT(text, HasSubstr("p.yaml:3:17: error: at 'cost.match_radius': expected a number, got 'far'"));
  EXPECT_THAT(text, HasSubstr("p.yaml:4:18: error: at 'cost.safety_weight': expected a finite number, got '.nan'"));
}

// Every field set away from its default, with values whose text is tricky to round-trip.
Params Unusual() {
  Params p;
  p.sampling.object_spacing = 0.1 + 0.2;
  p.sampling.hand_spacing = 1e-7;
  p.sampling.hand_facing_angle = M_PI / 5;
  p.sampling.sampling_seed = std::numeric_limits<uint64_t>::max();
  p.clearance.cone_half_angle = 1.0 / 3.0;
  p.clearance.safety_threshold = 123456.789;
  p.clearance.cylinder_rings = 0;
  p.clearance.cylinder_ray_spacing = 0.0123;
  p.clearance.cone_rings = 7;
  p.clearance.cone_rays_per_ring = 5;
  p.clearance.ray_offset = 7e-5;
  p.cost.match_radius = 5e-324;  // the smallest subnormal
  p.cost.safety_weight = 1e300;
  p.cost.direction_weight = 2.0 / 7.0;
  p.cost.hull_matches = "fixed_part";
  p.cost.safety_set = "radius";
  p.cost.fit_set = "all";
  p.cost.approach_check = "backoff";
  p.cost.fit_at = "backoff";
  p.cost.penetration_weight = 0.75;
  p.cost.penetration_tolerance = 1.0 / 9.0;
  p.ga.population = 1000000;
  p.ga.parent_fraction = 1;
  p.ga.mutation_probability = 0;
  p.ga.convergence_top = 7;
  p.ga.quaternion_mutation = 0.123456789012345678;
  p.ga.position_mutation = 3;
  p.ga.convergence_tolerance = 1e-15;
  p.ga.convergence_generations = 1;
  p.ga.max_generations = 999999;
  p.ga.validate_fraction = 0.0625;
  p.ga.selection_separation = 0.0078125;
  p.random.seed_multiplier = 2;
  p.random.validate_fraction = 0.9999999999999999;
  p.random.selection_separation = 0.015625;
  p.force_closure.friction = 1.25;
  p.force_closure.pyramid_edges = 3;
  p.force_closure.solver = "glpk";
  p.force_closure.interior_margin = 2.2250738585072014e-308;
  p.force_closure.rank_tolerance = 0.5;
  p.validation.penetration_tolerance = 0.0015;
  p.validation.finger_step = 0.0017453292519943295;
  p.validation.approach_step = 4.5;
  p.validation.contact_merge_distance = 0.0035;
  p.validation.stuck_fingers = "stay";
  p.baselines.table_ray_spacing = 0.0375;
  p.baselines.table_rolls = 3;
  p.baselines.table_standoffs = 5;
  p.baselines.table_standoff_step = 0.0125;
  p.baselines.table_replay = 9;
  p.baselines.table_size = 17;
  p.baselines.primitive_side_angles = 5;
  p.baselines.primitive_heights = 2;
  p.baselines.primitive_cap_rolls = 3;
  p.baselines.primitive_standoffs = 4;
  p.baselines.primitive_standoff_step = 0.03125;
  p.baselines.primitive_grasps = 123;
  p.two_handed.pair_normal_angle = 0.7853981633974483;
  p.two_handed.pair_width_tolerance = 0.0625;
  return p;
}

TEST(ParamsTest, UnusualDiffersFromDefaultsInEveryField) {
  // Guards the round-trip test below: it only proves something if every field changes.
  const auto a = FlattenParams(Params{}), b = FlattenParams(Unusual());
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NE(a[i].second, b[i].second) << a[i].first;
}

TEST(ParamsTest, YamlRoundTripIsExact) {
  for (const Params& original : {Params{}, Unusual()}) {
    const std::string yaml = ParamsToYaml(original);
    Params read_back;
    Diagnostics diag;
    ReadText(yaml, &read_back, diag);
    EXPECT_TRUE(diag.items().empty()) << diag.FormatAll() << yaml;
    EXPECT_EQ(FlattenParams(read_back), FlattenParams(original)) << yaml;
    EXPECT_EQ(ParamsToYaml(read_back), yaml);
  }
}

TEST(ParamsTest, ParamsToYamlLayout) {
  const std::string yaml = ParamsToYaml(Params{});
  EXPECT_THAT(yaml, ::testing::StartsWith("sampling:\n  object_spacing: 0.005\n"));
  EXPECT_THAT(yaml, HasSubstr("\nga:\n  population: 160\n"));
  EXPECT_THAT(yaml, HasSubstr("\nforce_closure:\n  friction: 0.75\n  pyramid_edges: 8\n  solver: ipopt\n"));
}

TEST(ParamsTest, LoadParamsFileReadsAFileAndReportsAMissingOne) {
  const auto dir = testing::FreshTempDir("params");
  const auto path = testing::WriteText(dir / "p.yaml", "cost:\n  match_radius: 0.03\n");
  Params p;
  Diagnostics diag;
  LoadParamsFile(path, &p, diag);
  EXPECT_TRUE(diag.items().empty()) << diag.FormatAll();
  EXPECT_EQ(p.cost.match_radius, 0.03);
  LoadParamsFile(dir / "absent.yaml", &p, diag);
  ASSERT_EQ(diag.error_count(), 1);
  EXPECT_THAT(diag.items()[0].Format(), HasSubstr("absent.yaml: error: cannot open file"));
}

// configs/paper.yaml holds every parameter, each with the built-in default (the paper's value).
TEST(PaperConfig, HoldsEveryParameterWithThePapersValue) {
  const std::filesystem::path path = std::filesystem::path(GRASPSYNTH_SOURCE_DIR) / "configs/paper.yaml";
  Params from_file = Unusual();  // every field differs from the default before loading
  Diagnostics diag;
  LoadParamsFile(path, &from_file, diag);
  ASSERT_FALSE(diag.HasErrors()) << diag.FormatAll();
  EXPECT_EQ(FlattenParams(from_file), FlattenParams(Params{}));
  // The paper's numbers, spelled out.
  EXPECT_DOUBLE_EQ(from_file.clearance.cone_half_angle, M_PI / 4);
  EXPECT_DOUBLE_EQ(from_file.clearance.safety_threshold, 0.05);
  EXPECT_DOUBLE_EQ(from_file.cost.match_radius, 0.02);
  EXPECT_DOUBLE_EQ(from_file.cost.safety_weight, 0.02);
  EXPECT_DOUBLE_EQ(from_file.cost.direction_weight, 0.01);
  EXPECT_DOUBLE_EQ(from_file.force_closure.friction, 0.75);
  EXPECT_EQ(from_file.force_closure.pyramid_edges, 8);
  EXPECT_EQ(from_file.ga.population, 160);
  EXPECT_DOUBLE_EQ(from_file.ga.parent_fraction, 0.5);
  EXPECT_DOUBLE_EQ(from_file.ga.mutation_probability, 0.25);
  EXPECT_DOUBLE_EQ(from_file.ga.quaternion_mutation, 0.1);
  EXPECT_DOUBLE_EQ(from_file.ga.position_mutation, 0.03);
  EXPECT_EQ(from_file.ga.convergence_generations, 4);
  EXPECT_DOUBLE_EQ(from_file.ga.validate_fraction, 0.1);
  EXPECT_EQ(from_file.random.seed_multiplier, 63);
}

}  // namespace
}  // namespace graspsynth
