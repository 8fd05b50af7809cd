# Dev scene (scripts/dev_handmade_scenes.py --seed 1): a dish rack: rods r 3.5 mm every 4.8 cm, 3.5 cm from the T's faces, tops at z = 0.083
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: rod_0
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [-0.1435, -0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_1
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [-0.0960, -0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_2
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [-0.0484, -0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_3
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [-0.0008, -0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_4
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [0.0467, -0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_5
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [0.0943, -0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_6
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [0.1418, -0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_7
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [-0.1435, 0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_8
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [-0.0960, 0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_9
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [-0.0484, 0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_10
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [-0.0008, 0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_11
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [0.0467, 0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_12
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [0.0943, 0.0603, -0.0336], orientation: [1, 0, 0, 0]}
  - name: rod_13
    primitive: {type: cylinder, radius: 0.0035, length: 0.2328}
    pose: {position: [0.1418, 0.0603, -0.0336], orientation: [1, 0, 0, 0]}
support_plane: {point: [0, 0, -0.152], normal: [0, 0, 1]}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
