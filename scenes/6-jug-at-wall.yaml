# Scene 6 (paper Fig. 12; docs/two-handed.md): a large object against a wall, for two hands.
# Criterion, written and frozen before any two-handed run: a large jug (the pitcher at 3 x
# scale: 0.354 m across its body, 0.453 m tall, its handle out to the right) standing 1 cm in
# front of a wall, so that its back cannot be reached; a box 12 cm off its left side. The left
# and right sides are the pair the preshape `jug` (0.42 m wide: 0.354 + 0.06, rounded up) fits.
object:
  mesh: objects/pitcher.obj
  collision: objects/pitcher_pieces.obj
  decomposition: objects/pitcher_primitives.yaml
  scale: 3.0
  pose: {position: [0, 0, 0.2285], orientation: [1, 0, 0, 0]}
obstacles:
  - name: wall
    primitive: {type: box, size: [1.2, 0.02, 0.9]}
    pose: {position: [0, 0.197, 0.455], orientation: [1, 0, 0, 0]}
  - name: side_box
    primitive: {type: box, size: [0.15, 0.30, 0.35]}
    pose: {position: [-0.372, 0.03, 0.177], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, 0], normal: [0, 0, 1]}
hand: ../hands/hrp3/hrp3_pair.yaml
preshape: jug
