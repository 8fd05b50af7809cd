# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a table of mugs: boxes 2.0 and 1.8 cm from the T's faces, shifted -6.1 and -2.7 cm along x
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
    pose: {position: [-0.0607, -0.0949, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: box_back
    mesh: ../objects/box_big_1.obj
    collision: ../objects/box_big_1_pieces.obj
    decomposition: ../objects/box_big_1_primitives.yaml
    pose: {position: [-0.0268, 0.0933, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: mug_small_on_front_box
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.0192, -0.1056, 0.1050], orientation: [0.444762880, 0, 0, 0.895648357]}
  - name: mug_small_on_back_box
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.0510, 0.1231, 0.1050], orientation: [0.963986497, 0, 0, -0.265951187]}
  - name: mug_large_1
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.1334, -0.1158, -0.0820], orientation: [0.870558408, 0, 0, 0.492065095]}
  - name: mug_large_2
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.2700, 0.0757, -0.0820], orientation: [0.992264613, 0, 0, 0.124140799]}
  - name: mug_large_3
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [-0.2791, 0.0112, -0.0820], orientation: [0.621694895, 0, 0, 0.783259508]}
  - name: mug_small_4
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.2334, -0.1353, -0.0955], orientation: [0.045725561, 0, 0, -0.998954040]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
