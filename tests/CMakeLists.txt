# graspsynth_test(NAME SOURCES... [DEPS ...]): one GoogleTest executable registered with CTest.
function(graspsynth_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${GRASPSYNTH_SOURCE_DIR_DEFINE})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# Hands, world, objects, scenes, command line.
graspsynth_test(hand_fk_test SOURCES hand/fk_test.cc DEPS graspsynth::hand)
graspsynth_test(hand_sidecar_test SOURCES hand/sidecar_test.cc DEPS graspsynth::hand)
graspsynth_test(world_test SOURCES world/world_test.cc DEPS graspsynth::world)
graspsynth_test(objects_test SOURCES objects/object_library_test.cc DEPS graspsynth::objects graspsynth::world)
