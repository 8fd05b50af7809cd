# The paper's benchmark protocol (its section VII; SPEC sections 7 and 10) as data: what
# `graspsynth bench` runs, and what the scripts in scripts/ read instead of retyping counts.
#   graspsynth bench --out DIR                         # this file
#   graspsynth bench --protocol my-protocol.yaml ...   # another one (same keys; all required)
# Command-line flags (--scenes, --runs, --objects, --methods, --seed, ...) override single values.
# How many grasps each run validates is a parameter, not part of the protocol (configs/paper.yaml:
# ga.validate_fraction, random.validate_fraction, baselines.table_replay).
schema: graspsynth.protocol/1

hands: [barrett]        # hands/<name>/<name>.yaml
objects: [A, B, C, D]   # the paper's objects (T, small mug, large mug, dog statue)

# Table I: per hand and object, one fixed clutter scene; the GA run many times against random
# sampling (each run with 63 x the GA's seeds). The paper ran random sampling once; it is run
# several times here so that its spread between runs is measured, and the run is the unit of
# both sides of the comparison.
table1:
  methods: {ga: 63, random: 10}   # runs of each method

# Tables II and III: the hand-made scenes 1-3 and generated clutter scenes per object; the GA run
# many times in each scene, the deterministic baselines once.
table2:
  handmade:   # scene id, file (relative to the data folder), the object letter its rows carry
    - {id: "1", file: scenes/1-dish-rack.yaml, object: A}
    - {id: "2", file: scenes/2-table-of-mugs.yaml, object: A}
    - {id: "3", file: scenes/3-shelf.yaml, object: A}
  generated: 100                            # scenes per object: 4<object>-000, -001, ...
  methods: {ga: 30, table: 1, table_own: 1, primitives: 1}   # table_own: the table of the GA's preshape only (like for like)

# Fig. 9: in Table I's scene of each object, seeds drawn by the seeding procedure (Eq. 1), each
# snapped and validated without the GA.
fig9:
  seeds: 20000

# Fig. 8: the contacts of at most this many valid random-sampling grasps of Table I.
fig8:
  grasps: 1000

# The dev/test split (SPEC section 10). Preshapes and parameters are chosen on the dev split
# only (its generated scenes 0 .. tune_scenes - 1 and its Table I / Fig. 9 scenes; tune_scenes is
# optional and only records that) and frozen;
# reported tables come from the test split, whose scenes no choice saw. A bench's split is the
# one whose seed it runs with (`--split NAME` sets that seed); any other seed is split "none".
# table1_scene: a file per object ({object} is replaced by its letter), or `generated`: a fresh
# clutter scene drawn from the bench seed (scene id 4<object>-t1).
splits:
  dev:  {seed: 1, tune_scenes: 20, table1_scene: "scenes/4{object}-seed7.yaml"}
  test: {seed: 2, table1_scene: generated}
  # The split the final results/full reports: the test split's scenes were seen (results/test-reduced)
  # before the T's preshape was chosen again, so the reported run uses scenes nothing has seen.
  final: {seed: 3, table1_scene: generated}

# The choices frozen on the dev split (docs/fidelity.md): each object's preshape, in every scene
# of that object (the hand-made scenes 1-3 too), whatever the scene file names, chosen with the
# cost of configs/frozen.yaml; and that parameter file, which the protocol runs with (on top of
# the paper's parameters; a bench's --params goes on top of it).
preshapes:
  barrett: {A: t_shape, B: dev_s90_p120, C: dev_s90_p080, D: statue}
params: configs/frozen.yaml
