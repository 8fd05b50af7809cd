// The bench context (DIR/bench.yaml): what produced the raw rows beside it — the tool and the
// commit it was built from, the build type, the dependencies' versions, the bench seed and its
// split, the protocol as run (after command-line overrides) and every parameter in force.
// `tables` copies it into each table's '#' header; `--resume` continues only the same bench.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/protocol_file.h"

namespace graspsynth {

struct BenchContext {
  std::string tool, git, build_type, dependencies;
  uint64_t seed{1};
  std::string split;  ///< the protocol split of `seed` ("none" when it is no split's seed)
  Protocol protocol;  ///< as run
  std::vector<std::pair<std::string, std::string>> params;  ///< flattened, in force under each scene's own
};

/// The context's YAML text.
std::string WriteBenchContext(const BenchContext& context);

/// Reads a context: this version, or the first one (before the protocol was data: its keys
/// scenes, runs, table1_runs, fig9_seeds, methods and handmade_scenes become the paper's protocol
/// with those values, split ""). nullopt with located errors when it is neither.
std::optional<BenchContext> ReadBenchContext(const std::filesystem::path& path, const std::vector<std::string>& known_methods,
                                             Diagnostics& diagnostics);

}  // namespace graspsynth
