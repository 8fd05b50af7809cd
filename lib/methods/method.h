// One interface for every way of proposing grasps (STYLE: expected outcomes are data). A method
// reads the const scene and its models and returns a Proposal: the ranked grasps to validate,
// where each starts and which preshape it closes from, how many it owes (missing ones count as
// no_candidate), whether validation refines them (SPEC §4: the planner's do, the baselines' do
// not), and its own counters. `lib/run` then validates any Proposal the same way.
//
// The methods: ga (the paper's planner, §IV), random (random sampling, §VII-B), table (grasp
// tables, §VII-D), primitives (shape primitives, §VII-D) and seed (Fig. 9: seeds of Eq. 1 each
// snapped and validated unranked), and two_handed (§VI: the paper's planner for a pair of hands:
// its hand is the virtual gripper, both hands as fingers on virtual prismatic joints; its poses
// the virtual wrist's; its q0 every joint of both hands; seeds from pairs of CylCM points).
// Adding one: a .cc in this folder with a class derived from GraspMethod, listed in
// sources.cmake, and its line in registry.cc (docs/architecture.md).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "methods/scene_models.h"

namespace graspsynth {

/// What a run asks of a method.
struct RunOptions {
  std::string method{"ga"};  ///< a registered method's name
  uint64_t seed{1};          ///< the run's seed; every random draw of the run derives from it
  int threads{1};            ///< for the clearance maps and validation; results do not depend on it
  int validate{-1};          ///< how many candidates to validate; -1: the method's share (SPEC §3), 0: none
  std::filesystem::path table_cache;  ///< where grasp tables are kept (empty: DefaultTableCache(), grasp_table.h)
  Progress progress;  ///< told how far the long steps (building a grasp table, validation) have got; may be empty
};

/// A grasp a method hands to validation.
struct ProposedGrasp {
  Candidate candidate;    ///< the pose as the method ranked it, with its cost (baselines: NaN terms)
  Hpo start;              ///< where validation starts: after snap (GA, random), as placed (baselines)
  std::string preshape;   ///< the preshape it closes from
  Eigen::VectorXd q0;     ///< that preshape's configuration (every URDF dof)
  std::string rule;       ///< baselines: the rule or table entry that made it
  std::optional<double> score;  ///< grasp tables: the CylCM score it was ranked by
};

/// A method's own counters, for the report and the grasp file.
struct MethodStats {
  int seeds{0};                  ///< poses drawn or placed
  int generations{0};
  bool hit_generation_cap{false};
  long long evaluations{0};      ///< cost evaluations
  long long repeats{0};          ///< GA children identical to an individual evaluated before (not evaluated again)
  double best_cost{0}, median_cost{0};  ///< of the finite costs ranked (NaN for baselines, inf if none)
  std::string summary;           ///< one line for the run's report (what a baseline built or placed)
  double search_s{0};            ///< seeds and search (or building and placing, for a baseline)
  double snap_s{0};
};

/// What a method proposes.
struct Proposal {
  std::vector<ProposedGrasp> grasps;  ///< ranked best first, at most to_validate
  int to_validate{0};                 ///< the run's denominator: missing grasps are no_candidate
  bool refine{true};                  ///< validation refines the start pose (SPEC §4, Fig. 5)
  MethodStats stats;
};

/// A way of proposing grasps.
class GraspMethod {
 public:
  virtual ~GraspMethod() = default;
  /// The name on the command line, in raw rows and grasp files.
  virtual std::string name() const = 0;
  /// One line for `run --help` (which lists every registered method).
  virtual std::string description() const = 0;
  /// Whether the method plans for a two-handed pair (Hand::is_pair) rather than for one hand.
  virtual bool two_handed() const { return false; }
  /// Why the method cannot run on this scene (a hand of the other kind, or what UnsupportedScene
  /// says, e.g. no primitive decomposition); empty when it can.
  std::string Unsupported(const Scene& scene) const;
  /// The proposal for one run. `rng` is the run's generator, seeded from options.seed.
  virtual Proposal Propose(const Scene& scene, const SceneModels& models, const RunOptions& options, Rng& rng) const = 0;

 protected:
  /// What else keeps the method off a scene of the right hand kind; empty when nothing does.
  virtual std::string UnsupportedScene(const Scene& scene) const;
};

/// The registered method of that name, or nullptr.
const GraspMethod* FindMethod(const std::string& name);
/// Every registered method's name, in registration order.
std::vector<std::string> MethodNames();
/// The method `run` uses when none is named: two_handed for a pair, else ga.
std::string DefaultMethod(const Hand& hand);
/// The names joined for messages: "ga, random, table, primitives, seed".
std::string MethodList();
/// Every method as "  name  description" lines, for --help.
std::string MethodHelp();

}  // namespace graspsynth
