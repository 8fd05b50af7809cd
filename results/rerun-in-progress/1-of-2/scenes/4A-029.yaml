# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 303625139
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
    pose: {position: [0.20939, -0.22834, 0.20498], orientation: [0.463333794, 0.123942751, -0.808030022, -0.342122016]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.16474, -0.07401, -0.13708], orientation: [0.286854219, 0.873616571, -0.328700945, -0.215556101]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.00703, -0.16324, 0.12021], orientation: [0.256257645, 0.709090553, -0.603941413, 0.258413189]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.1579, 0.13908, -0.19994], orientation: [0.302036657, 0.611121419, -0.489333059, -0.543927961]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.15515, -0.20605, 0.20765], orientation: [0.365411496, 0.062092953, -0.661641186, -0.651805066]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.21949, 0.09254, 0.09352], orientation: [0.226785901, 0.8272527, 0.169259252, -0.485358045]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.02426, 0.19522, -0.0968], orientation: [0.682166914, -0.63974684, 0.255429755, -0.245209957]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.04169, -0.16593, -0.17631], orientation: [0.68583225, 0.210101298, 0.591722996, 0.36790687]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.19476, -0.13727, -0.0514], orientation: [0.647977578, 0.564844657, -0.471717093, 0.196363328]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: t_shape
