# Random clutter scene (SPEC section 6): object 'mug_large' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object C --seed 37059423
object:
  mesh: ../../../../../scenes/objects/mug_large.obj
  collision: ../../../../../scenes/objects/mug_large_pieces.obj
  decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.21729, 0.1707, -0.03148], orientation: [0.204477755, -0.440885886, -0.407777954, -0.772997816]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.03223, -0.10085, 0.17342], orientation: [0.761864511, 0.140197817, 0.627957126, -0.074678555]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.15974, 0.07621, -0.09847], orientation: [0.320127261, 0.782458887, 0.451039712, 0.286076571]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.17977, -0.1681, 0.15441], orientation: [0.849258737, -0.069308681, 0.373992913, -0.366176468]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.19964, -0.05929, 0.24029], orientation: [0.849456057, -0.322897303, -0.396393217, -0.130514967]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.24705, -0.01446, -0.09847], orientation: [0.874163593, 0.111492742, 0.384823654, -0.274441501]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.19739, 0.19082, 0.04315], orientation: [0.25552402, -0.356871776, 0.427150287, -0.790501513]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.13852, -0.04121, 0.05545], orientation: [0.897439645, 0.030428974, 0.408761897, 0.163064014]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.0282, 0.1566, 0.17077], orientation: [0.128307783, 0.479712102, -0.671066376, 0.550530045]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: mug
