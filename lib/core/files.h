// File helpers: results are written whole or not at all.
#pragma once

#include <filesystem>
#include <string>

#include <stdexcept>

namespace graspsynth {

/// An output that could not be written (a full disk, a folder that went away): a failure of the
/// job (exit 1), not of its input (exit 2). What was written before stays as it was.
struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes `contents` to a temporary file beside `path` and renames it over `path`, so that a
/// reader never sees a half-written file. Throws WriteError on failure.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& contents);

/// Why `path` cannot be written ("" when it can, as far as can be told before writing): its
/// folder does not exist or is not writable, or `path` is a folder. Commands check --out with
/// it before any work.
std::string OutputFileProblem(const std::filesystem::path& path);

/// The whole file as a string; throws std::runtime_error when it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

/// The tool's cache folder (grasp tables, loaded meshes): $GRASPSYNTH_CACHE, else
/// $XDG_CACHE_HOME/graspsynth, else ~/.cache/graspsynth, else a folder in the temporary
/// directory. Not created here.
std::filesystem::path CacheDir();

}  // namespace graspsynth
