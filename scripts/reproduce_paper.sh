#!/usr/bin/env bash
# The paper's whole protocol (SPEC section 7) for the Barrett hand, then its tables and plots into
# results/full/. It runs one shard per core on this machine (each single-threaded: the GA does not gain
# from a second thread, whole runs do), with the GLPK backend (configs/glpk.yaml), and is
# resumable: run it again after an interruption and finished runs are kept.
#   scripts/reproduce_paper.sh [extra graspsynth bench options...]
# Environment: SHARDS (default nproc), OUT (default results/full/bench), BUILD (default build),
# SPLIT (default final: the protocol's split whose scenes no choice saw, configs/protocol.yaml),
# PROTOCOL (default configs/protocol.yaml; another hand's protocol file runs the same way) and
# RESULTS (where the tables go, default results/full), e.g. for a protocol of your own:
#   PROTOCOL=my-protocol.yaml OUT=results/mine/bench RESULTS=results/mine scripts/reproduce_paper.sh
# The committed raw rows are xz-compressed (their CSV is ~260 MB): `xz -dk results/full/bench/*/*.xz`
# before resuming or re-tabulating them.
# The full protocol (configs/protocol.yaml) takes hours on 2 cores; scripts/slurm_bench.sh and
# scripts/parallel_bench.sh spread the same shards over machines, merged by `graspsynth tables`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
build=${BUILD:-"$root/build"}
out=${OUT:-"$root/results/full/bench"}
shards=${SHARDS:-$(nproc)}
split=${SPLIT:-final}
protocol=${PROTOCOL:-"$root/configs/protocol.yaml"}
results=${RESULTS:-"$root/results/full"}
# The extra options go to every shard's bench: let the bench reject a bad one first, with the
# shards' own options; with the build there is, before building (no work for a typo), and again
# with the new build.
check_options() {
  bench_options_ok "$build/apps/graspsynth" --protocol "$protocol" --split "$split" --threads 1 --shard "1/$shards" \
    --params "$root/configs/glpk.yaml" "$@"
}
if [ $# -gt 0 ] && [ -x "$build/apps/graspsynth" ]; then check_options "$@"; fi
"$root/scripts/build.sh" "$build" >/dev/null
if [ $# -gt 0 ]; then check_options "$@"; fi
start=$(date +%s)
pids=()
for k in $(seq 1 "$shards"); do
  dir="$out/$k-of-$shards"
  resume=()
  [ -f "$dir/raw-$k-of-$shards.csv" ] && resume=(--resume)
  "$build/apps/graspsynth" bench --protocol "$protocol" --split "$split" --threads 1 --shard "$k/$shards" \
    --params "$root/configs/glpk.yaml" --table-cache "$out/tables-cache" --out "$dir" "${resume[@]}" "$@" \
    2> >(sed "s/^/[shard $k] /" >&2) &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
[ "$status" = 0 ] || { echo "reproduce_paper: a shard failed; rerun to resume it" >&2; exit 1; }
dirs=()
for k in $(seq 1 "$shards"); do dirs+=("$out/$k-of-$shards"); done
"$build/apps/graspsynth" tables "${dirs[@]}" --out "$results"
echo "reproduce_paper: wall time $(( $(date +%s) - start )) s, $shards shards on $(nproc) cores"
"$root/scripts/plots.sh" "$results" || echo "reproduce_paper: plots skipped (see scripts/plots.sh)"
