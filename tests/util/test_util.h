// Helpers shared by the tests: a fresh temporary folder, writing files, the source tree.
#pragma once

#include <atomic>
#include <filesystem>
#include <random>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/pose.h"

namespace graspsynth::testing {

/// The source tree (hands/, scenes/, configs/).
inline std::filesystem::path SourceDir() { return GRASPSYNTH_SOURCE_DIR; }

/// A new empty folder under the system's temporary folder, unique per call.
inline std::filesystem::path FreshTempDir(const std::string& name) {
  static std::atomic<int> counter{0};
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("graspsynth_" + name + "_" + std::to_string(::getpid()) + "_" +
                                     std::to_string(counter++) + "_" + std::to_string(std::random_device{}()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The seed of property tests: fixed, overridable by GRASPSYNTH_TEST_SEED for soak runs.
inline uint64_t TestSeed(uint64_t fallback) {
  const char* env = std::getenv("GRASPSYNTH_TEST_SEED");
  return env && *env ? std::stoull(env) : fallback;
}

}  // namespace graspsynth::testing
