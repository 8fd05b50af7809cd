# Random clutter scene (SPEC section 6): object 'dog_statue' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object D --seed 564756653
object:
  mesh: ../../../../../scenes/objects/dog_statue.obj
  collision: ../../../../../scenes/objects/dog_statue_pieces.obj
  decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.20632, 0.14371, -0.18663], orientation: [0.197013363, -0.250497793, -0.832644407, 0.452923704]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.16793, 0.234, -0.18726], orientation: [0.223887496, -0.217407772, 0.918249122, 0.243776127]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.17877, 0.21898, 0.15551], orientation: [0.055436137, -0.665272537, 0.597318127, -0.444466357]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.15971, -0.18334, -0.16714], orientation: [0.090929075, -0.707860886, -0.620169143, 0.325661026]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.18752, 0.18298, 0.24744], orientation: [0.555344012, 0.612168011, -0.10851791, 0.552328904]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.01737, -0.24148, 0.05435], orientation: [0.32888079, -0.000424544, -0.66730284, 0.668239602]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.18197, 0.13286, -0.00204], orientation: [0.468104788, -0.252595353, -0.450743954, -0.716870548]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.11548, 0.23406, -0.2384], orientation: [0.701341059, 0.365141168, -0.610871821, -0.040351754]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.07792, 0.18541, -0.07823], orientation: [0.418651904, 0.68348053, -0.520057704, 0.295169329]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: statue
