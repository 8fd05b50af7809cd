# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 7
object:
  mesh: objects/t_shape.obj
  collision: objects/t_shape_pieces.obj
  decomposition: objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: objects/mug_small.obj
    collision: objects/mug_small_pieces.obj
    decomposition: objects/mug_small_primitives.yaml
    pose: {position: [0.10029, -0.11062, 0.16981], orientation: [0.690527536, -0.007890983, 0.137258906, -0.710119319]}
  - name: mug_small_2
    mesh: objects/mug_small.obj
    collision: objects/mug_small_pieces.obj
    decomposition: objects/mug_small_primitives.yaml
    pose: {position: [-0.21962, -0.19778, -0.04815], orientation: [0.044317791, 0.236692272, 0.890034079, 0.387107273]}
  - name: mug_large_1
    mesh: objects/mug_large.obj
    collision: objects/mug_large_pieces.obj
    decomposition: objects/mug_large_primitives.yaml
    pose: {position: [0.21948, 0.19043, -0.02429], orientation: [0.732150895, -0.662075228, 0.027879701, -0.15758865]}
  - name: mug_large_2
    mesh: objects/mug_large.obj
    collision: objects/mug_large_pieces.obj
    decomposition: objects/mug_large_primitives.yaml
    pose: {position: [0.1248, -0.18562, -0.22954], orientation: [0.762204983, -0.571108523, -0.28872154, -0.097562753]}
  - name: box_big_1
    mesh: objects/box_big_1.obj
    collision: objects/box_big_1_pieces.obj
    decomposition: objects/box_big_1_primitives.yaml
    pose: {position: [-0.20621, -0.18146, 0.16173], orientation: [0.883534457, 0.061142252, -0.108815595, -0.45142846]}
  - name: box_big_2
    mesh: objects/box_big_2.obj
    collision: objects/box_big_2_pieces.obj
    decomposition: objects/box_big_2_primitives.yaml
    pose: {position: [-0.07282, 0.09407, 0.2101], orientation: [0.211927103, -0.084313847, 0.098088651, 0.968688131]}
  - name: pitcher
    mesh: objects/pitcher.obj
    collision: objects/pitcher_pieces.obj
    decomposition: objects/pitcher_primitives.yaml
    pose: {position: [0.0573, 0.16132, -0.19946], orientation: [0.62715396, -0.660823525, 0.22322754, -0.346640511]}
  - name: ketchup
    mesh: objects/ketchup.obj
    collision: objects/ketchup_pieces.obj
    decomposition: objects/ketchup_primitives.yaml
    pose: {position: [0.21812, -0.13406, -0.054], orientation: [0.244102471, 0.402957036, 0.38587189, -0.793185032]}
  - name: dog_statue
    mesh: objects/dog_statue.obj
    collision: objects/dog_statue_pieces.obj
    decomposition: objects/dog_statue_primitives.yaml
    pose: {position: [-0.09915, -0.12241, -0.23115], orientation: [0.198543524, -0.223917127, 0.950989963, 0.077843941]}
hand: ../hands/barrett/barrett.yaml
preshape: t_shape
