// The graspsynth command line: one function per subcommand, each returning the exit status
// (0 ok, 1 the job failed, 2 bad usage or bad input). POSIX getopt_long, no CLI library.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace graspsynth::cli {

/// Runs `graspsynth ARGS...` (args[0] is the subcommand) writing to out/err.
int Main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

int Check(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int SceneCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int RunCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int BenchCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int TablesCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int VerifyCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int ExportCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// A non-negative decimal integer, the whole string; false otherwise.
bool ParseUnsigned(const std::string& text, uint64_t* value);

/// The folder holding hands/, scenes/, configs/ and viewer/: $GRASPSYNTH_DATA if set; else, for an
/// installed binary (PREFIX/bin), PREFIX/share/graspsynth; else the source tree it was built from.
std::filesystem::path DataDir();

/// One long option: `--name` (with a value when has_value).
struct OptionSpec {
  std::string name;
  bool has_value{false};
};

/// What getopt_long found.
struct ParsedOptions {
  std::map<std::string, std::string> values;  ///< option name → value ("" for flags); last wins
  std::vector<std::string> positional;
  std::string error;  ///< non-empty on an unknown option or a missing value
  bool Has(const std::string& name) const { return values.count(name) > 0; }
};

/// getopt_long over args[1..] (args[0] is the subcommand); -h is --help, -v is --verbose.
ParsedOptions ParseOptions(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs);

}  // namespace graspsynth::cli
