// Shared by the fuzz targets: the input as a file in a private scratch folder (the loaders read
// paths, and resolve relative paths against the file's folder), and the source tree, whose hands
// and objects a fuzzed scene or preshape set may name.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace graspsynth::fuzz {

/// The scratch folder of this process, in the temporary folder: scenes/objects and hands inside
/// it are links to the source tree's, so that relative references of a fuzzed file resolve.
inline const std::filesystem::path& Scratch() {
  // Removed when the process exits (libFuzzer and the replay driver both exit normally).
  struct Folder {
    std::filesystem::path path;
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder{[] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / ("graspsynth-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d / "scenes");
    const char* source = std::getenv("GRASPSYNTH_SOURCE_DIR");
    const std::filesystem::path src = source ? source : GRASPSYNTH_SOURCE_DIR;
    std::error_code ec;
    std::filesystem::create_directory_symlink(src / "scenes/objects", d / "scenes/objects", ec);
    std::filesystem::create_directory_symlink(src / "hands", d / "hands", ec);
    return d;
  }()};
  return folder.path;
}

/// Writes the input to Scratch()/name and returns its path.
inline std::filesystem::path WriteInput(const std::string& name, const uint8_t* data, size_t size) {
  const std::filesystem::path path = Scratch() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace graspsynth::fuzz
