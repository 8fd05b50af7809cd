# The paper's two-handed experiment (its section VI-F; docs/two-handed.md) as a protocol file:
#   graspsynth bench --protocol configs/two-handed.yaml --split final --out DIR
# The HRP-3-like pair in scenes 5 and 6, the planner run 30 times in each (the paper's count);
# two_handed.csv holds the results. The one-hand experiments are empty here (configs/protocol.yaml
# runs them). The pair's models, its preshapes and both scenes were frozen before the first run of
# this file; the preshapes were chosen on the dev scenes of scenes/dev-two-handed/.
schema: graspsynth.protocol/1
hands: []
objects: []
table1:
  methods: {}
table2:
  handmade: []
  generated: 0
  methods: {}
fig9:
  seeds: 0
fig8:
  grasps: 0
splits:
  dev:  {seed: 1, table1_scene: generated}
  test: {seed: 2, table1_scene: generated}
  final: {seed: 3, table1_scene: generated}
two_handed:
  hand: hrp3_pair
  methods: {two_handed: 30}
  scenes:
    - {id: "5", file: scenes/5-carton.yaml}
    - {id: "6", file: scenes/6-jug-at-wall.yaml}
