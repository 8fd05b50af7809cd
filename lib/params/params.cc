#include "params/params.h"

#include <sstream>

#include "core/number.h"
#include "core/pose.h"

namespace graspsynth {

void ForEachParam(Params& p, const std::function<void(const ParamField&)>& visit) {
  const double kInf = std::numeric_limits<double>::infinity();
  const Range pos = Range::Positive();
  const Range nonneg = Range::NonNegative();
  const Range unit = Range::Closed(0.0, 1.0);
  const Range unit_open = Range::OpenClosed(0.0, 1.0);
  const Range count{1, 1e6};

  visit({"sampling", "object_spacing", &p.sampling.object_spacing, pos, {}, "m; spacing of object samples O_dp"});
  visit({"sampling", "hand_spacing", &p.sampling.hand_spacing, pos, {}, "m; spacing of hand contact samples"});
  visit({"sampling", "hand_facing_angle", &p.sampling.hand_facing_angle, Range::OpenClosed(0.0, M_PI), {},
         "rad; max angle between a hand sample's normal and its closing motion"});
  visit({"sampling", "sampling_seed", &p.sampling.sampling_seed, {}, {}, "seed of the fixed surface sampling"});

  visit({"clearance", "cone_half_angle", &p.clearance.cone_half_angle, Range{0.0, M_PI / 2, true, true}, {},
         "rad; phi, ConCM cone half-angle"});
  visit({"clearance", "safety_threshold", &p.clearance.safety_threshold, pos, {},
         "m; beta, ConCM below this marks a sample unsafe"});
  visit({"clearance", "cylinder_rings", &p.clearance.cylinder_rings, Range{0, 64}, {}, "rings of CylCM rays"});
  visit({"clearance", "cylinder_ray_spacing", &p.clearance.cylinder_ray_spacing, pos, {},
         "m; arc spacing of the CylCM rays on each ring"});
  visit({"clearance", "cone_rings", &p.clearance.cone_rings, Range{0, 64}, {}, "rings of ConCM rays"});
  visit({"clearance", "cone_rays_per_ring", &p.clearance.cone_rays_per_ring, Range{3, 1024}, {},
         "rays on the outermost ConCM ring"});
  visit({"clearance", "ray_offset", &p.clearance.ray_offset, pos, {}, "m; epsilon, rays start at p + eps*n"});

  visit({"cost", "match_radius", &p.cost.match_radius, pos, {}, "m; gamma, match radius for S"});
  visit({"cost", "safety_weight", &p.cost.safety_weight, nonneg, {}, "zeta, weight of S"});
  visit({"cost", "direction_weight", &p.cost.direction_weight, nonneg, {}, "alpha, weight of directions"});
  visit({"cost", "hull_matches", &p.cost.hull_matches, {}, {"any", "fixed_part"},
         "which hand samples may match convex-hull samples"});
  visit({"cost", "approach_check", &p.cost.approach_check, {}, {"pose", "backoff"},
         "where X tests the fixed part's cylinder"});
  visit({"cost", "fit_at", &p.cost.fit_at, {}, {"pose", "backoff"}, "where the candidate is evaluated"});
  visit({"cost", "safety_set", &p.cost.safety_set, {}, {"nearest", "radius"},
         "which object samples S counts: each match within gamma, or all within gamma"});
  visit({"cost", "fit_set", &p.cost.fit_set, {}, {"min", "all"},
         "which hand samples F averages: the smaller of the fingertips' and all, or all"});
  visit({"cost", "penetration_weight", &p.cost.penetration_weight, nonneg, {},
         "weight of the hand's depth in the object, over every link's whole surface (0: off)"});
  visit({"cost", "penetration_tolerance", &p.cost.penetration_tolerance, nonneg, {},
         "m; depth in the object that penetration_weight does not count"});

  visit({"ga", "population", &p.ga.population, Range{2, 1e6}, {}, "individuals per generation"});
  visit({"ga", "parent_fraction", &p.ga.parent_fraction, unit_open, {}, "fraction kept as parents"});
  visit({"ga", "mutation_probability", &p.ga.mutation_probability, unit, {}, "per-value mutation probability"});
  visit({"ga", "quaternion_mutation", &p.ga.quaternion_mutation, nonneg, {}, "+- quaternion component perturbation"});
  visit({"ga", "position_mutation", &p.ga.position_mutation, nonneg, {}, "m; +- position perturbation"});
  visit({"ga", "convergence_tolerance", &p.ga.convergence_tolerance, nonneg, {}, "relative best-cost change"});
  visit({"ga", "convergence_generations", &p.ga.convergence_generations, count, {}, "generations without change"});
  visit({"ga", "convergence_top", &p.ga.convergence_top, count, {}, "best individuals whose mean cost the rule watches"});
  visit({"ga", "max_generations", &p.ga.max_generations, count, {}, "generation cap"});
  visit({"ga", "validate_fraction", &p.ga.validate_fraction, unit_open, {}, "top fraction validated"});
  visit({"ga", "selection_separation", &p.ga.selection_separation, nonneg, {},
         "m; least pose distance between validated candidates (0: top by cost)"});

  visit({"random", "seed_multiplier", &p.random.seed_multiplier, count, {}, "seeds = multiplier x population"});
  visit({"random", "validate_fraction", &p.random.validate_fraction, unit_open, {}, "top fraction validated"});
  visit({"random", "selection_separation", &p.random.selection_separation, nonneg, {},
         "m; least pose distance between validated candidates (0: top by cost)"});

  visit({"force_closure", "friction", &p.force_closure.friction, Range{0.0, kInf, true, false}, {}, "mu"});
  visit({"force_closure", "pyramid_edges", &p.force_closure.pyramid_edges, Range{3, 64}, {}, "rho"});
  visit({"force_closure", "solver", &p.force_closure.solver, {}, {"ipopt", "glpk"}, "LP backend"});
  visit({"force_closure", "interior_margin", &p.force_closure.interior_margin, pos, {},
         "LP t above this means strictly inside"});
  visit({"force_closure", "rank_tolerance", &p.force_closure.rank_tolerance, pos, {},
         "relative singular value threshold for rank 6"});

  visit({"validation", "penetration_tolerance", &p.validation.penetration_tolerance, nonneg, {},
         "m; deepest a refined hand may sit in the object"});
  visit({"validation", "finger_step", &p.validation.finger_step, pos, {}, "m; most a link point moves per controller step"});
  visit({"validation", "approach_step", &p.validation.approach_step, pos, {}, "m; refinement approach step"});
  visit({"validation", "contact_merge_distance", &p.validation.contact_merge_distance, nonneg, {},
         "m; one link's contacts closer than this merge"});
  visit({"validation", "stuck_fingers", &p.validation.stuck_fingers, {}, {"open", "stay"},
         "refinement (b) for a finger in contact from the start that never comes free"});

  visit({"baselines", "table_ray_spacing", &p.baselines.table_ray_spacing, pos, {}, "m; grasp-table approach-ray grid spacing"});
  visit({"baselines", "table_rolls", &p.baselines.table_rolls, Range{1, 360}, {}, "grasp-table rolls per direction"});
  visit({"baselines", "table_standoffs", &p.baselines.table_standoffs, Range{1, 100}, {}, "grasp-table standoffs"});
  visit({"baselines", "table_standoff_step", &p.baselines.table_standoff_step, nonneg, {}, "m; grasp-table standoff step"});
  visit({"baselines", "table_replay", &p.baselines.table_replay, Range{1, 1000000}, {}, "table grasps replayed in a scene"});
  visit({"baselines", "table_size", &p.baselines.table_size, Range{0, 100000000}, {},
         "force-closure grasps the table keeps (seeded subsample; 0: all)"});
  visit({"baselines", "primitive_side_angles", &p.baselines.primitive_side_angles, Range{1, 360}, {}, "side approaches around an axis"});
  visit({"baselines", "primitive_heights", &p.baselines.primitive_heights, Range{1, 100}, {}, "heights along a side"});
  visit({"baselines", "primitive_cap_rolls", &p.baselines.primitive_cap_rolls, Range{1, 360}, {}, "rolls onto a cap or end"});
  visit({"baselines", "primitive_standoffs", &p.baselines.primitive_standoffs, Range{1, 100}, {}, "primitive-grasp standoffs"});
  visit({"baselines", "primitive_standoff_step", &p.baselines.primitive_standoff_step, nonneg, {}, "m; primitive-grasp standoff step"});
  visit({"baselines", "primitive_grasps", &p.baselines.primitive_grasps, Range{0, 1e6}, {},
         "rule grasps per object from one target spacing (0: the fixed counts)"});

  visit({"two_handed", "pair_normal_angle", &p.two_handed.pair_normal_angle, Range::OpenClosed(0.0, M_PI / 2), {},
         "rad; a seed pair's normals oppose to within this"});
  visit({"two_handed", "pair_width_tolerance", &p.two_handed.pair_width_tolerance, nonneg, {},
         "m; a seed pair's distance is within this below the preshape's width"});
}

void ReadParams(YamlMap& map, Params* params) {
  // Group the fields by section so that each section's map reports its own unknown keys.
  std::vector<std::string> sections;
  std::vector<std::vector<ParamField>> fields;
  ForEachParam(*params, [&](const ParamField& f) {
    if (sections.empty() || sections.back() != f.section) {
      sections.push_back(f.section);
      fields.emplace_back();
    }
    fields.back().push_back(f);
  });
  for (size_t s = 0; s < sections.size(); ++s) {
    auto section = map.GetMap(sections[s]);
    if (!section) continue;
    for (const ParamField& f : fields[s]) {
      auto v = section->Get(f.key);
      if (!v) continue;
      std::visit(
          [&](auto* field) {
            using T = std::remove_pointer_t<decltype(field)>;
            if constexpr (std::is_same_v<T, double>) {
              v->As(field, f.range);
            } else if constexpr (std::is_same_v<T, int>) {
              v->As(field, static_cast<int>(f.range.min), static_cast<int>(std::min(f.range.max, 2e9)));
            } else if constexpr (std::is_same_v<T, uint64_t>) {
              v->As(field);
            } else {
              v->AsEnum(field, f.choices);
            }
          },
          f.value);
    }
    section->Finish();
  }
}

void LoadParamsFile(const std::filesystem::path& path, Params* params, Diagnostics& diagnostics) {
  auto file = YamlFile::Load(path, diagnostics);
  if (!file) return;
  auto root = file->Root();
  if (!root) return;
  ReadParams(*root, params);
  root->Finish();
}

std::vector<std::pair<std::string, std::string>> FlattenParams(const Params& params) {
  Params copy = params;
  std::vector<std::pair<std::string, std::string>> out;
  ForEachParam(copy, [&](const ParamField& f) {
    std::string text = std::visit(
        [](auto* field) -> std::string {
          using T = std::remove_pointer_t<decltype(field)>;
          if constexpr (std::is_same_v<T, double>) {
            return FormatDouble(*field);
          } else if constexpr (std::is_same_v<T, std::string>) {
            return *field;
          } else {
            return std::to_string(*field);
          }
        },
        f.value);
    out.emplace_back(f.section + "." + f.key, text);
  });
  return out;
}

std::string ParamsToYaml(const Params& params) {
  std::ostringstream out;
  std::string section;
  for (const auto& [key, value] : FlattenParams(params)) {
    const std::string s = key.substr(0, key.find('.'));
    if (s != section) {
      out << s << ":\n";
      section = s;
    }
    out << "  " << key.substr(key.find('.') + 1) << ": " << value << "\n";
  }
  return out.str();
}

}  // namespace graspsynth
