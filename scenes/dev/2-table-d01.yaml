# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a table of mugs: boxes 1.7 and 1.1 cm from the T's faces, shifted -6.2 and +2.0 cm along x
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
    pose: {position: [-0.0625, -0.0921, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: box_back
    mesh: ../objects/box_big_1.obj
    collision: ../objects/box_big_1_pieces.obj
    decomposition: ../objects/box_big_1_primitives.yaml
    pose: {position: [0.0200, 0.0860, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: mug_small_on_front_box
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.0822, -0.1253, 0.1050], orientation: [0.718598626, 0, 0, -0.695425061]}
  - name: mug_large_on_back_box
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.0667, 0.1326, 0.1185], orientation: [0.977038132, 0, 0, -0.213064517]}
  - name: mug_large_1
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.2575, -0.0152, -0.0820], orientation: [0.999803565, 0, 0, 0.019819994]}
  - name: mug_small_2
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.2588, 0.0894, -0.0955], orientation: [0.118469780, 0, 0, 0.992957658]}
  - name: mug_small_3
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.2699, -0.0838, -0.0955], orientation: [0.857107310, 0, 0, -0.515137903]}
  - name: mug_large_4
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.2631, 0.1315, -0.0820], orientation: [0.342761609, 0, 0, -0.939422418]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
