// File helpers: results are written whole or not at all.
#pragma once

#include <filesystem>
#include <string>

namespace graspsynth {

/// Writes `contents` to a temporary file beside `path` and renames it over `path`, so that a
/// reader never sees a half-written file. Throws std::runtime_error on failure.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& contents);

/// The whole file as a string; throws std::runtime_error when it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace graspsynth
