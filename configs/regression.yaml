# The CI regression's slice of the protocol (tests/bench/regression_test.cc runs
# `graspsynth bench --protocol configs/regression.yaml`; scripts/ci_thresholds.py derives the
# floors of results/ci_thresholds.yaml for exactly these cells): Table I for the exact
# polyhedron and the concave mesh, and the grasp tables in scenes 1-3 and in the first generated
# scenes of each object, with the full run's bench seed (so its scenes are the full run's own).
schema: graspsynth.protocol/1

hands: [barrett]
objects: [A, D]

table1:
  methods: {ga: 63, random: 1}

table2:
  handmade:
    - {id: "1", file: scenes/1-dish-rack.yaml, object: A}
    - {id: "2", file: scenes/2-table-of-mugs.yaml, object: A}
    - {id: "3", file: scenes/3-shelf.yaml, object: A}
  generated: 5
  methods: {table: 1}

fig9:
  seeds: 0

fig8:
  grasps: 1000

splits:
  dev:  {seed: 1, tune_scenes: 20, table1_scene: "scenes/4{object}-seed7.yaml"}
  test: {seed: 2, table1_scene: generated}
