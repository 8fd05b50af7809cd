# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a table of mugs: boxes 1.1 and 1.5 cm from the T's faces, shifted +7.7 and +0.7 cm along x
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
    pose: {position: [0.0768, -0.0856, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: box_back
    mesh: ../objects/box_big_1.obj
    collision: ../objects/box_big_1_pieces.obj
    decomposition: ../objects/box_big_1_primitives.yaml
    pose: {position: [0.0069, 0.0904, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: mug_small_on_front_box
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [0.0920, -0.1097, 0.1050], orientation: [0.991471250, 0, 0, 0.130325590]}
  - name: mug_small_on_back_box
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.0317, 0.1157, 0.1050], orientation: [0.280464324, 0, 0, -0.959864450]}
  - name: mug_small_1
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [0.2468, -0.0307, -0.0955], orientation: [0.821360054, 0, 0, -0.570410081]}
  - name: mug_small_2
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.2680, -0.1372, -0.0955], orientation: [0.705486077, 0, 0, 0.708723779]}
  - name: mug_small_3
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.2201, 0.0040, -0.0955], orientation: [0.250646144, 0, 0, 0.968078773]}
  - name: mug_small_4
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [0.2483, 0.1363, -0.0955], orientation: [0.601510380, 0, 0, -0.798864984]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
