# Random clutter scene (SPEC section 6): object 'mug_large' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object C --seed 822986663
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
    pose: {position: [0.07798, -0.18877, 0.19737], orientation: [0.046182554, -0.171843217, -0.481153544, 0.858387062]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.22173, 0.02391, 0.10412], orientation: [0.601892724, 0.78794713, -0.009699677, -0.129500519]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.10566, 0.1377, 0.24213], orientation: [0.36878167, -0.772988665, -0.220598948, 0.466716945]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.08887, -0.12382, 0.10886], orientation: [0.784874949, -0.027390647, -0.614987243, 0.070793765]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.23867, 0.13084, 0.10934], orientation: [0.149197581, 0.673665355, 0.502685812, 0.520789829]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.07297, 0.06852, 0.15163], orientation: [0.844294474, -0.36993516, -0.168652445, -0.349100517]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.23818, 0.20624, 0.05874], orientation: [0.836188565, 0.022699735, -0.542387277, -0.078034915]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.16797, 0.104, -0.17041], orientation: [0.214441653, -0.323612371, -0.718867704, 0.576644635]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.21225, 0.12922, -0.21728], orientation: [0.475178248, -0.242064792, 0.591405615, -0.60485508]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: mug
