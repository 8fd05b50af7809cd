# The quick bench (`graspsynth bench --quick`): every table of the paper's protocol filled with a
# small sample, to see the whole pipeline run and what it writes in a few minutes on two cores.
# Its numbers are not the paper's protocol (runs of 2, two generated scenes per object, 200 Fig. 9
# seeds, random sampling and the baselines cut down by configs/quick-params.yaml): use
# configs/protocol.yaml (scripts/reproduce_paper.sh) for numbers to report.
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
  seeds: 200

fig8:
  grasps: 1000

splits:
  dev:  {seed: 1, tune_scenes: 20, table1_scene: "scenes/4{object}-seed7.yaml"}
  test: {seed: 2, table1_scene: generated}
  final: {seed: 3, table1_scene: generated}

# The protocol's frozen choices, so that the quick bench runs what the protocol runs.
preshapes:
  barrett: {A: t_shape, B: dev_s90_p120, C: dev_s90_p080, D: statue}
params: configs/frozen.yaml
