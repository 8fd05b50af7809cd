// The planner of the paper's §IV (SPEC §3): seeds from the cylindrical clearance map, the cost
// C = (F + ζ·S) / X, the genetic algorithm, the random-sampling baseline and snap.
//
// `CostModel` is the const per-scene model (object samples with their kd-tree and safety costs,
// the hand's contact samples, the fixed part's cylinder); evaluations take a per-thread
// ContactQuery for the X term. Every random draw comes from the Rng passed in.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "clearance/clearance.h"
#include "core/pose.h"
#include "geometry/sampling.h"
#include "hand/hand.h"
#include "params/params.h"
#include "world/world.h"

namespace graspsynth {

/// A hand position and orientation: the pose X_WH of the hand frame H in the world.
struct Hpo {
  Eigen::Vector3d p{0, 0, 0};
  Eigen::Quaterniond q{Eigen::Quaterniond::Identity()};
  Eigen::Isometry3d Pose() const { return MakePose(p, q); }
  static Hpo FromPose(const Eigen::Isometry3d& X_WH);
};

/// The cost and its parts.
struct CostTerms {
  double fit{0};          ///< F, mean 6-D nearest-neighbour distance of the better sample set (NaN when X = 0)
  double safety{0};       ///< S, unsafe matched object samples within γ, or with safety_set "radius" every
                          ///< unsafe object sample within γ of the set's hand samples (NaN when X = 0)
  double approach{1};     ///< X, 0 when the fixed part's cylinder meets an obstacle
  double cost{0};         ///< C = (F + ζ·S + w·P) / X (+inf when X = 0; w·P only with cost.penetration_weight)
  bool distal_set{false}; ///< F (and S) came from the fingertip samples, not all samples
  double depth{0};        ///< m; deepest hand sample below its matched object sample's surface
                          ///< (along that sample's normal): the back-off refinement is expected to need
  double penetration{0};  ///< m; P, the deepest whole-surface probe below the object's true surface
                          ///< beyond cost.penetration_tolerance (0 without probes)
  /// The evaluation stopped once C was known to be at least the cutoff it was given (Assess with
  /// a cutoff): `cost` is then that lower bound, F, S and depth are NaN.
  bool cut{false};
};

/// One evaluated pose.
struct Candidate {
  Hpo hpo;
  CostTerms terms;
};

/// The per-scene cost model (const, shared by threads).
class CostModel {
 public:
  /// `object_samples` with their safety costs `unsafe` (index-aligned), the hand samples in H,
  /// the fixed part's bounding cylinder. The first `surface_count` object samples are on the true
  /// surface, the rest on its convex hull (ObjectSamples::combined; the default: all on the
  /// surface); with `params.hull_matches == "fixed_part"` only fixed-part hand samples match hull
  /// samples.
  CostModel(DirectedPoints object_samples, std::vector<char> unsafe, HandSamples hand_samples,
            BoundingCylinder cylinder, const CostParams& params, size_t surface_count = SIZE_MAX);
  /// The same with the X term's cylinders placed in H (Hand::WristCylinders): a blocked approach
  /// is any of them meeting an obstacle (a two-handed pair's two wrists, paper §VI).
  CostModel(DirectedPoints object_samples, std::vector<char> unsafe, HandSamples hand_samples,
            std::vector<PlacedCylinder> cylinders, const CostParams& params, size_t surface_count = SIZE_MAX);
  ~CostModel();
  CostModel(const CostModel&) = delete;
  CostModel& operator=(const CostModel&) = delete;

  /// C and its parts at the pose; `query` (this thread's) tests the cylinder against obstacles.
  /// With a cutoff it may stop once C is known to be at least that (CostTerms::cut).
  CostTerms Evaluate(const Hpo& hpo, ContactQuery& query,
                     double cutoff = std::numeric_limits<double>::infinity()) const;
  /// The candidate a pose makes: with `fit_at == "pose"` the pose and its Evaluate; with
  /// "backoff" the pose moved back along -approach by the estimated depth of the hand in the
  /// object (CostTerms::depth), evaluated there, with X also along the way back.
  Candidate Assess(const Hpo& hpo, ContactQuery& query) const;
  /// The same, but it may stop as soon as C is known to be at least `cutoff` (the terms say `cut`,
  /// with the lower bound as cost); a candidate below the cutoff is exactly Assess's.
  Candidate Assess(const Hpo& hpo, ContactQuery& query, double cutoff) const;
  /// Probes over the hand's whole collision surface at the preshape, in H (SampleHandSurface with
  /// HandSide::kWhole): with cost.penetration_weight > 0, C counts the deepest of them below the
  /// object's true surface (CostTerms::penetration). Call before the model is shared.
  void SetPenetrationProbes(DirectedPoints probes);

  /// The fit part only (no X test), for tests and snap; with a cutoff, as Assess's.
  CostTerms Fit(const Hpo& hpo, double cutoff = std::numeric_limits<double>::infinity()) const;

  /// Nearest object sample (6-D metric) to a directed query point; its distance in *distance.
  int Nearest(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double* distance) const;
  /// The object sample hand sample `i` matches at a directed point (p, d): the nearest of all
  /// samples, or of the surface samples only when the hull is reserved for the fixed part.
  int Match(size_t i, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double* distance) const;

  /// (hand sample in world, its nearest object sample's position) for the chosen sample set.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> Matches(const Hpo& hpo, bool distal_set) const;
  /// The index (into the object samples) of each hand sample's nearest object sample, for the
  /// chosen sample set: for diagnostics, not the search.
  std::vector<int> MatchIndices(const Hpo& hpo, bool distal_set) const;

  const DirectedPoints& object_samples() const { return object_samples_; }
  const HandSamples& hand_samples() const { return hand_samples_; }
  const std::vector<PlacedCylinder>& cylinders() const { return cylinders_; }
  const CostParams& params() const { return params_; }

 private:
  struct Index;
  int distal_count_{0};  ///< hand samples flagged distal
  /// Where the next nearest-sample search of each tree starts (Index::Nearest).
  struct Warm {
    uint32_t all{std::numeric_limits<uint32_t>::max()}, surface{std::numeric_limits<uint32_t>::max()};
  };
  int Match(size_t i, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double* distance, Warm* warm) const;
  static CostTerms Blocked(double depth);
  /// Whether the cylinder stays clear of obstacles backed off from `hpo` by up to `distance`.
  bool PathClear(const Hpo& hpo, double distance, ContactQuery& query) const;
  DirectedPoints object_samples_;
  std::vector<char> unsafe_;
  HandSamples hand_samples_;
  std::vector<PlacedCylinder> cylinders_;
  double step_{0};  ///< PathClear's step: the least extent of a cylinder along H's z
  CostParams params_;
  std::unique_ptr<Index> index_;          ///< over every object sample
  std::unique_ptr<Index> surface_index_;  ///< over the surface samples, when hull matches are the fixed part's
  size_t surface_samples_{0};             ///< how many object samples are on the true surface (the first ones)
  std::unique_ptr<Index> unsafe_index_;   ///< over the unsafe object samples, when S counts all within γ
  DirectedPoints probes_;                 ///< SetPenetrationProbes's, in H
  std::unique_ptr<Index> probe_index_;    ///< over the surface samples by position only, with probes_
  /// P at a pose: the deepest probe below the true surface beyond the tolerance (probe_index_ set).
  double Penetration(const Eigen::Isometry3d& X_WH) const;
  /// F, S and the depth, without P; Fit is this plus AddPenetration.
  CostTerms FitTerms(const Hpo& hpo, double cutoff = std::numeric_limits<double>::infinity()) const;
  /// Adds P (and w·P to C) to terms of `hpo` that were not cut, when probes are set and weighted.
  void AddPenetration(const Hpo& hpo, CostTerms* terms) const;
  std::unique_ptr<CollisionShape> cylinder_shape_;
  // The string options, read once (every cost evaluation branches on them).
  bool fingertip_fit_{true};   ///< fit_set "min": the fingertips' mean may stand for F
  bool check_backoff_{false};  ///< approach_check "backoff"
  bool fit_at_backoff_{false};  ///< fit_at "backoff"
};

/// Seeds (paper Eq. 1): among samples whose CylCM exceeds `cylinder_length`, draw `count` with
/// probability proportional to CylCM (with replacement); HPO_p = p + h·l_max·n with h ~ U[0, 1];
/// H's +z along −n with a uniformly random roll. `chosen` receives the sample indices.
std::vector<Hpo> DrawSeeds(const DirectedPoints& samples, const std::vector<double>& cylcm, double cylinder_length,
                           double l_max, int count, Rng& rng, std::vector<int>* chosen = nullptr);

/// Seeds of a two-handed pair (paper §VI): every pair of samples whose CylCM both exceed
/// `cylinder_length`, whose normals oppose to within `normal_angle` (n_i · n_j ≤ −cos) and whose
/// distance d lies in [width − width_tolerance, width]; `count` pairs drawn (with replacement) in
/// proportion to the smaller CylCM of the two. Each seed puts H (the virtual wrist) at the pair's
/// midpoint with +x along the line toward the point given to the right hand (left and right
/// assigned at random), a uniformly random rotation about that line, so that the hands, `width`
/// apart, sit just off the two points. `pairs` receives how many pairs were eligible.
std::vector<Hpo> DrawPairSeeds(const DirectedPoints& samples, const std::vector<double>& cylcm, double cylinder_length,
                               double width, double normal_angle, double width_tolerance, int count, Rng& rng,
                               long long* pairs = nullptr);

/// Crossover (SPEC §3.5): child a takes a's orientation and b's position, child b the reverse.
std::pair<Hpo, Hpo> Crossover(const Hpo& a, const Hpo& b);
/// Mutation: each of the 7 values perturbed with probability p (uniform ±quaternion_mutation for
/// the quaternion's components, ±position_mutation for the position), then renormalised.
Hpo Mutate(const Hpo& hpo, const GaParams& params, Rng& rng);
/// The convergence rule: true when the best cost has changed by less than `tolerance` (relative)
/// over the last `generations` generations (history holds the best cost of every generation).
bool Converged(const std::vector<double>& best_history, double tolerance, int generations);

/// What a GA run returns.
struct GaResult {
  std::vector<Candidate> population;  ///< final population, ranked by cost
  int generations{0};
  bool hit_cap{false};
  long long evaluations{0};  ///< cost evaluations made (seeds, then children not seen before)
  long long repeats{0};      ///< children identical to an individual already evaluated (its cost reused)
  long long cut{0};          ///< evaluations stopped early: the child could not have become a parent
  std::vector<double> best_history;
};

/// The genetic algorithm from `seeds` (their count is the population).
GaResult RunGa(const CostModel& model, const std::vector<Hpo>& seeds, const GaParams& params, Rng& rng, ContactQuery& query);

/// Every seed evaluated and ranked by cost (the random-sampling baseline, SPEC §3.6).
std::vector<Candidate> RankSeeds(const CostModel& model, const std::vector<Hpo>& seeds, ContactQuery& query);

/// The rigid transform (R, t) minimising Σ |R·a_i + t − b_i|² (Arun et al. by SVD, with the
/// reflection case det = −1 corrected as in Umeyama/Eggert).
Eigen::Isometry3d RigidFit(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b);

/// Snap (SPEC §3.7): the candidate moved by the rigid fit of its matched hand samples (of the set
/// that gave F) onto their nearest object samples.
Hpo Snap(const CostModel& model, const Candidate& candidate);

}  // namespace graspsynth
