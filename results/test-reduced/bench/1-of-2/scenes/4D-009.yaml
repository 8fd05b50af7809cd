# Random clutter scene (SPEC section 6): object 'dog_statue' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object D --seed 158135495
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
    pose: {position: [-0.05309, -0.20626, 0.09034], orientation: [0.453715118, 0.552081512, -0.606987772, -0.347727537]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.04753, 0.13491, -0.02814], orientation: [0.624253378, -0.492735594, 0.514183, -0.321146692]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.15222, 0.24609, 0.02037], orientation: [0.872852495, 0.181178147, -0.387252386, 0.23524156]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.02671, 0.18739, 0.16371], orientation: [0.58145036, -0.55384864, -0.571727897, 0.168209315]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.18639, -0.22963, 0.24654], orientation: [0.336978224, 0.422851509, 0.603869907, -0.585647858]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.18513, -0.22408, -0.13608], orientation: [0.732569383, 0.178648224, -0.290425868, 0.589134726]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.0702, 0.04026, 0.21731], orientation: [0.657376502, -0.286926763, -0.68369937, -0.134478025]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.10458, -0.09286, -0.11748], orientation: [0.691051962, 0.598533489, 0.023519487, -0.404538851]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.17423, 0.09607, -0.08339], orientation: [0.329640491, -0.41729915, -0.844664348, -0.061161308]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: statue
