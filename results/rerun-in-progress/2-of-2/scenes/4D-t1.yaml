# Random clutter scene (SPEC section 6): object 'dog_statue' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object D --seed 521709366
object:
  mesh: ../../../../scenes/objects/dog_statue.obj
  collision: ../../../../scenes/objects/dog_statue_pieces.obj
  decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.12198, -0.2063, -0.04725], orientation: [0.713474442, -0.544992892, -0.378769143, -0.224657305]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.21527, -0.12101, 0.21099], orientation: [0.708213556, -0.668002117, 0.181428341, 0.138890203]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.00977, -0.1926, 0.11104], orientation: [0.899795111, -0.1215452, -0.10801586, 0.404880348]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.19732, 0.11314, 0.09651], orientation: [0.014375933, 0.004034042, 0.728513347, 0.684868865]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.00285, -0.20614, -0.21029], orientation: [0.07250915, 0.82759206, 0.1664462, 0.53115861]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.17581, 0.1194, -0.21211], orientation: [0.052914793, -0.406173567, 0.246427924, -0.878348642]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.24697, 0.19492, 0.21664], orientation: [0.126412326, 0.597251313, 0.627945932, 0.482695244]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.21751, 0.05829, 0.00846], orientation: [0.066186398, -0.247155931, -0.718129972, -0.647165087]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.09617, 0.1209, 0.12195], orientation: [0.05296271, 0.174312161, -0.28484449, 0.941102459]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: statue
