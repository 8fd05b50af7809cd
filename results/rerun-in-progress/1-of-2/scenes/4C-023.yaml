# Random clutter scene (SPEC section 6): object 'mug_large' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object C --seed 459598383
object:
  mesh: ../../../../scenes/objects/mug_large.obj
  collision: ../../../../scenes/objects/mug_large_pieces.obj
  decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.2243, -0.12708, 0.10334], orientation: [0.109111623, -0.989761608, 0.085389598, -0.034281628]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.11504, 0.14863, -0.02172], orientation: [0.32359515, 0.492142487, -0.21709868, 0.778427976]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.06344, -0.00142, -0.20097], orientation: [0.427911189, 0.103211517, -0.817521787, 0.37134556]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.09973, 0.06422, -0.04215], orientation: [0.846382616, 0.254127082, -0.45898947, 0.091567241]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.00539, -0.01878, 0.23455], orientation: [0.534807838, -0.215629222, 0.262645537, -0.77362907]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.24164, 0.07447, 0.15067], orientation: [0.214160545, -0.442429445, -0.318316222, 0.810596219]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.24683, -0.06718, 0.01595], orientation: [0.238606535, 0.109128956, -0.959331178, -0.104122444]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.05421, -0.21001, 0.10087], orientation: [0.159428891, -0.498388739, -0.517912464, -0.676725774]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.11006, -0.1898, -0.13604], orientation: [0.8977463, 0.136393669, 0.388437814, 0.156730383]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: mug
