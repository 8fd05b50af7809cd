#!/usr/bin/env bash
# The scale-out recipes, tested for real: a small bench run as one process, then as 3 shards by
# scripts/slurm_bench.sh on a one-node Slurm (munged, slurmctld and slurmd started on localhost
# from a temporary folder, stopped at the end) and as 3 shards by scripts/parallel_bench.sh
# (GNU parallel); each merge must give the one-process tables byte for byte, Table IV's timings
# aside. Installs slurm-wlm, munge and parallel (scripts/setup.sh) and builds if needed.
# About 30 seconds on 2 cores, with the build done. Exit 0 when both merges match, 1 when one does not.
# Usage: scripts/test_scaleout.sh [--only slurm|parallel] [--keep]   (--keep: leave the folder)
set -euo pipefail
usage="usage: scripts/test_scaleout.sh [--only slurm|parallel] [--keep]"
root=$(cd "$(dirname "$0")/.." && pwd)
only="" keep=0
while [ $# -gt 0 ]; do
  case $1 in
    --only) only=${2:-}; shift 2 || true
            [ "$only" = slurm ] || [ "$only" = parallel ] || { echo "test_scaleout.sh: --only takes slurm or parallel ($usage)" >&2; exit 2; } ;;
    --keep) keep=1; shift ;;
    -h|--help) sed -n '2,8s/^# \{0,1\}//p' "$0"; echo "$usage"; exit 0 ;;
    *) echo "test_scaleout.sh: unknown argument '$1' ($usage)" >&2; exit 2 ;;
  esac
done

"$root/scripts/setup.sh" slurm-wlm munge parallel
bin="$root/build/apps/graspsynth"
[ -x "$bin" ] || "$root/scripts/build.sh"

work=$(mktemp -d /tmp/graspsynth-scaleout.XXXXXX)
chmod 755 "$work"  # munged wants its socket's folder searchable by all
cleanup() {
  if [ -f "$work/slurm.conf" ]; then
    SLURM_CONF="$work/slurm.conf" scancel --user="$(id -un)" >/dev/null 2>&1 || true  # an interrupted test's jobs
    for f in "$work/slurmd.pid" "$work/slurmctld.pid"; do
      [ -f "$f" ] || continue
      local pid; pid=$(cat "$f")
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done  # it saves its state first
    done
  fi
  if [ -S "$work/munge/socket" ]; then munged --stop --socket="$work/munge/socket" >/dev/null 2>&1 || true; fi
  if [ "$keep" = 1 ]; then echo "test_scaleout.sh: kept $work" >&2; else rm -rf "$work" 2>/dev/null || true; fi
}
trap cleanup EXIT

# A small bench: object A's Table I scene (2 GA runs, one random-sampling run of 320 seeds), two
# generated scenes (2 GA runs, primitives), 40 Fig. 9 seeds; GLPK.
printf 'force_closure:\n  solver: glpk\nrandom:\n  seed_multiplier: 2\n' > "$work/params.yaml"
bench=(--scenes 2 --runs 2 --objects A --methods ga,random,primitives --table1-runs 2 --random-runs 1
       --fig9-seeds 40 --no-handmade --params "$work/params.yaml")
echo "test_scaleout.sh: the bench as one process" >&2
"$bin" bench "${bench[@]}" --threads 1 --out "$work/one" >"$work/one.log" 2>&1
"$bin" tables "$work/one" --out "$work/one-tables" >>"$work/one.log" 2>&1

status=0
# The merged tables against the one process's: the same files, each byte for byte but Table IV.
same_tables() {
  local name=$1 dir=$2 bad=0
  for f in "$work/one-tables"/*; do
    local base; base=$(basename "$f")
    [ "$base" = table4_runtimes.csv ] && continue
    if [ ! -f "$dir/$base" ]; then echo "FAIL $name: no $base" >&2; bad=1
    elif ! cmp -s "$f" "$dir/$base"; then echo "FAIL $name: $base differs:" >&2; diff "$f" "$dir/$base" | head -5 >&2; bad=1; fi
  done
  [ -f "$dir/table4_runtimes.csv" ] || { echo "FAIL $name: no table4_runtimes.csv" >&2; bad=1; }
  if [ $bad = 0 ]; then echo "ok   $name: $(ls "$work/one-tables" | wc -l) files as the one-process bench's" >&2; else status=1; fi
}

if [ "$only" != parallel ]; then
  echo "test_scaleout.sh: a one-node Slurm" >&2
  mkdir -m 700 "$work/munge" "$work/state" "$work/spool"
  chmod 755 "$work/munge"
  head -c 1024 /dev/urandom > "$work/munge/key" && chmod 600 "$work/munge/key"
  munged --force --key-file="$work/munge/key" --socket="$work/munge/socket" --pid-file="$work/munge/pid" \
    --log-file="$work/munge/log" --seed-file="$work/munge/seed"
  port=$((20000 + $$ % 20000))  # not Slurm's default ports, so that a real Slurm here is untouched
  user=$(id -un)
  cat > "$work/slurm.conf" <<CONF
ClusterName=graspsynth-test
SlurmctldHost=localhost
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$work/slurm.conf"
  slurmctld -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF" -N localhost
  for _ in $(seq 60); do [ "$(sinfo -h -o %t 2>/dev/null)" = idle ] && break; sleep 0.5; done
  [ "$(sinfo -h -o %t 2>/dev/null)" = idle ] || { echo "FAIL slurm: the node never came up (logs in $work; --keep keeps them)" >&2; exit 1; }
  # Submitted from the repository, as a user would; one CPU a task, so two run at once here.
  if (cd "$root" && sbatch --wait --quiet --array=1-3 --cpus-per-task=1 --output="$work/slurm-%a.log" \
        scripts/slurm_bench.sh 3 "$work/slurm" "${bench[@]}"); then
    "$bin" tables "$work"/slurm/*-of-3 --out "$work/slurm-tables" >"$work/slurm-tables.log" 2>&1
    same_tables "slurm (sbatch --array=1-3)" "$work/slurm-tables"
  else
    echo "FAIL slurm: a task failed:" >&2; tail -n 5 "$work"/slurm-*.log >&2 || true; status=1
  fi
fi

if [ "$only" != slurm ]; then
  echo "test_scaleout.sh: GNU parallel" >&2
  if "$root/scripts/parallel_bench.sh" 3 "$work/parallel" "${bench[@]}" >"$work/parallel.log" 2>&1; then
    same_tables "parallel (3 shards)" "$work/parallel"
  else
    echo "FAIL parallel:" >&2; tail -n 5 "$work/parallel.log" >&2; status=1
  fi
fi
exit $status
