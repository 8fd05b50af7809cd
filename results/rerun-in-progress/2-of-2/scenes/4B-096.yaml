# Random clutter scene (SPEC section 6): object 'mug_small' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object B --seed 415821454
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
    pose: {position: [-0.09589, -0.20964, 0.05737], orientation: [0.060302807, -0.738097445, -0.492906139, -0.456748586]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.11036, 0.11552, -0.06245], orientation: [0.67845006, -0.269801403, 0.482736149, 0.483609894]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.22676, 0.22107, -0.09308], orientation: [0.269626652, 0.896831165, -0.350098629, -0.020646568]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.13078, -0.18228, -0.24805], orientation: [0.382349623, 0.134809427, -0.22326666, -0.886446379]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.16742, -0.06538, 0.23928], orientation: [0.971838203, -0.009371203, -0.115240677, 0.205334544]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.12384, -0.12108, 0.0349], orientation: [0.19010007, -0.838882455, -0.357069268, -0.364197376]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.02158, -0.13391, 0.2482], orientation: [0.14429785, -0.9722898, 0.064131573, 0.172388565]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.05202, -0.11491, -0.0818], orientation: [0.174941791, 0.032012811, 0.654249116, -0.735070502]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.03342, -0.01082, -0.23093], orientation: [0.507424358, -0.805638287, 0.23974502, 0.189709769]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: mug
