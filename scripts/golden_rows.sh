#!/usr/bin/env bash
# Regenerates the golden raw rows of the regression (tests/data/golden/raw-rows.csv): the golden
# slice of the protocol (configs/golden.yaml with configs/golden-params.yaml), run by the current
# build, as the bench wrote them (the test ignores the timing columns).
# Run it in the same commit as a change that is meant to move results, and say so in the message.
# Usage: scripts/golden_rows.sh [BUILD_DIR]   (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
at_most 1 "$@"
build=${1:-"$root/build"}
"$root/scripts/build.sh" "$build"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/apps/graspsynth" bench --protocol "$root/configs/golden.yaml" --params "$root/configs/golden-params.yaml" \
  --threads "$(nproc)" --out "$out/bench"
cp "$out/bench/raw-1-of-1.csv" "$root/tests/data/golden/raw-rows.csv"
echo "golden_rows: $(($(wc -l < "$root/tests/data/golden/raw-rows.csv") - 1)) rows written to tests/data/golden/raw-rows.csv"
