find_package(benchmark REQUIRED)
add_executable(graspsynth_bench planner_bench.cc)
target_link_libraries(graspsynth_bench PRIVATE graspsynth::run benchmark::benchmark)
target_compile_definitions(graspsynth_bench PRIVATE ${GRASPSYNTH_SOURCE_DIR_DEFINE})
