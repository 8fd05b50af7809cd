# Scene 2 (SPEC section 6): a table crowded with mugs. The T (object A) stands on the table
# among mugs: two boxes of crockery 1 cm from its faces, a mug on each box level with the
# cross-bar, and four mugs around the stem on the table, handles every way. The faces, the stem
# and most of the cross-bar are walled in; the ways in are from above and over one end.
object:
  mesh: objects/t_shape.obj
  collision: objects/t_shape_pieces.obj
  decomposition: objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: box_front
    mesh: objects/box_big_1.obj
    collision: objects/box_big_1_pieces.obj
    decomposition: objects/box_big_1_primitives.yaml
    pose: {position: [-0.06, -0.086, -0.05], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: box_back
    mesh: objects/box_big_1.obj
    collision: objects/box_big_1_pieces.obj
    decomposition: objects/box_big_1_primitives.yaml
    pose: {position: [0.06, 0.086, -0.05], orientation: [1.000000000, 0, 0, 0.000000000]}
  - name: mug_small_on_front_box
    mesh: objects/mug_small.obj
    collision: objects/mug_small_pieces.obj
    decomposition: objects/mug_small_primitives.yaml
    pose: {position: [-0.1, -0.1, 0.108], orientation: [-0.173648178, 0, 0, 0.984807753]}
  - name: mug_large_on_back_box
    mesh: objects/mug_large.obj
    collision: objects/mug_large_pieces.obj
    decomposition: objects/mug_large_primitives.yaml
    pose: {position: [0.1, 0.1, 0.122], orientation: [0.984807753, 0, 0, 0.173648178]}
  - name: mug_small_1
    mesh: objects/mug_small.obj
    collision: objects/mug_small_pieces.obj
    decomposition: objects/mug_small_primitives.yaml
    pose: {position: [0.11, -0.1, -0.096], orientation: [-0.866025404, 0, 0, 0.500000000]}
  - name: mug_large_2
    mesh: objects/mug_large.obj
    collision: objects/mug_large_pieces.obj
    decomposition: objects/mug_large_primitives.yaml
    pose: {position: [-0.12, 0.1, -0.082], orientation: [0.422618262, 0, 0, 0.906307787]}
  - name: mug_small_3
    mesh: objects/mug_small.obj
    collision: objects/mug_small_pieces.obj
    decomposition: objects/mug_small_primitives.yaml
    pose: {position: [0.235, 0.09, -0.096], orientation: [0.707106781, 0, 0, 0.707106781]}
  - name: mug_large_4
    mesh: objects/mug_large.obj
    collision: objects/mug_large_pieces.obj
    decomposition: objects/mug_large_primitives.yaml
    pose: {position: [-0.24, -0.07, -0.082], orientation: [-0.573576436, 0, 0, 0.819152044]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../hands/barrett/barrett.yaml
# Preshape: a pinch (GA seeds 1-6, 16 validated each: 30 of 96 valid; t_shape 2, bottle 0).
preshape: mug
