# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 968417322
object:
  mesh: ../../../../../scenes/objects/t_shape.obj
  collision: ../../../../../scenes/objects/t_shape_pieces.obj
  decomposition: ../../../../../scenes/objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.13787, -0.10451, 0.18112], orientation: [0.059927103, -0.778452589, -0.547077127, 0.301872366]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.12295, 0.13804, -0.16965], orientation: [0.385327553, 0.098394788, -0.68397673, -0.611569272]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.1895, -0.15613, -0.14784], orientation: [0.313634827, -0.906773724, 0.039779083, -0.278948443]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.23285, -0.21357, 0.19421], orientation: [0.811257222, -0.015956226, -0.06377123, -0.580982228]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.03437, -0.14024, 0.24933], orientation: [0.424029244, 0.735417081, 0.316821486, -0.423066262]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.04979, 0.12962, 0.15754], orientation: [0.548531, -0.13779764, 0.553685422, 0.611193918]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.14782, -0.01195, -0.22298], orientation: [0.3999261, 0.15151739, 0.079505047, 0.90043353]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.17481, 0.24168, 0.07995], orientation: [0.08861745, -0.151971145, 0.45643191, 0.872193574]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.18927, 0.18356, -0.08418], orientation: [0.558231228, -0.071215553, -0.367996581, 0.740192378]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: t_shape
