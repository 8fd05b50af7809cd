# graspsynth_test(NAME SOURCES... [DEPS ...] [PROPERTIES ...]): one GoogleTest executable
# registered with CTest; PROPERTIES are CTest test properties for each of its tests.
function(graspsynth_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${GRASPSYNTH_SOURCE_DIR_DEFINE})
  if(ARG_PROPERTIES)
    set(properties PROPERTIES ${ARG_PROPERTIES})
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
    ${properties})
endfunction()

# Core, params, geometry, force closure.
# core
graspsynth_test(core_yaml_reader_test SOURCES core/yaml_reader_test.cc DEPS graspsynth::core GTest::gmock)
graspsynth_test(core_pose_test SOURCES core/pose_test.cc DEPS graspsynth::core)
graspsynth_test(core_files_test SOURCES core/files_test.cc DEPS graspsynth::core)
# params
graspsynth_test(params_params_test SOURCES params/params_test.cc DEPS graspsynth::params GTest::gmock)
# geometry
graspsynth_test(geometry_mesh_test SOURCES geometry/mesh_test.cc DEPS graspsynth::geometry)
graspsynth_test(geometry_mesh_io_test SOURCES geometry/mesh_io_test.cc DEPS graspsynth::geometry assimp::assimp GTest::gmock)
graspsynth_test(geometry_sampling_test SOURCES geometry/sampling_test.cc DEPS graspsynth::geometry)
graspsynth_test(geometry_surface_nets_test SOURCES geometry/surface_nets_test.cc DEPS graspsynth::geometry)
graspsynth_test(geometry_convex_hull_test SOURCES geometry/convex_hull_test.cc DEPS graspsynth::geometry)
graspsynth_test(geometry_mesh_index_test SOURCES geometry/mesh_index_test.cc DEPS graspsynth::geometry)
# forceclosure
graspsynth_test(forceclosure_force_closure_test SOURCES forceclosure/force_closure_test.cc DEPS graspsynth::forceclosure Qhull::qhull_r)

# Hands, world, objects, scenes, command line.
graspsynth_test(hand_fk_test SOURCES hand/fk_test.cc DEPS graspsynth::hand)
graspsynth_test(hand_sidecar_test SOURCES hand/sidecar_test.cc DEPS graspsynth::hand)
graspsynth_test(hand_pair_test SOURCES hand/pair_test.cc DEPS graspsynth::validate)
graspsynth_test(world_test SOURCES world/world_test.cc DEPS graspsynth::world)
graspsynth_test(objects_test SOURCES objects/object_library_test.cc DEPS graspsynth::objects graspsynth::world)
graspsynth_test(scene_test SOURCES scene/scene_test.cc scene/random_scene_test.cc scene/hand_in_world_test.cc DEPS graspsynth::scene)
graspsynth_test(cli_test SOURCES apps/cli_test.cc DEPS graspsynth_cli)
graspsynth_test(clearance_test SOURCES clearance/clearance_test.cc DEPS graspsynth::clearance graspsynth::scene)
graspsynth_test(planner_test SOURCES planner/planner_test.cc DEPS graspsynth::planner)
graspsynth_test(run_test SOURCES run/run_test.cc DEPS graspsynth::run)
graspsynth_test(io_test SOURCES io/io_test.cc DEPS graspsynth::io GTest::gmock)
graspsynth_test(forceclosure_backends_test SOURCES forceclosure/backends_test.cc DEPS graspsynth::forceclosure)
graspsynth_test(validate_controller_test SOURCES validate/controller_test.cc DEPS graspsynth::validate)

# The independent re-checker of grasp files (its own URDF kinematics, no lib/hand or
# lib/validate), a library so that the end-to-end tests can link it too.
add_library(graspsynth_independent_check STATIC validate/independent_check.cc)
target_include_directories(graspsynth_independent_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspsynth_independent_check
  PUBLIC graspsynth::geometry
  PRIVATE graspsynth::scene graspsynth::world graspsynth::forceclosure graspsynth::params urdfdom::urdfdom_model yaml-cpp)
target_compile_definitions(graspsynth_independent_check PRIVATE ${GRASPSYNTH_SOURCE_DIR_DEFINE})
target_compile_options(graspsynth_independent_check PRIVATE -Wall -Wextra -Wpedantic)
graspsynth_test(validate_independent_check_test SOURCES validate/independent_check_test.cc
  DEPS graspsynth_independent_check graspsynth::scene graspsynth::world graspsynth::forceclosure graspsynth::hand yaml-cpp)
graspsynth_test(validate_test SOURCES validate/validate_test.cc DEPS graspsynth::validate)
graspsynth_test(validate_end_to_end_test SOURCES validate/end_to_end_test.cc DEPS graspsynth_cli graspsynth_independent_check)
graspsynth_test(methods_baselines_test SOURCES methods/baselines_test.cc DEPS graspsynth::methods graspsynth::run)
graspsynth_test(methods_selection_test SOURCES methods/selection_test.cc DEPS graspsynth::methods)
graspsynth_test(paper_scenes_test SOURCES scene/paper_scenes_test.cc DEPS graspsynth::run)
graspsynth_test(protocol_bench_test SOURCES protocol/bench_test.cc DEPS graspsynth_cli graspsynth::protocol graspsynth::scene yaml-cpp)
# The golden rows are among the longest tests (~2 min on 2 cores): a high COST makes a fresh
# `ctest -j` start it first instead of last.
graspsynth_test(protocol_golden_rows_test SOURCES protocol/golden_rows_test.cc DEPS graspsynth_cli graspsynth::io
  PROPERTIES COST 10000)

# The independent verifier (lib/verify); its tests compare it with the planner's own code.
graspsynth_test(verify_test SOURCES verify/verify_test.cc
  DEPS graspsynth::verify graspsynth::hand graspsynth::geometry graspsynth::forceclosure)
graspsynth_test(verify_end_to_end_test SOURCES verify/verify_end_to_end_test.cc DEPS graspsynth_cli
  PROPERTIES COST 2000)

# The export (lib/export, `graspsynth export`) read back by an independent glTF reader in Python,
# and the viewer page in headless Chromium (skipped, exit 77, where Chromium is absent).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME export_glb_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/export/export_test.py $<TARGET_FILE:graspsynth>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/export_work)
add_test(NAME viewer_browser_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_test.py $<TARGET_FILE:graspsynth>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewer_work)
set_tests_properties(viewer_browser_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 COST 1000)

# The bad-input corpus (tests/data/bad/*.case): each case's exit status, located message and that
# nothing is half-written.
add_test(NAME bad_input_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/apps/bad_input_test.py $<TARGET_FILE:graspsynth>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bad_input_work)
set_tests_properties(bad_input_test PROPERTIES TIMEOUT 300 COST 500)

# A small bench killed with SIGKILL at two random moments and resumed gives the rows and tables of
# an uninterrupted run (the full ten trials: tests/protocol/kill_resume_test.py BIN DIR).
add_test(NAME kill_resume_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/protocol/kill_resume_test.py $<TARGET_FILE:graspsynth>
          ${CMAKE_CURRENT_BINARY_DIR}/kill_resume_work --trials 2)
set_tests_properties(kill_resume_test PROPERTIES TIMEOUT 600 COST 1500)

# Every script in scripts/: --help exits 0, an unknown option exits 2 with one message, and
# neither writes a file nor starts work.
add_test(NAME scripts_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/scripts_test.py ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(scripts_test PROPERTIES TIMEOUT 600)

# cmake --install into a temporary prefix: the installed binary finds its data there.
add_test(NAME install_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/install_test.sh ${CMAKE_BINARY_DIR}
                                   ${CMAKE_CURRENT_BINARY_DIR}/install_work)

# The fuzz targets' seed corpus and crash regressions, replayed (tests/fuzz/).
add_subdirectory(fuzz)
