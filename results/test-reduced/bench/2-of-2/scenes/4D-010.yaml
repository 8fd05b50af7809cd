# Random clutter scene (SPEC section 6): object 'dog_statue' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object D --seed 976180059
object:
  mesh: ../../../../../scenes/objects/dog_statue.obj
  collision: ../../../../../scenes/objects/dog_statue_pieces.obj
  decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.20161, -0.1557, -0.07441], orientation: [0.05098151, 0.030802008, 0.533173293, 0.843906607]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.03613, 0.00765, -0.20948], orientation: [0.037431372, 0.244499978, -0.135126265, 0.959457944]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.10038, -0.13582, -0.19715], orientation: [0.620204835, 0.673076497, 0.402267417, -0.022246717]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.22356, -0.00292, 0.15913], orientation: [0.085199449, 0.64850905, -0.55936001, 0.509208646]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.12576, -0.17464, 0.02322], orientation: [0.51998156, 0.063990196, 0.373620279, 0.76546216]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.14632, 0.1475, -0.16649], orientation: [0.323897211, -0.621124563, -0.503640641, -0.505609512]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.1648, 0.24009, 0.23239], orientation: [0.979545207, 0.079855154, -0.165877308, -0.081234605]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.15006, -0.24058, -0.16166], orientation: [0.828831048, -0.373112958, 0.18807875, -0.372091652]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.1028, -0.18625, 0.06708], orientation: [0.817462643, -0.544613947, 0.019254383, -0.186493285]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: statue
