#!/usr/bin/env bash
# The planner benchmark (Google Benchmark), medians of 5 repetitions, one thread.
# Usage: scripts/bench.sh [OUT.json]   (default: results/planner_bench.json)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$root/results/planner_bench.json"}
"$root/scripts/setup.sh"
build="$root/build-bench"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRASPSYNTH_BUILD_TESTS=OFF -DGRASPSYNTH_BUILD_BENCHMARKS=ON >/dev/null
fi
cmake --build "$build" -j"$(nproc)" --target graspsynth_microbench
"$build/benchmarks/graspsynth_microbench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out" --benchmark_out_format=json
