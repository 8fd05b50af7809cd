# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a shelf: ceiling 6.4 cm above the T, back wall 6.5 cm behind it, side walls 3.4 cm beyond its ends, front board to z = 0.025, 4.4 cm in front
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: ceiling
    primitive: {type: box, size: [0.4084, 0.2396, 0.0200]}
    pose: {position: [0.0000, -0.0096, 0.2239], orientation: [1, 0, 0, 0]}
  - name: back_wall
    primitive: {type: box, size: [0.3644, 0.0200, 0.3619]}
    pose: {position: [0.0000, 0.1002, 0.0310], orientation: [1, 0, 0, 0]}
  - name: left_wall
    primitive: {type: box, size: [0.0200, 0.2156, 0.3619]}
    pose: {position: [-0.1942, -0.0216, 0.0310], orientation: [1, 0, 0, 0]}
  - name: right_wall
    primitive: {type: box, size: [0.0200, 0.2156, 0.3619]}
    pose: {position: [0.1942, -0.0216, 0.0310], orientation: [1, 0, 0, 0]}
  - name: front_board
    primitive: {type: box, size: [0.3644, 0.0200, 0.1753]}
    pose: {position: [0.0000, -0.0794, -0.0624], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
