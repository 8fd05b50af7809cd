# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a shelf: ceiling 5.6 cm above the T, back wall 7.1 cm behind it, side walls 3.0 cm beyond its ends, front board to z = 0.049, 4.9 cm in front
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: ceiling
    primitive: {type: box, size: [0.4004, 0.2505, 0.0200]}
    pose: {position: [0.0000, -0.0089, 0.2158], orientation: [1, 0, 0, 0]}
  - name: back_wall
    primitive: {type: box, size: [0.3564, 0.0200, 0.3538]}
    pose: {position: [0.0000, 0.1063, 0.0269], orientation: [1, 0, 0, 0]}
  - name: left_wall
    primitive: {type: box, size: [0.0200, 0.2265, 0.3538]}
    pose: {position: [-0.1902, -0.0209, 0.0269], orientation: [1, 0, 0, 0]}
  - name: right_wall
    primitive: {type: box, size: [0.0200, 0.2265, 0.3538]}
    pose: {position: [0.1902, -0.0209, 0.0269], orientation: [1, 0, 0, 0]}
  - name: front_board
    primitive: {type: box, size: [0.3564, 0.0200, 0.1986]}
    pose: {position: [0.0000, -0.0842, -0.0507], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
