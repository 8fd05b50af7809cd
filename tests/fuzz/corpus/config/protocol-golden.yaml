# The golden slice of the protocol (tests/protocol/golden_rows_test.cc): a small, deterministic
# piece of every experiment on the dev split (bench seed 1), whose raw rows are committed in
# tests/data/golden/ and must come out the same, row by row, after every change. Run with
# configs/golden-params.yaml (GLPK, and the random-sampling and baseline sizes cut down so that
# the slice runs in about two minutes on two cores). A change meant to move results regenerates
# the rows with scripts/golden_rows.sh in the same commit.
schema: graspsynth.protocol/1

hands: [barrett]
objects: [A, B, C, D]

table1:
  methods: {ga: 2, random: 1}

table2:
  handmade:
    - {id: "1", file: scenes/1-dish-rack.yaml, object: A}
    - {id: "2", file: scenes/2-table-of-mugs.yaml, object: A}
    - {id: "3", file: scenes/3-shelf.yaml, object: A}
  generated: 2
  methods: {ga: 2, table: 1, table_own: 1, primitives: 1}

fig9:
  seeds: 30

fig8:
  grasps: 1000

splits:
  dev:  {seed: 1, tune_scenes: 20, table1_scene: "scenes/4{object}-seed7.yaml"}
  test: {seed: 2, table1_scene: generated}

# The frozen choices of configs/protocol.yaml, so that the slice runs what the protocol runs.
preshapes:
  barrett: {A: t_shape, B: dev_s90_p120, C: dev_s90_p080, D: statue}
params: configs/frozen.yaml
