# Random clutter scene (SPEC section 6): object 'mug_large' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object C --seed 807432399
object:
  mesh: ../../../../../scenes/objects/mug_large.obj
  collision: ../../../../../scenes/objects/mug_large_pieces.obj
  decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.18145, 0.07561, -0.13004], orientation: [0.547581326, -0.539711876, -0.614952605, -0.175211519]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.13665, -0.08847, 0.05342], orientation: [0.295569283, 0.869027578, 0.001962096, 0.396769477]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.13139, 0.23967, -0.01839], orientation: [0.397454947, 0.39556735, 0.732299143, 0.386385821]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.0239, -0.17843, 0.23225], orientation: [0.439520502, 0.373747289, -0.713746315, 0.397115713]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.16685, 0.20769, -0.05955], orientation: [0.64789301, 0.408257056, -0.39341569, 0.508709071]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.20432, -0.23896, 0.06163], orientation: [0.641970565, 0.175371935, -0.515763112, 0.539543224]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.24101, 0.15925, 0.13804], orientation: [0.760836782, -0.234987543, -0.314303689, 0.516837921]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.015, 0.05513, -0.17303], orientation: [0.093827507, 0.469249157, -0.847247436, 0.230593602]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.12466, -0.17613, -0.09343], orientation: [0.009498655, 0.464332677, 0.80987692, 0.35833548]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: mug
