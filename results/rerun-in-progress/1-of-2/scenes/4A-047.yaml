# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 75980064
object:
  mesh: ../../../../scenes/objects/t_shape.obj
  collision: ../../../../scenes/objects/t_shape_pieces.obj
  decomposition: ../../../../scenes/objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.09604, -0.10597, -0.17752], orientation: [0.936697072, 0.282584738, -0.046521118, -0.201445394]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.08768, 0.17885, -0.23186], orientation: [0.248237851, 0.619801127, 0.134830164, 0.732151186]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.02265, 0.17896, 0.20662], orientation: [0.489877085, 0.723211123, 0.007791016, 0.486749847]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.24013, 0.17609, -0.19647], orientation: [0.500793662, 0.488520921, -0.712129504, 0.058519975]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.21763, -0.15539, -0.17101], orientation: [0.798995585, 0.239099149, 0.162909388, 0.527160491]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.23899, -0.15967, 0.20682], orientation: [0.813709389, -0.537201274, 0.221996612, 0.003053925]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.16328, 0.20994, 0.17783], orientation: [0.096674576, -0.896299916, 0.252303186, 0.351629903]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.14619, 0.18516, 0.12889], orientation: [0.122322886, 0.88349125, 0.064898519, 0.447513692]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.00063, -0.23814, 0.07489], orientation: [0.601282351, 0.326072833, 0.719218567, 0.121904447]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: t_shape
