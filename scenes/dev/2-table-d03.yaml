# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a table of mugs: boxes 1.2 and 1.4 cm from the T's faces, shifted -7.2 and +5.8 cm along x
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
    pose: {position: [-0.0722, -0.0866, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: box_back
    mesh: ../objects/box_big_1.obj
    collision: ../objects/box_big_1_pieces.obj
    decomposition: ../objects/box_big_1_primitives.yaml
    pose: {position: [0.0579, 0.0894, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: mug_large_on_front_box
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [-0.0965, -0.1301, 0.1185], orientation: [0.114773152, 0, 0, 0.993391727]}
  - name: mug_small_on_back_box
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [0.0626, 0.0936, 0.1050], orientation: [0.450368361, 0, 0, 0.892842841]}
  - name: mug_small_1
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.2739, 0.0942, -0.0955], orientation: [0.513139372, 0, 0, -0.858305298]}
  - name: mug_small_2
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [0.1842, -0.0286, -0.0955], orientation: [0.952101577, 0, 0, -0.305781927]}
  - name: mug_large_3
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [0.2221, 0.1288, -0.0820], orientation: [0.975064659, 0, 0, 0.221920954]}
  - name: mug_large_4
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [-0.2408, -0.0652, -0.0820], orientation: [0.940173464, 0, 0, 0.340696136]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
