#!/usr/bin/env bash
# A bench as a Slurm job array, one shard per array task, then merged:
#   sbatch --array=1-32 scripts/slurm_bench.sh 32 shards [bench options...]
#   build/apps/graspsynth tables shards/*-of-32 --out tables
# Task K runs `graspsynth bench --shard K/N --out OUT/K-of-N --resume` with the bench options
# given (without any: the paper's protocol with GLPK, as scripts/reproduce_paper.sh runs it), so
# a task run again continues its shard. Submit from the repository or set GRASPSYNTH_ROOT: Slurm
# runs a copy of this script from its spool folder, so the script cannot find the build beside
# itself. Relative paths (OUT, a --protocol file) are relative to the folder sbatch was run in.
# scripts/test_scaleout.sh runs this on a one-node Slurm and checks the merged tables.
#SBATCH --job-name=graspsynth-bench
#SBATCH --cpus-per-task=2
#SBATCH --time=08:00:00
set -euo pipefail
root=${GRASPSYNTH_ROOT:-${SLURM_SUBMIT_DIR:-$(cd "$(dirname "$0")/.." && pwd)}}
script_name=slurm_bench.sh
. "$root/scripts/usage.sh" 2>/dev/null ||
  { echo "slurm_bench.sh: no $root/scripts/usage.sh: submit from the repository, or set GRASPSYNTH_ROOT" >&2; exit 2; }
help_if_asked "$@"
usage="usage: sbatch --array=1-N scripts/slurm_bench.sh N OUT [bench options...]"
[ $# -ge 2 ] || usage_error "$usage"
shards=$1 out=$2
shift 2
[[ $shards =~ ^[1-9][0-9]*$ ]] || usage_error "N '$shards' is not a positive whole number ($usage)"
k=${SLURM_ARRAY_TASK_ID:-}
[ -n "$k" ] || usage_error "SLURM_ARRAY_TASK_ID is not set: submit with sbatch --array=1-$shards"
{ [[ $k =~ ^[0-9]+$ ]] && [ "$k" -ge 1 ] && [ "$k" -le "$shards" ]; } ||
  usage_error "array task $k is not in 1..$shards: submit with --array=1-$shards"
bin="$root/build/apps/graspsynth"
[ -x "$bin" ] || usage_error "no $bin: build first (scripts/build.sh) and submit from the repository, or set GRASPSYNTH_ROOT"
[ $# -gt 0 ] || set -- --protocol "$root/configs/protocol.yaml" --params "$root/configs/glpk.yaml"
# The task's own options first, the user's after, so that a --threads given wins.
exec "$bin" bench --threads "${SLURM_CPUS_PER_TASK:-1}" "$@" --shard "$k/$shards" --out "$out/$k-of-$shards" --resume
