# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a table of mugs: boxes 0.8 and 1.3 cm from the T's faces, shifted +7.3 and -7.2 cm along x
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: box_front
    mesh: ../objects/box_big_1.obj
    collision: ../objects/box_big_1_pieces.obj
    decomposition: ../objects/box_big_1_primitives.yaml
    pose: {position: [0.0728, -0.0830, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: box_back
    mesh: ../objects/box_big_1.obj
    collision: ../objects/box_big_1_pieces.obj
    decomposition: ../objects/box_big_1_primitives.yaml
    pose: {position: [-0.0719, 0.0881, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: mug_large_on_front_box
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.0762, -0.0984, 0.1185], orientation: [0.168507079, 0, 0, 0.985700444]}
  - name: mug_large_on_back_box
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [-0.0489, 0.1060, 0.1185], orientation: [0.495705867, 0, 0, 0.868490468]}
  - name: mug_large_1
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.2773, 0.0517, -0.0820], orientation: [0.533282492, 0, 0, -0.845937222]}
  - name: mug_large_2
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.1604, 0.0495, -0.0820], orientation: [0.270511333, 0, 0, -0.962716790]}
  - name: mug_small_3
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.1969, -0.0682, -0.0955], orientation: [0.958268785, 0, 0, -0.285868738]}
  - name: mug_large_4
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [-0.2486, 0.0484, -0.0820], orientation: [0.334646523, 0, 0, 0.942343730]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
