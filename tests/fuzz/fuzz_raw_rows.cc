// Fuzz target: the raw-row reader of tables and --resume (both ways of treating a cut-off last
// line), and the bench context beside the rows.
#include <stdexcept>

#include "core/diagnostics.h"
#include "fuzz_input.h"
#include "io/bench_context.h"
#include "io/raw_rows.h"
#include "methods/method.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::filesystem::path path = graspsynth::fuzz::WriteInput(data[0] % 2 ? "raw-1-of-1.csv" : "bench.yaml", data + 1, size - 1);
  if (data[0] % 2) {
    for (graspsynth::CutTail tail : {graspsynth::CutTail::kDrop, graspsynth::CutTail::kReport}) {
      try {
        int version = 0;
        std::set<std::string> seen;
        graspsynth::CompleteJobs(graspsynth::ReadRawRows(path, &version, tail), &seen);
      } catch (const std::runtime_error&) {
        // a reported bad file
      }
    }
  } else {
    static const std::vector<std::string> methods = graspsynth::MethodNames();
    graspsynth::Diagnostics diagnostics;
    graspsynth::ReadBenchContext(path, methods, diagnostics);
  }
  return 0;
}
