# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a shelf: ceiling 5.3 cm above the T, back wall 6.1 cm behind it, side walls 3.9 cm beyond its ends, front board to z = 0.039, 4.1 cm in front
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: ceiling
    primitive: {type: box, size: [0.4174, 0.2323, 0.0200]}
    pose: {position: [0.0000, -0.0097, 0.2134], orientation: [1, 0, 0, 0]}
  - name: back_wall
    primitive: {type: box, size: [0.3734, 0.0200, 0.3514]}
    pose: {position: [0.0000, 0.0964, 0.0257], orientation: [1, 0, 0, 0]}
  - name: left_wall
    primitive: {type: box, size: [0.0200, 0.2083, 0.3514]}
    pose: {position: [-0.1987, -0.0217, 0.0257], orientation: [1, 0, 0, 0]}
  - name: right_wall
    primitive: {type: box, size: [0.0200, 0.2083, 0.3514]}
    pose: {position: [0.1987, -0.0217, 0.0257], orientation: [1, 0, 0, 0]}
  - name: front_board
    primitive: {type: box, size: [0.3734, 0.0200, 0.1886]}
    pose: {position: [0.0000, -0.0759, -0.0557], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
