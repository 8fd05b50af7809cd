#!/usr/bin/env bash
# The planner benchmark (Google Benchmark), medians of 5 repetitions, one thread.
# Usage: scripts/bench.sh [--baseline REV] [--filter REGEX] [OUT.json]   (default: results/planner_bench.json)
#   --baseline REV  also builds revision REV (a git worktree in build-bench-base/, with this tree's
#                   benchmarks/ in it) and runs the two alternately, one repetition each, in this
#                   one run; OUT.json then holds both ("baseline" beside Google Benchmark's own
#                   keys) and scripts/bench_table.py prints them side by side with the ratios.
#   --filter REGEX  only the benchmarks whose names match (Google Benchmark's --benchmark_filter)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
baseline="" filter="."
while [ $# -gt 0 ]; do
  case "$1" in
    --baseline) [ $# -ge 2 ] || usage_error "--baseline needs a revision"; baseline=$2; shift 2 ;;
    --filter) [ $# -ge 2 ] || usage_error "--filter needs a regular expression"; filter=$2; shift 2 ;;
    -*) usage_error "unknown option '$1'" ;;
    *) break ;;
  esac
done
out=${1:-"$root/results/planner_bench.json"}
"$root/scripts/setup.sh"
configure() {  # SOURCE BUILD
  if [ ! -f "$2/CMakeCache.txt" ]; then
    cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release -DGRASPSYNTH_BUILD_TESTS=OFF -DGRASPSYNTH_BUILD_BENCHMARKS=ON >/dev/null
  fi
  cmake --build "$2" -j"$(nproc)" --target graspsynth_microbench
}
configure "$root" "$root/build-bench"
current="$root/build-bench/benchmarks/graspsynth_microbench"
if [ -z "$baseline" ]; then
  "$current" --benchmark_filter="$filter" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_out="$out" --benchmark_out_format=json
  exit 0
fi
base="$root/build-bench-base"
rev=$(git -C "$root" rev-parse --verify "$baseline^{commit}")
if [ ! -d "$base/src" ] || [ "$(git -C "$base/src" rev-parse HEAD)" != "$rev" ]; then
  rm -rf "$base"
  git -C "$root" worktree prune
  git -C "$root" worktree add --detach "$base/src" "$rev" >/dev/null
fi
rm -rf "$base/src/benchmarks" && cp -r "$root/benchmarks" "$base/src/benchmarks"
configure "$base/src" "$base/build"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for rep in 1 2 3 4 5; do
  "$base/build/benchmarks/graspsynth_microbench" --benchmark_filter="$filter" --benchmark_out="$work/base-$rep.json" \
    --benchmark_out_format=json >/dev/null
  "$current" --benchmark_filter="$filter" --benchmark_out="$work/current-$rep.json" --benchmark_out_format=json >/dev/null
done
python3 - "$work" "$out" "$rev" "$(git -C "$root" rev-parse HEAD)" <<'EOF'
import json, statistics, sys
work, out, rev, head = sys.argv[1:]
def medians(kind):
    runs = [json.load(open(f"{work}/{kind}-{r}.json")) for r in range(1, 6)]
    result = dict(runs[0])
    benches = []
    for b in runs[0]["benchmarks"]:
        same = [next(x for x in run["benchmarks"] if x["name"] == b["name"]) for run in runs]
        m = dict(b)
        m["aggregate_name"] = "median"
        m["run_name"] = b["run_name"]
        m["repetitions"] = len(same)
        for key, value in b.items():
            if isinstance(value, (int, float)) and not isinstance(value, bool) and key not in ("iterations", "repetitions", "repetition_index", "threads", "family_index", "per_family_instance_index"):
                m[key] = statistics.median(x[key] for x in same)
        benches.append(m)
    result["benchmarks"] = benches
    return result
current, base = medians("current"), medians("base")
current["context"]["graspsynth_revision"] = head + " (working tree at the time)"
current["baseline"] = {"revision": rev, "context": base["context"], "benchmarks": base["benchmarks"]}
current["context"]["method"] = "scripts/bench.sh --baseline: the two builds run alternately, one repetition each, 5 times; medians"
json.dump(current, open(out, "w"), indent=1)
EOF
echo "wrote $out"
