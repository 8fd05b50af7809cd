#!/usr/bin/env bash
# A Slurm job array running the full protocol as N shards, one per array task; merge afterwards:
#   sbatch --array=1-32 scripts/slurm_bench.sh 32
#   build/apps/graspsynth tables results/shards/* --out results/full
# Every task writes its own directory; rerunning a task resumes it.
#SBATCH --job-name=graspsynth-bench
#SBATCH --cpus-per-task=2
#SBATCH --time=08:00:00
set -euo pipefail
shards=${1:?usage: sbatch --array=1-N slurm_bench.sh N}
k=${SLURM_ARRAY_TASK_ID:?run as a Slurm array task}
root=${GRASPSYNTH_ROOT:-$(cd "$(dirname "$0")/.." && pwd)}
out="$root/results/shards/$k-of-$shards"
resume=()
[ -f "$out/raw-$k-of-$shards.csv" ] && resume=(--resume)
"$root/build/apps/graspsynth" bench --protocol "$root/configs/protocol.yaml" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$k/$shards" --params "$root/configs/glpk.yaml" --out "$out" "${resume[@]}"
