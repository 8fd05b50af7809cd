# Scene 5 (paper Fig. 12; docs/two-handed.md): a large object for two hands, among clutter.
# Criterion, written and frozen before any two-handed run: a carton too large for one hand
# (0.26 x 0.36 x 0.24 m) on a table; clutter on every side within a hand's reach but none
# touching it: a tall box 15 cm off its right side (room for one palm and its wrist), a lamp
# behind its left corner, a can in front. Its left and right sides are the pair the preshape
# `carton` (0.32 m wide: 0.26 + 0.06) fits; its top is open.
object:
  primitive: {type: box, size: [0.26, 0.36, 0.24]}
  pose: {position: [0, 0, 0.122], orientation: [1, 0, 0, 0]}
obstacles:
  - name: tall_box
    primitive: {type: box, size: [0.12, 0.20, 0.30]}
    pose: {position: [0.34, 0.10, 0.152], orientation: [1, 0, 0, 0]}
  - name: lamp
    primitive: {type: cylinder, radius: 0.015, length: 0.45}
    pose: {position: [-0.25, 0.25, 0.227], orientation: [1, 0, 0, 0]}
  - name: can
    primitive: {type: cylinder, radius: 0.04, length: 0.12}
    pose: {position: [-0.12, -0.30, 0.062], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, 0], normal: [0, 0, 1]}
hand: ../hands/hrp3/hrp3_pair.yaml
preshape: carton
