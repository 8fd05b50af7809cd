#!/usr/bin/env bash
# The paper's whole protocol (SPEC section 7) for the Barrett hand, then its tables and plots into
# results/. Resumable: run it again after an interruption and finished runs are kept.
#   scripts/reproduce_paper.sh [extra graspsynth bench options...]
# Full size (--scenes 100 --runs 30) takes hours on 2 cores; shards spread it over machines
# (scripts/slurm_bench.sh, scripts/parallel_bench.sh), merged by `graspsynth tables`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh" >/dev/null
out="$root/results/bench-full"
resume=()
[ -f "$out/raw-1-of-1.csv" ] && resume=(--resume)
start=$(date +%s)
"$root/build/apps/graspsynth" bench --scenes 100 --runs 30 --hands barrett --threads "$(nproc)" --out "$out" "${resume[@]}" "$@"
"$root/build/apps/graspsynth" tables "$out" --out "$root/results"
echo "reproduce_paper: wall time $(( $(date +%s) - start )) s on $(nproc) cores"
"$root/scripts/plots.sh" "$root/results" || echo "reproduce_paper: plots skipped (see scripts/plots.sh)"
