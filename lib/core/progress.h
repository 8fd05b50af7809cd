// How far a long step has got, for a progress line. A Progress is called from any worker thread
// (it must be thread-safe) and never changes what the step computes.
#pragma once

#include <functional>

namespace graspsynth {

/// (step, done, total): `done` of `total` units of the named step are finished.
using Progress = std::function<void(const char* step, long done, long total)>;

}  // namespace graspsynth
