#!/usr/bin/env bash
# Fuzzes one of graspsynth's loaders with libFuzzer (clang, AddressSanitizer + UndefinedBehavior-
# Sanitizer) for SECONDS seconds, starting from the committed seed corpus (tests/fuzz/corpus/TARGET)
# and every input that once crashed it (tests/fuzz/regressions/TARGET). The sanitizers slow every
# input several times, so libFuzzer's hang limit is 10 s (FUZZ_TIMEOUT); after fuzzing, every input
# of the grown corpus is replayed in the release build (build/, when it has the replay programs)
# with the 2 s limit, so a hang there counts too.
# What it finds goes to build-fuzz/artifacts/TARGET/ (crash-*, timeout-*, leak-*):
# fix the bug, then commit the input to tests/fuzz/regressions/TARGET/, which the test suite replays.
# Usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer options...]
#   TARGET: scene, hand (sidecar and URDF), config (params, preshapes, protocol), mesh (OBJ, STL, PLY,
#   glTF, GLB, DAE), grasp_file, raw_rows (raw rows and bench context)
# Environment: FUZZ_BUILD (default build-fuzz), JOBS (build jobs, default nproc).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
[ $# -ge 2 ] || usage_error "usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer options...]"
target=$1 seconds=$2
shift 2
case "$target" in scene|hand|config|mesh|grasp_file|raw_rows) ;; *) usage_error "unknown TARGET '$target' (scene, hand, config, mesh, grasp_file or raw_rows)" ;; esac
"$root/scripts/setup.sh" clang libclang-rt-14-dev
build=${FUZZ_BUILD:-"$root/build-fuzz"}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DGRASPSYNTH_FUZZ=ON \
    -DGRASPSYNTH_BUILD_TESTS=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" >/dev/null
fi
cmake --build "$build" -j"${JOBS:-$(nproc)}" --target "fuzz_$target"
corpus="$build/corpus/$target" artifacts="$build/artifacts/$target"
mkdir -p "$corpus" "$artifacts"
seeds=("$root/tests/fuzz/corpus/$target")
[ -d "$root/tests/fuzz/regressions/$target" ] && seeds+=("$root/tests/fuzz/regressions/$target")
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:suppressions=$root/tests/sanitizers/ubsan.supp}
export GRASPSYNTH_SOURCE_DIR="$root"
status=0
"$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=4096 -print_final_stats=1 \
  -artifact_prefix="$artifacts/" "$@" "$corpus" "${seeds[@]}" 2>&1 | tee "$build/fuzz-$target.log" | grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|ERROR|SUMMARY|stat::|Test unit written" || true
replay="$root/build/tests/fuzz/replay_$target"
if [ -x "$replay" ]; then
  "$replay" --max-seconds 2 "$corpus" "${seeds[@]}" 2>&1 | tail -n 5 || status=1
else
  echo "fuzz $target: no release replay program ($replay); the 2 s hang limit was not checked" >&2
fi
found=$(find "$artifacts" -type f | wc -l)
echo "fuzz $target: $(grep -E '^stat::number_of_executed_units' "$build/fuzz-$target.log" | awk '{print $2}') executions in ${seconds} s," \
     "$(grep -E '^#[0-9]+[[:space:]]+DONE' "$build/fuzz-$target.log" | sed -E 's/.*cov: ([0-9]+) ft: ([0-9]+).*/coverage \1 edges, \2 features/')," \
     "$found finding(s) in $artifacts"
[ "$found" -eq 0 ] || status=1
exit $status
