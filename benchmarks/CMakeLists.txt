find_package(benchmark REQUIRED)
add_executable(graspsynth_microbench planner_bench.cc)
target_link_libraries(graspsynth_microbench PRIVATE graspsynth::run benchmark::benchmark)
target_compile_definitions(graspsynth_microbench PRIVATE ${GRASPSYNTH_SOURCE_DIR_DEFINE})
