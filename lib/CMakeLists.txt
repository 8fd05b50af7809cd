# One target per stage; the allowed edges are listed in lib/README.md.
graspsynth_stage(core
  SOURCES core/diagnostics.cc core/yaml_reader.cc core/pose.cc core/files.cc core/number.cc core/content_hash.cc
  DEPS Eigen3::Eigen yaml-cpp)
graspsynth_stage(geometry
  SOURCES geometry/mesh.cc geometry/primitive.cc geometry/mesh_io.cc geometry/sampling.cc
          geometry/convex_hull.cc geometry/surface_nets.cc geometry/mesh_index.cc
  DEPS graspsynth::core assimp::assimp Qhull::qhull_r)
graspsynth_stage(forceclosure
  SOURCES forceclosure/force_closure.cc forceclosure/lp_ipopt.cc forceclosure/epsilon.cc
  DEPS graspsynth::core graspsynth_glpk PkgConfig::IPOPT Qhull::qhull_r)
graspsynth_stage(params
  SOURCES params/params.cc
  DEPS graspsynth::core)
graspsynth_stage(hand
  SOURCES hand/urdf_model.cc hand/hand.cc hand/contact_samples.cc
  DEPS graspsynth::geometry graspsynth::forceclosure graspsynth::params urdfdom::urdfdom_model)
graspsynth_stage(world
  SOURCES world/world.cc
  DEPS graspsynth::geometry PkgConfig::BULLET Threads::Threads)
graspsynth_stage(objects
  SOURCES objects/object_library.cc
  DEPS graspsynth::geometry)
graspsynth_stage(scene
  SOURCES scene/scene.cc scene/random_scene.cc
  DEPS graspsynth::geometry graspsynth::world graspsynth::hand graspsynth::params)
graspsynth_stage(clearance
  SOURCES clearance/clearance.cc
  DEPS graspsynth::world graspsynth::params Threads::Threads)
graspsynth_stage(planner
  SOURCES planner/planner.cc
  DEPS graspsynth::clearance graspsynth::hand nanoflann::nanoflann)
graspsynth_stage(validate
  SOURCES validate/controller.cc validate/validate.cc
  DEPS graspsynth::hand graspsynth::world graspsynth::forceclosure)
graspsynth_stage(io
  SOURCES io/raw_rows.cc io/grasp_file.cc io/grasp_table_file.cc io/protocol_file.cc io/bench_context.cc
  DEPS graspsynth::core nlohmann_json::nlohmann_json)
# The independent verifier: third-party libraries only, no other stage (its includes are
# checked by tests/verify/independence_test.cmake).
graspsynth_stage(verify
  SOURCES verify/verify.cc verify/surface.cc
  DEPS Eigen3::Eigen yaml-cpp urdfdom::urdfdom_model assimp::assimp fcl graspsynth_glpk)
# Every method: the interface, the registry and one file per method (listed in methods/sources.cmake).
include(methods/sources.cmake)
graspsynth_stage(methods
  SOURCES ${GRASPSYNTH_METHODS_SOURCES}
  DEPS graspsynth::planner graspsynth::scene graspsynth::validate graspsynth::io Threads::Threads)
graspsynth_stage(run
  SOURCES run/run.cc
  DEPS graspsynth::methods graspsynth::io)
# The export of a scene and its grasps: binary glTF (tinygltf, Debian's shared library) and the
# self-contained viewer page.
graspsynth_stage(export
  SOURCES export/scene_export.cc
  DEPS graspsynth::scene graspsynth::io graspsynth::validate TinyGLTF::TinyGLTF)
graspsynth_stage(protocol
  SOURCES protocol/bench.cc protocol/tables.cc
  DEPS graspsynth::run graspsynth::io)
# The context every bench records: tool version, git commit (at build time), build type,
# dependency versions.
add_custom_target(graspsynth_git_hash
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_hash.h
          -P ${PROJECT_SOURCE_DIR}/cmake/git_hash.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_hash.h)
add_dependencies(graspsynth_protocol graspsynth_git_hash)
target_include_directories(graspsynth_protocol PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(graspsynth_protocol PRIVATE
  GRASPSYNTH_VERSION="${PROJECT_VERSION}" GRASPSYNTH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  GRASPSYNTH_DEPENDENCIES="Eigen ${Eigen3_VERSION}, Bullet ${BULLET_VERSION}, Ipopt ${IPOPT_VERSION}, assimp ${assimp_VERSION}, yaml-cpp ${yaml-cpp_VERSION}, nlohmann-json ${nlohmann_json_VERSION}, urdfdom ${URDFDOM_PC_VERSION}, qhull ${Qhull_VERSION}, FCL ${fcl_VERSION}, tinygltf ${TinyGLTF_VERSION}, GLPK ${GLPK_VERSION}")
