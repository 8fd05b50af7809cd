// The benchmark protocol of SPEC §7 (`graspsynth bench`) and its tables (`graspsynth tables`).
//
// A bench is a list of scene units, each with its jobs (method, run): Table I's fixed scene per
// object (GA × 63 against random sampling × 1), Table II/III's scenes 1–3 and the generated 4X
// scenes (GA × runs, grasp tables and primitives once), and Fig. 9's seeds validated without GA.
// A unit's clearance maps are computed once and shared by its jobs. Units are sharded by index;
// every random draw is seeded from the bench seed, the unit and the job, so the rows do not depend
// on threads or sharding. Raw rows (one per validated grasp) are appended and flushed as each job
// finishes; a job's rows all carry its row count, so a resumed bench keeps complete jobs only and
// never duplicates one. Tables are computed from raw rows alone.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "params/params.h"

namespace graspsynth {

struct BenchOptions {
  int scenes{100};                                   ///< generated scenes per object (Table II/III)
  int runs{30};                                      ///< GA runs per scene
  std::vector<std::string> hands{"barrett"};         ///< hand names: hands/<name>/<name>.yaml
  std::vector<std::string> objects{"A", "B", "C", "D"};
  std::vector<std::string> methods{"ga", "random", "table", "primitives"};
  uint64_t seed{1};
  int threads{1};
  int shard{1}, shards{1};                           ///< this is shard `shard` of `shards` (1-based)
  bool resume{false};
  std::filesystem::path out;                         ///< the bench directory
  std::filesystem::path data_dir;                    ///< hands/, scenes/ (the source tree)
  std::filesystem::path table_cache;                 ///< grasp tables (empty: out/tables-cache)
  int table1_runs{63};                               ///< GA runs in Table I's scene
  int fig9_seeds{20000};                             ///< seeds validated without GA per object (0: none)
  bool handmade{true};                               ///< include scenes 1–3
  Params params;                                     ///< applied under each scene's own params
};

/// One validated grasp (or a failed job) of a bench.
struct RawRow {
  std::string hand, experiment, scene, object, method;  ///< experiment: table1, table2, fig9
  uint64_t scene_seed{0};  ///< generated scenes: the scene's seed; 0 for files
  int run{0};
  int rows_in_run{0};      ///< every row of a job carries the job's row count
  int rank{0};
  double cost{0};          ///< planner cost (inf for X = 0, nan for baselines)
  bool valid{false};
  std::string reason;      ///< SPEC §8's, or "error"
  double epsilon{0};
  int contacts{0}, contacts_unsafe{0};  ///< contacts on samples with point safety cost 1 (valid grasps)
  double cylcm_s{0}, concm_s{0}, cost_s{0}, validation_s{0};  ///< timing columns
  std::string error;       ///< what a failed job threw
};

/// The CSV header and one row, and the parser (throws std::runtime_error with file:line).
std::string RawHeader();
std::string FormatRawRow(const RawRow& row);
std::vector<RawRow> ReadRawRows(const std::filesystem::path& file);

/// What the bench reports as it goes.
struct BenchProgress {
  int units_done{0}, units_total{0};
  int jobs_done{0}, jobs_total{0};
  int jobs_resumed{0};  ///< of jobs_done, those found finished in the rows on --resume (not run now)
  std::string unit;     ///< the unit just finished
};

/// Runs this shard of the bench; writes out/raw-K-of-N.csv and out/bench.yaml (the context).
/// Throws std::runtime_error on bad input (unknown hand, existing rows without resume).
void RunBench(const BenchOptions& options, const std::function<void(const BenchProgress&)>& progress);

/// Every table of SPEC §7 but two_handed.csv from the raw rows of the given bench directories
/// (shards), as (file name, contents); the context header comes from the first bench.yaml.
std::vector<std::pair<std::string, std::string>> MakeTables(const std::vector<std::filesystem::path>& dirs);

}  // namespace graspsynth
