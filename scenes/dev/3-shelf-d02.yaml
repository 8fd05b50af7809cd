# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a shelf: ceiling 6.0 cm above the T, back wall 7.4 cm behind it, side walls 4.2 cm beyond its ends, front board to z = 0.035, 3.6 cm in front
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: ceiling
    primitive: {type: box, size: [0.4243, 0.2395, 0.0200]}
    pose: {position: [0.0000, -0.0008, 0.2205], orientation: [1, 0, 0, 0]}
  - name: back_wall
    primitive: {type: box, size: [0.3803, 0.0200, 0.3585]}
    pose: {position: [0.0000, 0.1090, 0.0292], orientation: [1, 0, 0, 0]}
  - name: left_wall
    primitive: {type: box, size: [0.0200, 0.2155, 0.3585]}
    pose: {position: [-0.2021, -0.0128, 0.0292], orientation: [1, 0, 0, 0]}
  - name: right_wall
    primitive: {type: box, size: [0.0200, 0.2155, 0.3585]}
    pose: {position: [0.2021, -0.0128, 0.0292], orientation: [1, 0, 0, 0]}
  - name: front_board
    primitive: {type: box, size: [0.3803, 0.0200, 0.1849]}
    pose: {position: [0.0000, -0.0706, -0.0576], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
