# graspsynth bench context: what produced the raw rows beside it
schema: graspsynth.bench/2
tool: graspsynth 0.1.0
git: 6744aed8e0d7
build_type: Release
dependencies: Eigen 3.4.0, Bullet 3.24, Ipopt 3.11.9, assimp 5.2.4, yaml-cpp 0.7.0, nlohmann-json 3.11.2, urdfdom 3.0.0, qhull 8.0.2, FCL 0.7.0, tinygltf 2.7.0, GLPK 5.0
seed: 3
split: final
protocol:
  schema: graspsynth.protocol/1
  hands: [barrett]
  objects: [A, B, C, D]
  table1:
    methods: {ga: 63, random: 10}
  table2:
    handmade:
      - {id: "1", file: scenes/1-dish-rack.yaml, object: A}
      - {id: "2", file: scenes/2-table-of-mugs.yaml, object: A}
      - {id: "3", file: scenes/3-shelf.yaml, object: A}
    generated: 100
    methods: {ga: 30, table: 1, table_own: 1, primitives: 1}
  fig9:
    seeds: 20000
  fig8:
    grasps: 1000
  splits:
    dev: {seed: 1, tune_scenes: 20, table1_scene: "scenes/4{object}-seed7.yaml"}
    test: {seed: 2, tune_scenes: 0, table1_scene: "generated"}
    final: {seed: 3, tune_scenes: 0, table1_scene: "generated"}
  params: "configs/frozen.yaml"
  preshapes:
    barrett: {A: t_shape, B: dev_s90_p120, C: dev_s90_p080, D: statue}
params:
  sampling.object_spacing: 0.005
  sampling.hand_spacing: 0.01
  sampling.hand_facing_angle: 0.8726646259971648
  sampling.sampling_seed: 20080101
  clearance.cone_half_angle: 0.7853981633974483
  clearance.safety_threshold: 0.05
  clearance.cylinder_rings: 3
  clearance.cylinder_ray_spacing: 0.004
  clearance.cone_rings: 3
  clearance.cone_rays_per_ring: 12
  clearance.ray_offset: 1e-04
  cost.match_radius: 0.02
  cost.safety_weight: 0.02
  cost.direction_weight: 0.01
  cost.hull_matches: any
  cost.approach_check: pose
  cost.fit_at: pose
  cost.safety_set: nearest
  cost.fit_set: all
  ga.population: 160
  ga.parent_fraction: 0.5
  ga.mutation_probability: 0.25
  ga.quaternion_mutation: 0.1
  ga.position_mutation: 0.03
  ga.convergence_tolerance: 1e-04
  ga.convergence_generations: 4
  ga.convergence_top: 16
  ga.max_generations: 200
  ga.validate_fraction: 0.1
  ga.selection_separation: 0
  random.seed_multiplier: 63
  random.validate_fraction: 0.1
  random.selection_separation: 0
  force_closure.friction: 0.75
  force_closure.pyramid_edges: 8
  force_closure.solver: glpk
  force_closure.interior_margin: 1e-06
  force_closure.rank_tolerance: 1e-09
  validation.penetration_tolerance: 0.001
  validation.finger_step: 0.001
  validation.approach_step: 0.001
  validation.contact_merge_distance: 0.002
  baselines.table_ray_spacing: 0.02
  baselines.table_rolls: 8
  baselines.table_standoffs: 2
  baselines.table_standoff_step: 0.025
  baselines.table_replay: 16
  baselines.table_size: 600
  baselines.primitive_side_angles: 16
  baselines.primitive_heights: 5
  baselines.primitive_cap_rolls: 8
  baselines.primitive_standoffs: 2
  baselines.primitive_standoff_step: 0.025
  baselines.primitive_grasps: 300
  two_handed.pair_normal_angle: 0.5235987756
  two_handed.pair_width_tolerance: 0.1
