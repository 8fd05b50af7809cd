# graspsynth bench context: what produced the raw rows beside it
schema: graspsynth.bench/2
tool: graspsynth 0.1.0
git: abc123
build_type: Release
dependencies: Eigen 3.4.0, Bullet 3.24
seed: 2
split: test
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
  cost.zeta: 0.02
  force_closure.solver: glpk
