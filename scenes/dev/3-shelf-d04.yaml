# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a shelf: ceiling 5.1 cm above the T, back wall 6.7 cm behind it, side walls 4.4 cm beyond its ends, front board to z = 0.028, 3.5 cm in front
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: ceiling
    primitive: {type: box, size: [0.4279, 0.2323, 0.0200]}
    pose: {position: [0.0000, -0.0039, 0.2113], orientation: [1, 0, 0, 0]}
  - name: back_wall
    primitive: {type: box, size: [0.3839, 0.0200, 0.3493]}
    pose: {position: [0.0000, 0.1022, 0.0246], orientation: [1, 0, 0, 0]}
  - name: left_wall
    primitive: {type: box, size: [0.0200, 0.2083, 0.3493]}
    pose: {position: [-0.2039, -0.0159, 0.0246], orientation: [1, 0, 0, 0]}
  - name: right_wall
    primitive: {type: box, size: [0.0200, 0.2083, 0.3493]}
    pose: {position: [0.2039, -0.0159, 0.0246], orientation: [1, 0, 0, 0]}
  - name: front_board
    primitive: {type: box, size: [0.3839, 0.0200, 0.1778]}
    pose: {position: [0.0000, -0.0700, -0.0611], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
