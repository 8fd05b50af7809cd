# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a dish rack: rods r 3.2 mm every 3.5 cm, 4.1 cm from the T's faces, tops at z = 0.087
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: rod_0
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [-0.1621, -0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_1
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [-0.1267, -0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_2
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [-0.0913, -0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_3
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [-0.0558, -0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_4
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [-0.0204, -0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_5
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [0.0150, -0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_6
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [0.0505, -0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_7
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [0.0859, -0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_8
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [0.1213, -0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_9
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [0.1568, -0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_10
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [-0.1621, 0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_11
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [-0.1267, 0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_12
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [-0.0913, 0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_13
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [-0.0558, 0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_14
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [-0.0204, 0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_15
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [0.0150, 0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_16
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [0.0505, 0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_17
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [0.0859, 0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_18
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [0.1213, 0.0663, -0.0313], orientation: [1, 0, 0, 0]}
  - name: rod_19
    primitive: {type: cylinder, radius: 0.0032, length: 0.2374}
    pose: {position: [0.1568, 0.0663, -0.0313], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
