# Dev variant 2 of scene 5 for the two-handed preshape choice (scripts/dev_two_handed_scenes.py, seed 2).
object:
  primitive: {type: box, size: [0.26, 0.36, 0.24]}
  pose: {position: [0, 0, 0.122], orientation: [0.996275503696, 0, 0, -0.086227146164]}
obstacles:
  - name: tall_box
    primitive: {type: box, size: [0.12, 0.20, 0.30]}
    pose: {position: [-0.3155, -0.0206, 0.152], orientation: [1, 0, 0, 0]}
  - name: lamp
    primitive: {type: cylinder, radius: 0.015, length: 0.45}
    pose: {position: [-0.1324, 0.2904, 0.227], orientation: [1, 0, 0, 0]}
  - name: can
    primitive: {type: cylinder, radius: 0.04, length: 0.12}
    pose: {position: [0.1769, -0.3424, 0.062], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, 0], normal: [0, 0, 1]}
hand: ../../hands/hrp3/hrp3_pair.yaml
preshape: carton
