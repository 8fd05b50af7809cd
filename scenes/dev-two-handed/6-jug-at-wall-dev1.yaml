# Dev variant 1 of scene 6 for the two-handed preshape choice (scripts/dev_two_handed_scenes.py, seed 101).
object:
  mesh: ../objects/pitcher.obj
  collision: ../objects/pitcher_pieces.obj
  decomposition: ../objects/pitcher_primitives.yaml
  scale: 3.0
  pose: {position: [0, 0, 0.2285], orientation: [1, 0, 0, 0]}
obstacles:
  - name: wall
    primitive: {type: box, size: [1.2, 0.02, 0.9]}
    pose: {position: [0, 0.2007, 0.455], orientation: [1, 0, 0, 0]}
  - name: side_box
    primitive: {type: box, size: [0.15, 0.30, 0.35]}
    pose: {position: [-0.3883, 0.03, 0.177], orientation: [1, 0, 0, 0]}
  - name: can
    primitive: {type: cylinder, radius: 0.04, length: 0.12}
    pose: {position: [0.4524, -0.05, 0.062], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, 0], normal: [0, 0, 1]}
hand: ../../hands/hrp3/hrp3_pair.yaml
preshape: jug
