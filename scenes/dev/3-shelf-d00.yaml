# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a shelf: ceiling 6.1 cm above the T, back wall 6.3 cm behind it, side walls 3.2 cm beyond its ends, front board to z = 0.037, 4.7 cm in front
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: ceiling
    primitive: {type: box, size: [0.4040, 0.2399, 0.0200]}
    pose: {position: [0.0000, -0.0116, 0.2208], orientation: [1, 0, 0, 0]}
  - name: back_wall
    primitive: {type: box, size: [0.3600, 0.0200, 0.3588]}
    pose: {position: [0.0000, 0.0983, 0.0294], orientation: [1, 0, 0, 0]}
  - name: left_wall
    primitive: {type: box, size: [0.0200, 0.2159, 0.3588]}
    pose: {position: [-0.1920, -0.0236, 0.0294], orientation: [1, 0, 0, 0]}
  - name: right_wall
    primitive: {type: box, size: [0.0200, 0.2159, 0.3588]}
    pose: {position: [0.1920, -0.0236, 0.0294], orientation: [1, 0, 0, 0]}
  - name: front_board
    primitive: {type: box, size: [0.3600, 0.0200, 0.1868]}
    pose: {position: [0.0000, -0.0815, -0.0566], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
