# Fuzz targets for every loader of outside input (docs/hardening.md). Two ways to build them:
#  - GRASPSYNTH_FUZZ=ON (scripts/fuzz.sh, clang): libFuzzer executables fuzz_NAME;
#  - otherwise (the test suite, any compiler): replay_NAME, which runs a target once over its
#    seed corpus (corpus/NAME) and every input that once crashed it (regressions/NAME).
set(fuzz_targets scene hand config mesh grasp_file raw_rows)
# An input slower than this is a hang (scripts/sanitize.sh raises it: the sanitizers slow every
# input several times).
set(GRASPSYNTH_REPLAY_MAX_SECONDS 2 CACHE STRING "seconds after which a replayed fuzz input counts as a hang")
set(fuzz_deps_scene graspsynth::scene)
set(fuzz_deps_hand graspsynth::hand)
set(fuzz_deps_config graspsynth::hand graspsynth::io graspsynth::methods graspsynth::params)
set(fuzz_deps_mesh graspsynth::geometry)
set(fuzz_deps_grasp_file graspsynth::io)
set(fuzz_deps_raw_rows graspsynth::io graspsynth::methods)

foreach(target IN LISTS fuzz_targets)
  if(GRASPSYNTH_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cc)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(executable fuzz_${target})
  else()
    add_executable(replay_${target} fuzz_${target}.cc replay_main.cc)
    set(executable replay_${target})
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    endif()
    add_test(NAME fuzz_replay_${target} COMMAND replay_${target} --max-seconds ${GRASPSYNTH_REPLAY_MAX_SECONDS} ${inputs})
  endif()
  target_link_libraries(${executable} PRIVATE ${fuzz_deps_${target}})
  target_include_directories(${executable} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${executable} PRIVATE ${GRASPSYNTH_SOURCE_DIR_DEFINE})
endforeach()
