#!/usr/bin/env bash
# A bench as N shards run by GNU parallel, on this machine or over ssh hosts, then merged:
#   scripts/parallel_bench.sh 8 shards [bench options...] [-- parallel options...]
#   scripts/parallel_bench.sh 16 shards --quick -- --sshloginfile hosts.txt
# Shard K runs `graspsynth bench --threads 1 --shard K/N --out OUT/K-of-N --resume` with the
# bench options given (without any: the paper's protocol with GLPK, as scripts/reproduce_paper.sh
# runs it), by default one shard per core (parallel's -j); running the script again continues
# every shard. When all have finished, `graspsynth tables` merges them into OUT. Over ssh, every
# host needs this repository, built, at the same path, and OUT on a shared file system.
# scripts/test_scaleout.sh runs this and checks the merged tables.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
usage="usage: scripts/parallel_bench.sh N OUT [bench options...] [-- parallel options...]"
[ $# -ge 2 ] || usage_error "$usage"
shards=$1 out=$2
shift 2
[[ $shards =~ ^[1-9][0-9]*$ ]] || usage_error "N '$shards' is not a positive whole number ($usage)"
command -v parallel >/dev/null || usage_error "GNU parallel is not installed (scripts/setup.sh parallel)"
bin="$root/build/apps/graspsynth"
[ -x "$bin" ] || usage_error "no $bin: build first (scripts/build.sh)"
options=() popts=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do options+=("$1"); shift; done
[ $# -gt 0 ] && { shift; popts=("$@"); }
[ ${#options[@]} -gt 0 ] || options=(--protocol "$root/configs/protocol.yaml" --params "$root/configs/glpk.yaml")
bench_options_ok "$bin" --threads 1 "${options[@]}" --shard "1/$shards"  # before any shard starts
mkdir -p "$out"
out=$(cd "$out" && pwd)  # absolute, the same on every host
# -q quotes every word, so options with spaces survive; {} is the shard number.
seq 1 "$shards" | parallel -q "${popts[@]}" --line-buffer --halt now,fail=1 \
  "$bin" bench --threads 1 "${options[@]}" --shard "{}/$shards" --out "$out/{}-of-$shards" --resume
shard_dirs=()
for k in $(seq 1 "$shards"); do shard_dirs+=("$out/$k-of-$shards"); done
"$bin" tables "${shard_dirs[@]}" --out "$out"
