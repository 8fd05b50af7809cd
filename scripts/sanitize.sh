#!/usr/bin/env bash
# Builds graspsynth and its test suite with sanitizers and runs the suite under them.
# Usage: scripts/sanitize.sh asan|tsan|ci|fast [ctest options...]
#   asan  AddressSanitizer + UndefinedBehaviorSanitizer + LeakSanitizer (build-asan/): the whole
#         suite unless ctest options choose a subset (e.g. -R 'Check|bad_input')
#   tsan  ThreadSanitizer (build-tsan/): the tests that run threads (clearance maps, ray casting,
#         validation and the bench with two threads) unless ctest options choose others
#   ci    the ASan + UBSan build on a subset (the loaders' tests, the bad-input corpus, the fuzz
#         replays, the command line): 14 minutes from scratch on 2 cores, too long for CI's budget
#         beside the suite
#   fast  what CI runs (.ci/run): ASan + UBSan at -O1 with line tables only (build-asan-fast/),
#         the fuzz replays of every loader of outside input (scenes, hands, params/preshapes/
#         protocols, meshes, grasp files, raw rows) over their seed corpus and every input that
#         once crashed them; builds the library and the six replay executables, nothing else
# Any sanitizer report fails the test it occurs in. Suppressions (tests/sanitizers/*.supp) are for
# third-party libraries not built with the sanitizers only, each with its reason.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
[ $# -ge 1 ] || usage_error "usage: scripts/sanitize.sh asan|tsan|ci|fast [ctest options...]"
mode=$1
shift
supp="$root/tests/sanitizers"
case "$mode" in
  asan|ci|fast)
    build=${SANITIZE_BUILD:-"$root/build-asan"}
    build_type=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
    if [ "$mode" = fast ]; then
      # -O1 and line tables only: lighter to compile; reports keep file:line.
      build=${SANITIZE_BUILD:-"$root/build-asan-fast"}
      build_type=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1")
    fi
    flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:strict_string_checks=1}
    export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$supp/lsan.supp:print_suppressions=0}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp}
    ;;
  tsan)
    build=${SANITIZE_BUILD:-"$root/build-tsan"}
    build_type=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
    flags="-fsanitize=thread"
    export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp}
    ;;
  *) usage_error "expected asan, tsan, ci or fast, got '$mode'" ;;
esac
"$root/scripts/setup.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" "${build_type[@]}" -DGRASPSYNTH_BUILD_TESTS=ON \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" -DGRASPSYNTH_REPLAY_MAX_SECONDS=10 >/dev/null
fi
selection=("$@")
targets=()
if [ ${#selection[@]} -eq 0 ]; then
  case "$mode" in
    tsan)
      selection=(-R 'Thread|thread')
      targets=(graspsynth world_test cli_test clearance_test protocol_bench_test)
      ;;
    ci)
      # Every loader of outside input, through its unit tests, the command line, the bad-input
      # corpus and the fuzz replays; only the executables these need are built.
      selection=(-R '^(Check|YamlReaderTest|RangeTest|FilesTest|ParamsTest|MeshIoTest|CleanMeshTest|Sidecar|ThirdPartyUrdf|Scene|SceneCommand|RunCommand|RawRows|GraspFile|VerifyBadInput)\.|^(bad_input_test|fuzz_replay_.*)$')
      targets=(graspsynth core_yaml_reader_test core_files_test params_params_test geometry_mesh_io_test hand_sidecar_test
               hand_fk_test scene_test io_test cli_test verify_test
               replay_scene replay_hand replay_config replay_mesh replay_grasp_file replay_raw_rows)
      ;;
    fast)
      selection=(-R '^fuzz_replay_')
      targets=(replay_scene replay_hand replay_config replay_mesh replay_grasp_file replay_raw_rows)
      ;;
  esac
fi
echo "sanitize $mode: building in $build" >&2
if [ ${#targets[@]} -gt 0 ]; then
  cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
else
  cmake --build "$build" -j"$(nproc)"
fi
cd "$build"
ctest --output-on-failure -j"$(nproc)" "${selection[@]}"
