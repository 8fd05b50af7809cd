add_library(graspsynth_cli STATIC cli.cc cmd_check.cc cmd_scene.cc cmd_run.cc cmd_bench.cc cmd_verify.cc cmd_export.cc)
target_include_directories(graspsynth_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspsynth_cli PUBLIC graspsynth::run graspsynth::protocol graspsynth::objects graspsynth::verify graspsynth::export)
target_compile_definitions(graspsynth_cli PRIVATE ${GRASPSYNTH_SOURCE_DIR_DEFINE})
target_compile_options(graspsynth_cli PRIVATE -Wall -Wextra -Wpedantic)

add_executable(graspsynth main.cc)
target_link_libraries(graspsynth PRIVATE graspsynth_cli)

# The object library generator: writes scenes/objects/ (see scripts/make_objects.sh).
add_executable(graspsynth_make_objects make_objects.cc)
target_link_libraries(graspsynth_make_objects PRIVATE graspsynth::objects graspsynth::core)
