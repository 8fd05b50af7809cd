# The methods stage's sources, relative to lib/: the shared parts, then one file per method.
# A new method adds its file here and its line in registry.cc.
set(GRASPSYNTH_METHODS_SOURCES
  methods/scene_models.cc methods/registry.cc methods/snap_top.cc methods/placement.cc
  methods/ga.cc
  methods/random_sampling.cc
  methods/seeds.cc
  methods/grasp_table.cc
  methods/primitive_rules.cc
  methods/two_handed.cc)
