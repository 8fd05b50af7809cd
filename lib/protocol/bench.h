// The benchmark protocol (SPEC §7; `graspsynth bench`) and its tables (`graspsynth tables`).
//
// A bench runs a Protocol (lib/io's protocol file, configs/protocol.yaml by default) as a list of
// scene units, each with its jobs (method, run): Table I's scene per object (GA × 63 against
// random sampling × 1), Table II/III's scenes 1–3 and the generated 4X scenes (GA × runs, grasp
// tables and primitives once), and Fig. 9's seeds validated without the GA (method `seed`). A
// unit's models are built once and shared by its jobs; every job is one RunMethod. Units are
// sharded by index; every random draw is seeded from the bench seed, the unit and the job, so
// the rows do not depend on threads or sharding. Raw rows (lib/io) are appended and flushed as
// each job finishes; a resumed bench keeps complete jobs only and never duplicates one. Tables
// are computed from raw rows alone.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/protocol_file.h"
#include "io/raw_rows.h"
#include "params/params.h"

namespace graspsynth {

struct BenchOptions {
  Protocol protocol;                                 ///< what to run
  std::string protocol_file;                         ///< where it came from (for the context)
  uint64_t seed{1};                                  ///< the bench seed
  int threads{1};
  int shard{1}, shards{1};                           ///< this is shard `shard` of `shards` (1-based)
  bool resume{false};
  std::filesystem::path out;                         ///< the bench directory
  std::filesystem::path data_dir;                    ///< hands/, scenes/ (the source tree)
  std::filesystem::path table_cache;                 ///< grasp tables (empty: out/tables-cache)
  Params params;                                     ///< applied under each scene's own params
};

/// Single values a command line may change in a protocol (unset: the protocol's).
struct ProtocolOverrides {
  std::optional<int> scenes;       ///< table2.generated
  std::optional<int> runs;         ///< the GA's runs per scene of Tables II/III (and two_handed's per two-handed scene)
  std::optional<int> table1_runs;  ///< the GA's runs in Table I's scenes
  std::optional<int> random_runs;  ///< random sampling's runs in Table I's scenes
  std::optional<int> fig9_seeds;
  std::optional<std::vector<std::string>> hands, objects;
  std::optional<std::vector<std::string>> methods;  ///< keep only these methods' jobs
  bool no_handmade{false};         ///< leave scenes 1–3 out
};

/// The protocol with the overrides applied.
Protocol ApplyOverrides(Protocol protocol, const ProtocolOverrides& overrides);

/// The paper's protocol file in a data folder (configs/protocol.yaml).
std::filesystem::path DefaultProtocolFile(const std::filesystem::path& data_dir);

/// What built this binary, as `graspsynth --version` prints it and every bench.yaml records it:
/// "graspsynth 0.1.0", the git commit at build time, the build type, the dependencies' versions.
struct BuildIdentity {
  std::string tool, git, build_type, dependencies;
};
BuildIdentity ThisBuild();

/// What the bench reports as it goes.
struct BenchProgress {
  int units_done{0}, units_total{0};
  int jobs_done{0}, jobs_total{0};
  int jobs_resumed{0};  ///< of jobs_done, those found finished in the rows on --resume (not run now)
  std::string unit;     ///< the unit just finished
  /// Seconds of work left, estimated by kind of work: the mean time of the jobs of each kind
  /// (experiment and method) run so far times the jobs of that kind still to run, plus the mean
  /// time to prepare a scene (maps) times the scenes still to prepare. A kind not yet seen counts
  /// at the mean of all jobs so far. Negative until a job has run.
  double eta_s{-1};
};

/// The jobs of one kind (experiment and method) in a bench: how many are left, how many have been
/// timed and their total seconds.
struct WorkKind {
  int left{0}, timed{0};
  double seconds{0};
};

/// Seconds of work left (BenchProgress::eta_s): per kind, the jobs left times the mean time of
/// that kind's timed jobs (of all timed jobs for a kind not yet timed), plus the scenes left to
/// prepare times the mean preparation time. Negative when no job has been timed.
double WorkLeftSeconds(const std::map<std::string, WorkKind>& kinds, int units_left, int units_prepared, double prepare_s);

/// Runs this shard of the bench; writes out/raw-K-of-N.csv and out/bench.yaml (the context).
/// Throws std::runtime_error on bad input (unknown hand, existing rows without resume).
void RunBench(const BenchOptions& options, const std::function<void(const BenchProgress&)>& progress);

/// Every table of SPEC §7 but two_handed.csv from the raw rows of the given bench directories
/// (shards), as (file name, contents); the context header comes from the first bench.yaml.
std::vector<std::pair<std::string, std::string>> MakeTables(const std::vector<std::filesystem::path>& dirs);

}  // namespace graspsynth
