// Fuzz target: the other YAML loaders. The first byte picks what the rest is: a params file, a
// preshape set for the bundled Barrett hand, or a benchmark protocol.
#include "core/diagnostics.h"
#include "fuzz_input.h"
#include "hand/hand.h"
#include "io/protocol_file.h"
#include "methods/method.h"
#include "params/params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const std::optional<graspsynth::Hand> barrett = [] {
    graspsynth::Diagnostics diagnostics;
    return graspsynth::Hand::Load(graspsynth::fuzz::Scratch() / "hands/barrett/barrett.yaml", diagnostics);
  }();
  static const std::vector<std::string> methods = graspsynth::MethodNames();
  const std::filesystem::path path = graspsynth::fuzz::WriteInput("fuzz-config.yaml", data + 1, size - 1);
  graspsynth::Diagnostics diagnostics;
  switch (data[0] % 3) {
    case 0: {
      graspsynth::Params params;
      graspsynth::LoadParamsFile(path, &params, diagnostics);
      break;
    }
    case 1:
      if (barrett) graspsynth::LoadPreshapes(path, *barrett, diagnostics);
      break;
    default:
      graspsynth::LoadProtocol(path, methods, diagnostics);
  }
  return 0;
}
