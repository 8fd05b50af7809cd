#!/usr/bin/env bash
# The full protocol as N shards with GNU parallel (apt-get install parallel), on this machine or
# over ssh hosts (--sshloginfile), then merged:
#   scripts/parallel_bench.sh 8 [parallel options, e.g. --sshloginfile hosts.txt]
set -euo pipefail
shards=${1:?usage: parallel_bench.sh N [parallel options]}
shift
root=$(cd "$(dirname "$0")/.." && pwd)
seq 1 "$shards" | parallel "$@" --line-buffer \
  "$root/build/apps/graspsynth bench --protocol $root/configs/protocol.yaml --threads 1 --shard {}/$shards \
   --params $root/configs/glpk.yaml \
   --out $root/results/shards/{}-of-$shards \$( [ -f $root/results/shards/{}-of-$shards/raw-{}-of-$shards.csv ] && echo --resume )"
"$root/build/apps/graspsynth" tables "$root"/results/shards/*-of-"$shards" --out "$root/results/full"
