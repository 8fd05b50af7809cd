# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a table of mugs: boxes 2.0 and 0.9 cm from the T's faces, shifted -5.2 and -6.5 cm along x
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
    pose: {position: [-0.0516, -0.0947, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: box_back
    mesh: ../objects/box_big_1.obj
    collision: ../objects/box_big_1_pieces.obj
    decomposition: ../objects/box_big_1_primitives.yaml
    pose: {position: [-0.0645, 0.0839, -0.0500], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: mug_large_on_front_box
    mesh: ../objects/mug_large.obj
    collision: ../objects/mug_large_pieces.obj
    decomposition: ../objects/mug_large_primitives.yaml
    pose: {position: [-0.0954, -0.1355, 0.1185], orientation: [0.554117554, 0, 0, 0.832438428]}
  - name: mug_small_on_back_box
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.0274, 0.1102, 0.1050], orientation: [0.312714024, 0, 0, 0.949847324]}
  - name: mug_small_1
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.2662, 0.0069, -0.0955], orientation: [0.280127042, 0, 0, -0.959962937]}
  - name: mug_small_2
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.2320, -0.1304, -0.0955], orientation: [0.934593161, 0, 0, -0.355718461]}
  - name: mug_small_3
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [0.1719, 0.0996, -0.0955], orientation: [0.815875335, 0, 0, -0.578227842]}
  - name: mug_small_4
    mesh: ../objects/mug_small.obj
    collision: ../objects/mug_small_pieces.obj
    decomposition: ../objects/mug_small_primitives.yaml
    pose: {position: [-0.2630, 0.1343, -0.0955], orientation: [0.027837319, 0, 0, 0.999612467]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
