// Fuzz target: the scene loader (YAML, its mesh and decomposition references, the hand it names).
#include "core/diagnostics.h"
#include "fuzz_input.h"
#include "params/params.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path path = graspsynth::fuzz::WriteInput("scenes/fuzz.yaml", data, size);
  graspsynth::Diagnostics diagnostics;
  graspsynth::LoadScene(path, graspsynth::Params(), diagnostics);
  return 0;
}
