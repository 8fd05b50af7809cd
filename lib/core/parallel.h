// Fixed striding over worker threads: worker w of n handles items w, w + n, w + 2n, ..., so every
// item is computed the same way whatever the thread count (results do not depend on it).
#pragma once

#include <algorithm>
#include <functional>
#include <thread>
#include <vector>

namespace graspsynth {

/// Runs work(w) for w in [0, workers) on that many threads (inline for one), and waits.
inline void RunWorkers(int workers, const std::function<void(int worker)>& work) {
  workers = std::max(1, workers);
  if (workers == 1) {
    work(0);
    return;
  }
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(work, w);
  for (std::thread& t : pool) t.join();
}

}  // namespace graspsynth
