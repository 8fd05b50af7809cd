# Scene 3 (SPEC section 6): a cabinet shelf with a low ceiling. The T (object A) stands on the
# shelf 6 cm under the ceiling, 8 cm in front of the back wall, between side walls 4 cm beyond its
# cross-bar, behind a front board that rises to 3 cm above the shelf's middle (z = 0.03); the
# cabinet is open toward -y above the board. Approaches from above, the sides and the back are
# blocked; the way in is from the front, over the board, onto the cross-bar.
object:
  mesh: objects/t_shape.obj
  collision: objects/t_shape_pieces.obj
  decomposition: objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: ceiling
    primitive: {type: box, size: [0.42, 0.32, 0.02]}
    pose: {position: [0, 0.04, 0.22], orientation: [1, 0, 0, 0]}
  - name: back_wall
    primitive: {type: box, size: [0.376, 0.02, 0.356]}
    pose: {position: [0, 0.115, 0.03], orientation: [1, 0, 0, 0]}
  - name: left_wall
    primitive: {type: box, size: [0.02, 0.32, 0.356]}
    pose: {position: [-0.2, 0.04, 0.03], orientation: [1, 0, 0, 0]}
  - name: right_wall
    primitive: {type: box, size: [0.02, 0.32, 0.356]}
    pose: {position: [0.2, 0.04, 0.03], orientation: [1, 0, 0, 0]}
  - name: front_board
    primitive: {type: box, size: [0.376, 0.02, 0.178]}
    pose: {position: [0, -0.065, -0.059], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../hands/barrett/barrett.yaml
# Preshape: parallel vertical fingers, under the low ceiling (GA seeds 1-6, 16 validated each: 7 of 96 valid; t_shape, mug_wide and bottle 0).
preshape: box
