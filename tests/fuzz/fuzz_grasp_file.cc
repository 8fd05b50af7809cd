// Fuzz target: the grasp-file reader that export and verify use (JSON).
#include <stdexcept>
#include <string>

#include "io/grasp_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    graspsynth::ReadGraspJson(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const std::runtime_error&) {
    // The reader's way to report a bad file; anything else (another exception, a crash) is a bug.
  }
  return 0;
}
