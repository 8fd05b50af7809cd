# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a shelf: ceiling 6.2 cm above the T, back wall 7.3 cm behind it, side walls 4.5 cm beyond its ends, front board to z = 0.044, 4.1 cm in front
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: ceiling
    primitive: {type: box, size: [0.4298, 0.2438, 0.0200]}
    pose: {position: [0.0000, -0.0042, 0.2216], orientation: [1, 0, 0, 0]}
  - name: back_wall
    primitive: {type: box, size: [0.3858, 0.0200, 0.3596]}
    pose: {position: [0.0000, 0.1077, 0.0298], orientation: [1, 0, 0, 0]}
  - name: left_wall
    primitive: {type: box, size: [0.0200, 0.2198, 0.3596]}
    pose: {position: [-0.2049, -0.0162, 0.0298], orientation: [1, 0, 0, 0]}
  - name: right_wall
    primitive: {type: box, size: [0.0200, 0.2198, 0.3596]}
    pose: {position: [0.2049, -0.0162, 0.0298], orientation: [1, 0, 0, 0]}
  - name: front_board
    primitive: {type: box, size: [0.3858, 0.0200, 0.1941]}
    pose: {position: [0.0000, -0.0761, -0.0530], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
