#!/usr/bin/env bash
# Re-checks every valid grasp of one or more bench folders (shards) with the independent verifier
# (graspsynth verify --bench, docs/verify.md), committed .csv.xz raw rows included, and writes
# OUT/verify.csv (one row per grasp) and OUT/verify.txt (what verify printed, per shard).
# Resumable: the work (decompressed rows, each shard's rows so far) stays in OUT/.work until all
# shards are done; run the same command again after a stop and it goes on where it was.
# Usage: scripts/verify_bench.sh OUT DIR... [-- VERIFY OPTIONS]   e.g.
#   scripts/verify_bench.sh results/test-reduced results/test-reduced/bench/*-of-* -- --threads 2
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
build=${BUILD_DIR:-"$root/build"}
[ $# -ge 2 ] || usage_error "usage: scripts/verify_bench.sh OUT DIR... [-- VERIFY OPTIONS]"
out=$1; shift
[[ $out == -* ]] && usage_error "unknown option '$out'"
dirs=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do dirs+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
work="$out/.work"
mkdir -p "$work"
status=0
for dir in "${dirs[@]}"; do
  [ -f "$dir/bench.yaml" ] || { echo "verify_bench: $dir has no bench.yaml" >&2; exit 2; }
  shard="$work/$(basename "$dir")"
  mkdir -p "$shard"
  cp "$dir/bench.yaml" "$shard/"
  [ -d "$dir/scenes" ] && ln -sfn "$(cd "$dir/scenes" && pwd)" "$shard/scenes"
  for f in "$dir"/raw-*-of-*.csv "$dir"/raw-*-of-*.csv.xz; do
    [ -e "$f" ] || continue
    plain="$shard/$(basename "${f%.xz}")"
    [ -f "$plain" ] && continue
    case "$f" in *.xz) xz -dc "$f" > "$plain.tmp" ;; *) cp "$f" "$plain.tmp" ;; esac
    mv "$plain.tmp" "$plain"
  done
  if [ ! -f "$shard/verify.csv" ]; then
    s=0
    "$build/apps/graspsynth" verify --bench "$shard" --out "$shard/verify.csv" --resume "$@" > "$shard/verify.txt" || s=$?
    [ "$s" -le 1 ] || { cat "$shard/verify.txt" >&2; exit "$s"; }
  fi
  # A grasp said to be valid that the verifier does not confirm (columns claimed_valid, valid).
  awk -F, 'NR > 1 && $3 == 1 && $5 == 0 { bad = 1 } END { exit bad }' "$shard/verify.csv" || status=1
done
: > "$work/verify.txt"
first=1
for dir in "${dirs[@]}"; do
  shard="$work/$(basename "$dir")"
  { echo "== $dir"; grep -v "^resuming: " "$shard/verify.txt"; } >> "$work/verify.txt"
  if [ $first -eq 1 ]; then cp "$shard/verify.csv" "$work/all.csv"; first=0; else tail -n +2 "$shard/verify.csv" >> "$work/all.csv"; fi
done
cp "$work/all.csv" "$out/verify.csv"
cp "$work/verify.txt" "$out/verify.txt"
rm -rf "$work"
grep -E "^verify:|not confirmed|least clutter" "$out/verify.txt" || true
exit "$status"
