# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a table of mugs: boxes 1.0 and 1.6 cm from the T's faces, shifted -0.2 and -2.5 cm along x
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
    pose: {position: [-0.0020, -0.0851, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: box_back
    mesh: ../objects/box_big_1.obj
    collision: ../objects/box_big_1_pieces.obj
    decomposition: ../objects/box_big_1_primitives.yaml
    pose: {position: [-0.0254, 0.0907, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: mug_large_on_front_box
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.0446, -0.1329, 0.1185], orientation: [0.317055771, 0, 0, 0.948406895]}
  - name: mug_small_on_back_box
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.0131, 0.1360, 0.1050], orientation: [0.948345945, 0, 0, -0.317238030]}
  - name: mug_large_1
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [-0.2242, -0.0460, -0.0820], orientation: [0.094393928, 0, 0, 0.995534925]}
  - name: mug_large_2
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.1593, -0.0108, -0.0820], orientation: [0.995900288, 0, 0, -0.090457812]}
  - name: mug_small_3
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [0.1764, -0.1274, -0.0955], orientation: [0.998315682, 0, 0, 0.058015509]}
  - name: mug_large_4
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [-0.2683, 0.1006, -0.0820], orientation: [0.994443684, 0, 0, -0.105269934]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
