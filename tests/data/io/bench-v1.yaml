# graspsynth bench context: what produced the raw rows beside it (STYLE.md item 13)
tool: graspsynth 0.1.0
git: 9163489ff674
build_type: Release
dependencies: Eigen 3.4.0, Bullet 3.24, Ipopt 3.11.9, assimp 5.2.4, yaml-cpp 0.7.0
seed: 1
scenes: 100
runs: 30
table1_runs: 63
fig9_seeds: 20000
hands: [barrett]
objects: [A, B, C, D]
methods: [ga, random, table, primitives]
handmade_scenes: true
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
  random.seed_multiplier: 63
  random.validate_fraction: 0.1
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
  baselines.primitive_side_angles: 16
  baselines.primitive_heights: 5
  baselines.primitive_cap_rolls: 8
  baselines.primitive_standoffs: 2
  baselines.primitive_standoff_step: 0.025
