# Random clutter scene (SPEC section 6): object 'mug_small' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object B --seed 610371291
object:
  mesh: ../../../../../scenes/objects/mug_small.obj
  collision: ../../../../../scenes/objects/mug_small_pieces.obj
  decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.13491, -0.04771, -0.05269], orientation: [0.618627046, -0.048566751, -0.582003246, -0.525560719]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.01768, -0.14178, 0.13776], orientation: [0.649516569, 0.252996697, -0.57855877, -0.423545331]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.0676, 0.20475, -0.14952], orientation: [0.484189539, -0.285898142, 0.148653235, 0.813464786]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.01852, 0.11275, 0.13929], orientation: [0.486159642, 0.806329502, -0.3343791, -0.040891975]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.19464, 0.13082, -0.24203], orientation: [0.347837458, -0.702022358, 0.044267085, -0.619850093]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.22261, -0.10241, -0.1867], orientation: [0.336484875, -0.024220168, 0.459064056, 0.821858568]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.13586, 0.22633, 0.09247], orientation: [0.376228504, -0.772579605, -0.304687392, 0.410777871]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.05126, 0.14733, -0.10538], orientation: [0.512241558, 0.291635617, 0.751973364, 0.295115762]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.15255, 0.18256, -0.24429], orientation: [0.288332015, 0.334595705, 0.851546868, 0.282450517]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: mug
