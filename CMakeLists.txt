cmake_minimum_required(VERSION 3.20)
project(graspsynth VERSION 0.1.0 LANGUAGES CXX)

# Build knobs: default on when graspsynth is the top-level project.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(GRASPSYNTH_MAIN_PROJECT ON)
else()
  set(GRASPSYNTH_MAIN_PROJECT OFF)
endif()
option(GRASPSYNTH_BUILD_TESTS "Build the GoogleTest suite" ${GRASPSYNTH_MAIN_PROJECT})
option(GRASPSYNTH_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(GRASPSYNTH_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Dependencies: Debian 12 packages (see scripts/setup.sh and ../shared/DEPENDENCIES.md).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
pkg_check_modules(URDFDOM_PC QUIET urdfdom)  # its CMake package has no version file
find_package(yaml-cpp REQUIRED)
find_package(Qhull REQUIRED)
find_package(nanoflann REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fcl REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(Threads REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
file(STRINGS ${GLPK_INCLUDE_DIR}/glpk.h glpk_version_lines REGEX "^#define GLP_M(AJ|IN)OR_VERSION")
string(REGEX REPLACE ".*GLP_MAJOR_VERSION +([0-9]+).*GLP_MINOR_VERSION +([0-9]+).*" "\\1.\\2" GLPK_VERSION "${glpk_version_lines}")
add_library(graspsynth_glpk INTERFACE IMPORTED)
target_include_directories(graspsynth_glpk INTERFACE ${GLPK_INCLUDE_DIR})
target_link_libraries(graspsynth_glpk INTERFACE ${GLPK_LIBRARY})

# The source tree's data folders, so the tools and tests find the bundled hands and scenes.
set(GRASPSYNTH_SOURCE_DIR_DEFINE GRASPSYNTH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# graspsynth_stage(NAME SOURCES... DEPS ...): one library target per folder under lib/.
function(graspsynth_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(graspsynth_${name} STATIC ${ARG_SOURCES})
  add_library(graspsynth::${name} ALIAS graspsynth_${name})
  target_include_directories(graspsynth_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(graspsynth_${name} PUBLIC ${ARG_DEPS})
  target_compile_options(graspsynth_${name} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

add_subdirectory(lib)
add_subdirectory(apps)

# `cmake --install build --prefix DIR`: the tool in DIR/bin, its data (hands, scenes, configs, the
# viewer) in DIR/share/graspsynth, where the installed binary finds it ($GRASPSYNTH_DATA overrides).
include(GNUInstallDirs)
install(TARGETS graspsynth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY hands scenes configs viewer DESTINATION ${CMAKE_INSTALL_DATADIR}/graspsynth)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} PATTERN "*.html" EXCLUDE)

if(GRASPSYNTH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(GRASPSYNTH_FUZZ)
  add_subdirectory(tests/fuzz fuzz)
elseif(GRASPSYNTH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
