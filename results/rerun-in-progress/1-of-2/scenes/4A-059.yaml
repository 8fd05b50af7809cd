# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 336086703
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
    pose: {position: [0.02164, 0.16386, -0.13784], orientation: [0.562838318, -0.42288977, -0.609490034, 0.364553383]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.04646, 0.21096, 0.03856], orientation: [0.233906466, -0.608782038, 0.420353278, -0.630852849]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.11659, 0.22546, 0.18136], orientation: [0.297383473, 0.275298707, 0.636137042, 0.656584614]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.20186, -0.04326, -0.05196], orientation: [0.484119297, -0.414220283, 0.75697421, -0.145052094]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.20912, -0.16575, -0.24463], orientation: [0.583992185, 0.764620258, 0.250908429, 0.10655491]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.19864, 0.2021, -0.24241], orientation: [0.769315702, 0.154819591, 0.618573699, -0.039380485]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.20474, 0.20532, 0.12365], orientation: [0.308936106, -0.46803591, 0.704178041, -0.435470041]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.07937, 0.03977, -0.17712], orientation: [0.065760188, -0.24776944, -0.335539888, -0.906476081]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.12981, 0.03579, -0.19991], orientation: [0.011640909, 0.355569543, -0.620185313, -0.699145884]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: t_shape
