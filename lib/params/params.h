// Every tunable parameter of graspsynth, one Params struct per stage, with the paper's values as
// defaults (SPEC §3; `configs/paper.yaml` holds the same values explicitly).
//
// Precedence: the defaults below → a params file (`configs/*.yaml`) → a scene's `params:` block →
// command-line overrides. `ForEachParam` is the one list of every field: the YAML reader, the
// writer of resolved parameters and the documentation all walk it, so a field cannot be read
// without being written or documented.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "core/diagnostics.h"
#include "core/yaml_reader.h"

namespace graspsynth {

/// Sampling of directed points on objects and hands (SPEC §2).
struct SamplingParams {
  double object_spacing{0.005};  ///< m; spacing of object surface and hull samples (O_dp)
  double hand_spacing{0.010};    ///< m; spacing of hand contact samples (S is a count, so part of the cost)
  double hand_facing_angle{0.8726646259971648};  ///< rad; a hand sample is on the grasping surface
                                                 ///< when its normal is within this angle of the
                                                 ///< way the point moves as the hand closes (50°)
  uint64_t sampling_seed{20080101};  ///< seed of the (fixed) surface sampling, not of the runs
};

/// Clearance maps (SPEC §3.1–3.2).
struct ClearanceParams {
  double cone_half_angle{M_PI / 4};  ///< rad; φ, half-angle of the ConCM cone (45°)
  double safety_threshold{0.05};     ///< m; β, a sample is unsafe when its ConCM is below this
  int cylinder_rings{3};             ///< rings of rays on the CylCM disc (besides the axis ray)
  double cylinder_ray_spacing{0.004};  ///< m; arc spacing of the rays on each CylCM ring: any rod
                                       ///< of this diameter crossing the cylinder meets a ray
  int cone_rings{3};                 ///< rings of rays in the ConCM cone (besides the axis ray)
  int cone_rays_per_ring{12};        ///< rays on the outermost ConCM ring
  double ray_offset{1e-4};           ///< m; ε, rays start at p + ε·n
};

/// The cost function C = (F + ζ·S) / X (SPEC §3.4).
struct CostParams {
  double match_radius{0.02};      ///< m; γ, object samples within this of a hand sample count for S
  double safety_weight{0.02};     ///< ζ, weight of the safety count S against the fit F
  double direction_weight{0.01};  ///< α, weight of directions in the (p, α·d) metric
  /// Which hand samples may match convex-hull samples: "any" (the paper's reading: every hand
  /// sample matches the nearest of O_dp) or "fixed_part" (only the fixed part's samples, the palm,
  /// may rest across a concavity; the fingers match the true surface only).
  std::string hull_matches{"any"};
  /// Where X tests the fixed part's cylinder: "pose" (the paper's: at the HPO) or "backoff" (also
  /// where refinement will move the hand: backed off along the approach by the deepest
  /// penetration of a hand sample into the object, estimated from the fit's own matches).
  std::string approach_check{"pose"};
  /// Where the candidate is taken to be: "pose" (the paper's: where the GA put it) or "backoff"
  /// (where refinement step (c) will put it: moved back along the approach by the estimated
  /// depth of the hand in the object, and F, S and X evaluated there; the GA keeps the moved pose).
  std::string fit_at{"pose"};
  /// Which object samples S counts: "nearest" (each hand sample's nearest object sample, when it
  /// is within γ) or "radius" (the paper's sentence read literally: every object sample within γ
  /// of any hand sample of the set, each counted once).
  std::string safety_set{"nearest"};
  /// Which hand samples F averages over: "min" (SPEC §3.3: the fingertip (distal) samples' mean
  /// and all samples' mean, the smaller) or "all" (all samples only: no fingertip-only fit, so a
  /// pose whose fingertips touch while the palm hangs in the air or sits in the object costs as
  /// much as its whole hand's misfit).
  std::string fit_set{"min"};
  /// Weight in C of how deep the hand reaches into the object: the deepest of samples over the
  /// whole collision surface of every link (not only the grasping side that F uses) below the
  /// object's true surface, beyond `penetration_tolerance`, in m. 0 (the paper's): not counted,
  /// and the whole-surface samples are not made.
  double penetration_weight{0};
  double penetration_tolerance{0.001};  ///< m; depth counted by penetration_weight only beyond this
};

/// The genetic algorithm (SPEC §3.5).
struct GaParams {
  int population{160};                 ///< individuals per generation (= number of seeds)
  double parent_fraction{0.5};         ///< best fraction kept as parents each generation
  double mutation_probability{0.25};   ///< probability that each of the 7 HPO values is perturbed
  double quaternion_mutation{0.1};     ///< ± uniform perturbation of a quaternion component
  double position_mutation{0.03};      ///< m; ± uniform perturbation of a position component
  double convergence_tolerance{1e-4};  ///< relative change of the best cost counted as no change
  int convergence_generations{4};      ///< stop after this many generations without change
  int convergence_top{16};             ///< the rule watches the mean cost of this many best
                                       ///< individuals (16: those validated; 1: the best
                                       ///< individual, the paper's literal rule; README)
  int max_generations{200};            ///< generation cap (reported when hit)
  double validate_fraction{0.1};       ///< top fraction of the final population validated (16 of 160)
  double selection_separation{0};      ///< m; the validated candidates are at least this far apart
                                       ///< (pose distance max(|Δp|, 0.1 m × angle)), best first,
                                       ///< filled up by rank when too few are; 0: the top by cost
};

/// The random-sampling baseline (SPEC §3.6).
struct RandomSamplingParams {
  int seed_multiplier{63};       ///< seeds = multiplier × GA population (10,080 for 160)
  double validate_fraction{0.1};  ///< top fraction validated
  double selection_separation{0};  ///< m; as GaParams::selection_separation, for the seeds validated
};

/// Force closure (SPEC §4).
struct ForceClosureParams {
  double friction{0.75};          ///< μ, Coulomb friction coefficient
  int pyramid_edges{8};           ///< ρ, edges of the inscribed friction pyramid
  std::string solver{"ipopt"};    ///< LP backend: ipopt (the design's default) or glpk
  double interior_margin{1e-6};   ///< the LP's t must exceed this for "strictly inside"
  double rank_tolerance{1e-9};    ///< relative singular-value threshold of the rank-6 test
};

/// The grasping controller and validity test (SPEC §4).
struct ValidationParams {
  double penetration_tolerance{0.001};  ///< m; the deepest a refined hand may sit in the object (touching an obstacle at all is a collision)
  double finger_step{0.001};            ///< m; the most any point of a closing link moves in one controller step
  double approach_step{0.001};          ///< m; step when backing off / moving in during refinement
  double contact_merge_distance{0.002}; ///< m; contacts of one link closer than this are one contact
  /// Refinement step (b) for a finger that is in contact when its uncurling starts and never comes
  /// free of it on the way to its opening limits: "open" (it ends at the limits, where the opening
  /// took it) or "stay" (the paper's letter: it reached collision at once, so halfway between its
  /// start and that point is its start).
  std::string stuck_fingers{"open"};
};

/// The two earlier methods of the paper's Table III (SPEC §5).
struct BaselineParams {
  double table_ray_spacing{0.02};    ///< m; grid of approach rays on each face of the object's bounding box
  int table_rolls{8};                ///< rolls about each approach, steps of 2π / rolls (π/4)
  int table_standoffs{2};            ///< standoffs 0, step, 2·step, ... backed off from first contact
  double table_standoff_step{0.025}; ///< m
  int table_replay{16};              ///< best-scoring table grasps replayed in the scene
  int table_size{600};               ///< the table keeps a seeded uniform subsample of this many of the
                                     ///< force-closure grasps found (the paper's "roughly 600"); 0: all
  int primitive_side_angles{16};     ///< approaches around a cylinder's / cone's / capsule's axis
  int primitive_heights{5};          ///< heights along a cylinder's / capsule's side
  int primitive_cap_rolls{8};        ///< rolls of an approach onto a cap, a cone's base, a capsule's end
  int primitive_standoffs{2};        ///< standoffs 0, step, ...
  double primitive_standoff_step{0.025};  ///< m
  int primitive_grasps{300};         ///< rule grasps per object (the paper's "roughly 300"): the counts come
                                     ///< from one target spacing and a seeded subsample; 0: the fixed counts above
};

/// The two-handed extension (paper §VI): which pairs of CylCM samples seed a hand pair.
struct TwoHandedParams {
  double pair_normal_angle{0.5235987756};  ///< rad; the two normals oppose to within this (30°)
  double pair_width_tolerance{0.10};       ///< m; a pair's distance lies in [width − this, width] of the preshape
};

/// Everything in force for one run.
struct Params {
  SamplingParams sampling;
  ClearanceParams clearance;
  CostParams cost;
  GaParams ga;
  RandomSamplingParams random;
  ForceClosureParams force_closure;
  ValidationParams validation;
  BaselineParams baselines;
  TwoHandedParams two_handed;
};

/// One field of Params as the YAML reader and writer see it.
struct ParamField {
  std::string section;  ///< "clearance"
  std::string key;      ///< "cone_half_angle"
  std::variant<double*, int*, uint64_t*, std::string*> value;
  Range range;                       ///< allowed numbers (double and int fields)
  std::vector<std::string> choices;  ///< allowed strings (string fields)
  std::string doc;                   ///< one line with the unit and the paper's symbol
};

/// Calls `visit` for every field of `params`, in file order.
void ForEachParam(Params& params, const std::function<void(const ParamField&)>& visit);

/// Overrides fields of *params from a mapping of sections ({clearance: {cone_half_angle: 0.7}}).
/// Unknown sections or keys, wrong types and out-of-range values are recorded in the map's
/// diagnostics; valid fields are applied.
void ReadParams(YamlMap& map, Params* params);

/// Loads a params file over *params; problems go to `diagnostics`.
void LoadParamsFile(const std::filesystem::path& path, Params* params, Diagnostics& diagnostics);

/// The parameters as YAML text (the resolved configuration saved with every result).
std::string ParamsToYaml(const Params& params);

/// The parameters as flat (section.key, value) pairs, values as text that reads back exactly.
std::vector<std::pair<std::string, std::string>> FlattenParams(const Params& params);

}  // namespace graspsynth
