// The protocol file (configs/protocol.yaml): a benchmark protocol as data — the hands, the
// objects, the experiments with their scenes and how many runs of each method, and the dev/test
// split. `graspsynth bench` runs one; the bench context embeds the one it ran.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/diagnostics.h"

namespace graspsynth {

/// A hand-made scene of Tables II and III.
struct ProtocolScene {
  std::string id;      ///< the scene column of the tables ("1")
  std::string file;    ///< relative to the data folder
  std::string object;  ///< the object letter its rows carry
};

/// A named split of the scenes (SPEC §10).
struct ProtocolSplit {
  std::string name;
  uint64_t seed{1};         ///< the bench seed that makes this split's scenes and runs
  int tune_scenes{0};       ///< generated scenes 0 .. tune_scenes - 1 may be tuned on (dev); 0: none
  std::string table1_scene; ///< a file pattern with {object}, or "generated"
};

/// A method and how many runs of it.
using MethodRuns = std::vector<std::pair<std::string, int>>;

/// The two-handed experiment (paper §VI-F): a pair sidecar's hand, its scenes and runs.
struct TwoHandedExperiment {
  std::string hand;                   ///< the pair's name, as its scenes' sidecar gives it
  MethodRuns methods;                 ///< per scene
  std::vector<ProtocolScene> scenes;  ///< id and file (object: the scene id)
};

/// A whole protocol.
struct Protocol {
  std::vector<std::string> hands;
  std::vector<std::string> objects;
  MethodRuns table1_methods;             ///< Table I, per object
  std::vector<ProtocolScene> handmade;   ///< Tables II–III, scenes 1–3
  int generated{0};                      ///< Tables II–III, generated scenes per object
  MethodRuns table2_methods;             ///< per scene of Tables II–III
  int fig9_seeds{0};                     ///< per object, in Table I's scene (0: no Fig. 9)
  int fig8_grasps{0};                    ///< at most this many valid random-sampling grasps for Fig. 8
  std::vector<ProtocolSplit> splits;
  /// The two-handed experiment, when the protocol has one (optional key `two_handed`).
  std::optional<TwoHandedExperiment> two_handed;
  /// The frozen preshape of each hand and object (hand -> object letter -> preshape name), used
  /// in every scene of that object, the hand-made ones included; absent: each scene's own.
  std::map<std::string, std::map<std::string, std::string>> preshapes;
  /// A parameter file (relative to the data folder) the protocol runs with, under the bench's
  /// --params; empty: the built-in parameters (configs/paper.yaml).
  std::string params;

  /// The split whose seed is `seed`, or nullptr.
  const ProtocolSplit* SplitOfSeed(uint64_t seed) const;
  const ProtocolSplit* FindSplit(const std::string& name) const;
  /// The frozen preshape of `hand` for `object`, or "" when the protocol leaves it to the scene.
  std::string PreshapeFor(const std::string& hand, const std::string& object) const;
};

/// Reads a protocol file strictly (every key required, unknown keys and methods not in
/// `known_methods` reported with file:line); nullopt when anything is wrong.
std::optional<Protocol> LoadProtocol(const std::filesystem::path& path, const std::vector<std::string>& known_methods,
                                     Diagnostics& diagnostics);
/// The same from text, as if it were the file `path`.
std::optional<Protocol> ParseProtocol(const std::string& text, const std::filesystem::path& path,
                                      const std::vector<std::string>& known_methods, Diagnostics& diagnostics);

/// The protocol as YAML (the file's keys; ParseProtocol reads it back), each line prefixed by
/// `indent` spaces, for the bench context.
std::string ProtocolYaml(const Protocol& protocol, int indent = 0);

}  // namespace graspsynth
