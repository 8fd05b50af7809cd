#!/usr/bin/env bash
# Re-checks every valid grasp of one or more bench folders (shards) with the independent verifier
# (graspsynth verify --bench, docs/verify.md), committed .csv.xz raw rows included, and writes
# OUT/verify.csv (one row per grasp) and OUT/verify.txt (what verify printed, per shard).
# Usage: scripts/verify_bench.sh OUT DIR... [-- VERIFY OPTIONS]   e.g.
#   scripts/verify_bench.sh results/test-reduced results/test-reduced/bench/*-of-* -- --threads 2
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-"$root/build"}
[ $# -ge 2 ] || { echo "usage: scripts/verify_bench.sh OUT DIR... [-- VERIFY OPTIONS]" >&2; exit 2; }
out=$1; shift
dirs=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do dirs+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
: > "$work/verify.txt"
status=0
first=1
for dir in "${dirs[@]}"; do
  [ -f "$dir/bench.yaml" ] || { echo "verify_bench: $dir has no bench.yaml" >&2; exit 2; }
  shard="$work/$(basename "$dir")"
  mkdir -p "$shard"
  cp "$dir/bench.yaml" "$shard/"
  [ -d "$dir/scenes" ] && ln -s "$(cd "$dir/scenes" && pwd)" "$shard/scenes"
  for f in "$dir"/raw-*-of-*.csv "$dir"/raw-*-of-*.csv.xz; do
    [ -e "$f" ] || continue
    case "$f" in *.xz) xz -dc "$f" > "$shard/$(basename "${f%.xz}")" ;; *) cp "$f" "$shard/" ;; esac
  done
  echo "== $dir" >> "$work/verify.txt"
  "$build/apps/graspsynth" verify --bench "$shard" --out "$shard/verify.csv" "$@" >> "$work/verify.txt" || status=$?
  [ "$status" -le 1 ] || { cat "$work/verify.txt" >&2; exit "$status"; }
  if [ $first -eq 1 ]; then cp "$shard/verify.csv" "$work/all.csv"; first=0; else tail -n +2 "$shard/verify.csv" >> "$work/all.csv"; fi
done
mkdir -p "$out"
cp "$work/all.csv" "$out/verify.csv"
cp "$work/verify.txt" "$out/verify.txt"
grep -E "^verify:|not confirmed|least clutter" "$out/verify.txt" || true
exit "$status"
