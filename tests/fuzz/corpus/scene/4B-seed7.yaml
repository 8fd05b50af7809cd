object:
  mesh: objects/mug_small.obj
  collision: objects/mug_small_pieces.obj
  decomposition: objects/mug_small_primitives.yaml
  pose:
    position: [0, 0, 0]
    orientation: [1, 0, 0, 0]
obstacles:
- name: mug_small_1
  mesh: objects/mug_small.obj
  collision: objects/mug_small_pieces.obj
  decomposition: objects/mug_small_primitives.yaml
  pose:
    position: [0.10029, -0.11062, 0.16981]
    orientation: [0.690527536, -0.007890983, 0.137258906, -0.710119319]
- name: mug_small_2
  mesh: objects/mug_small.obj
  collision: objects/mug_small_pieces.obj
  decomposition: objects/mug_small_primitives.yaml
  pose:
    position: [-0.21962, -0.19778, -0.04815]
    orientation: [0.044317791, 0.236692272, 0.890034079, 0.387107273]
hand: ../hands/barrett/barrett.yaml
preshape: mug
