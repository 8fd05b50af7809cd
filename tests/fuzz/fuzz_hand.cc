// Fuzz target: the hand loaders. The first byte picks what the rest is: a sidecar (even; it may
// name the bundled hands/barrett/barrett.urdf and preshapes.yaml) or a URDF (odd), loaded as a
// kinematic model and as a hand without a sidecar.
#include "core/diagnostics.h"
#include "fuzz_input.h"
#include "hand/hand.h"
#include "hand/urdf_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  graspsynth::Diagnostics diagnostics;
  if (data[0] % 2 == 0) {
    const std::filesystem::path path = graspsynth::fuzz::WriteInput("fuzz-sidecar.yaml", data + 1, size - 1);
    graspsynth::Hand::Load(path, diagnostics);
  } else {
    const std::filesystem::path path = graspsynth::fuzz::WriteInput("fuzz.urdf", data + 1, size - 1);
    if (auto model = graspsynth::KinematicModel::Load(path, diagnostics)) graspsynth::Hand::LoadUrdfOnly(path, diagnostics);
  }
  return 0;
}
