# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a table of mugs: boxes 1.7 and 1.0 cm from the T's faces, shifted -1.8 and -2.8 cm along x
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
    pose: {position: [-0.0177, -0.0919, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: box_back
    mesh: ../objects/box_big_1.obj
    collision: ../objects/box_big_1_pieces.obj
    decomposition: ../objects/box_big_1_primitives.yaml
    pose: {position: [-0.0281, 0.0854, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: mug_small_on_front_box
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.0367, -0.1067, 0.1050], orientation: [0.853113702, 0, 0, -0.521725034]}
  - name: mug_large_on_back_box
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.0138, 0.1324, 0.1185], orientation: [0.547369384, 0, 0, 0.836891127]}
  - name: mug_large_1
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.2365, 0.0844, -0.0820], orientation: [0.410314916, 0, 0, -0.911943896]}
  - name: mug_small_2
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.1860, -0.0985, -0.0955], orientation: [0.831919303, 0, 0, 0.554896633]}
  - name: mug_large_3
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.2278, -0.0883, -0.0820], orientation: [0.961259707, 0, 0, -0.275644294]}
  - name: mug_large_4
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [-0.2246, 0.0419, -0.0820], orientation: [0.555400413, 0, 0, -0.831583058]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
