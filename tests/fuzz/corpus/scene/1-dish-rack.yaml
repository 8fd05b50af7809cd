# Scene 1 (SPEC section 6): a dish rack. The T (object A: a 0.30 x 0.05 x 0.05 m cross-bar on a
# 0.25 m stem, 5 cm thick) stands in the rack like a plate, between two rows of thin vertical
# rods (3 mm radius, 24 cm tall, 4 cm apart along x, 4 cm from its faces), the end rods 1 cm
# beyond the cross-bar's ends. The rods block every approach to the faces, the stem and the ends
# of the cross-bar (within the palm's 6.7 cm cylinder); the way in is from above, onto the
# cross-bar, fingers down between the rod rows.
object:
  mesh: objects/t_shape.obj
  collision: objects/t_shape_pieces.obj
  decomposition: objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: rod_0
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [-0.16, -0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_1
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [-0.12, -0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_2
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [-0.08, -0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_3
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [-0.04, -0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_4
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [0.0, -0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_5
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [0.04, -0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_6
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [0.08, -0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_7
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [0.12, -0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_8
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [0.16, -0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_9
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [-0.16, 0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_10
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [-0.12, 0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_11
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [-0.08, 0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_12
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [-0.04, 0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_13
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [0.0, 0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_14
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [0.04, 0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_15
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [0.08, 0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_16
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [0.12, 0.065, -0.03], orientation: [1, 0, 0, 0]}
  - name: rod_17
    primitive: {type: cylinder, radius: 0.003, length: 0.24}
    pose: {position: [0.16, 0.065, -0.03], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../hands/barrett/barrett.yaml
# Preshape: the T's own preshape: F1 and F2 face each other across the cross-bar (GA seeds 1-6, 16 validated each: 41 of 96 valid; mug 26, bottle 0).
preshape: t_shape
