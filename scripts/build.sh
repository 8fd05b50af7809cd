#!/usr/bin/env bash
# Installs what is missing (scripts/setup.sh), configures once and builds incrementally.
# Usage: scripts/build.sh [BUILD_DIR]   (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
at_most 1 "$@"
build=${1:-"$root/build"}
"$root/scripts/setup.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRASPSYNTH_BUILD_TESTS=ON >/dev/null
fi
cmake --build "$build" -j"$(nproc)"
