# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 393663593
object:
  mesh: ../../../../../scenes/objects/t_shape.obj
  collision: ../../../../../scenes/objects/t_shape_pieces.obj
  decomposition: ../../../../../scenes/objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.13151, -0.17556, -0.08732], orientation: [0.57370897, 0.450945317, -0.465392157, -0.500915641]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.1236, 0.18304, 0.06552], orientation: [0.705354563, 0.178144358, 0.334775297, 0.59888649]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.17851, -0.00778, -0.04857], orientation: [0.515339702, 0.292938679, -0.226801105, 0.772769811]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.21478, -0.14296, 0.19175], orientation: [0.551535694, -0.651037378, 0.461564691, -0.242727722]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.0045, -0.16269, -0.22219], orientation: [0.23341615, 0.654465859, 0.692167239, -0.195181589]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.11418, 0.05873, -0.03227], orientation: [0.062366717, -0.911693864, 0.327018193, -0.240798241]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.1538, 0.21712, -0.11322], orientation: [0.342553773, 0.151184712, 0.539210851, -0.754355191]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.16337, 0.16938, -0.23177], orientation: [0.868636407, 0.442755635, 0.032729833, 0.219924983]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.18859, 0.17739, 0.24015], orientation: [0.717085301, 0.16727967, 0.173921682, -0.653878759]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: t_shape
