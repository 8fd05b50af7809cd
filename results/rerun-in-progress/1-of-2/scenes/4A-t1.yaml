# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 165069670
object:
  mesh: ../../../../scenes/objects/t_shape.obj
  collision: ../../../../scenes/objects/t_shape_pieces.obj
  decomposition: ../../../../scenes/objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.13999, -0.21482, 0.16765], orientation: [0.286563104, 0.258054766, -0.891998792, -0.235854787]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.24945, 0.15477, 0.1831], orientation: [0.634916431, 0.565185386, -0.194963398, 0.489321856]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.02636, 0.13483, 0.02701], orientation: [0.629957461, 0.345669079, -0.675763217, 0.164348896]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.00341, 0.14516, -0.20921], orientation: [0.723987731, 0.300404208, 0.592542337, -0.185721986]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.18587, 0.03362, -0.13883], orientation: [0.161766253, -0.955777033, 0.048217682, 0.240825658]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.0507, -0.24384, 0.16648], orientation: [0.224429458, 0.78449353, -0.525202405, 0.241585913]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.15751, -0.22488, -0.12627], orientation: [0.204277526, -0.6335127, -0.652485934, -0.362207754]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.08481, 0.10015, -0.0784], orientation: [0.31923795, 0.913301861, 0.164313717, -0.192270239]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.2137, 0.24737, 0.07945], orientation: [0.326593504, -0.136031791, -0.934892459, 0.02842752]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: t_shape
