# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a dish rack: rods r 3.9 mm every 3.8 cm, 4.6 cm from the T's faces, tops at z = 0.080
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: rod_0
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [-0.1337, -0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_1
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [-0.0952, -0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_2
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [-0.0568, -0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_3
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [-0.0184, -0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_4
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [0.0201, -0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_5
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [0.0585, -0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_6
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [0.0969, -0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_7
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [0.1353, -0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_8
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [-0.1337, 0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_9
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [-0.0952, 0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_10
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [-0.0568, 0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_11
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [-0.0184, 0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_12
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [0.0201, 0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_13
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [0.0585, 0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_14
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [0.0969, 0.0708, -0.0348], orientation: [1, 0, 0, 0]}
  - name: rod_15
    primitive: {type: cylinder, radius: 0.0039, length: 0.2305}
    pose: {position: [0.1353, 0.0708, -0.0348], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
