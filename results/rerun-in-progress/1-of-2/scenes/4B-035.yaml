# Random clutter scene (SPEC section 6): object 'mug_small' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object B --seed 932702363
object:
  mesh: ../../../../scenes/objects/mug_small.obj
  collision: ../../../../scenes/objects/mug_small_pieces.obj
  decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.17361, -0.14137, 0.15113], orientation: [0.049367281, -0.937859481, -0.266193131, 0.217079898]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.0687, 0.10533, -0.16689], orientation: [0.399670089, 0.356150603, 0.838555324, -0.101220239]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.23073, 0.17988, -0.19064], orientation: [0.883120272, 0.168014556, 0.343386504, 0.271947427]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.01603, 0.24902, -0.04259], orientation: [0.226877517, 0.948830114, 0.184769437, -0.118778207]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.17136, -0.07366, 0.12485], orientation: [0.47783327, 0.838452609, 0.244149745, -0.095202361]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.21173, 0.19448, 0.07772], orientation: [0.030702472, 0.762736371, 0.596480474, -0.247995222]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.18691, -0.10628, -0.16371], orientation: [0.555397471, 0.722165124, -0.411928703, -0.018053424]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.03984, -0.22645, -0.11945], orientation: [0.548368795, -0.672338777, -0.336651706, -0.365947896]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.12348, 0.24004, 0.11149], orientation: [0.374050492, 0.253809313, -0.704828443, -0.546702778]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: mug
