# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 796757837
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
    pose: {position: [0.2144, -0.16481, 0.21438], orientation: [0.552188579, -0.683657116, -0.266358037, 0.395921857]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.19613, -0.16222, 0.00023], orientation: [0.132794216, -0.643162041, 0.239263105, 0.715165332]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.1109, 0.15695, 0.00309], orientation: [0.08532678, 0.091768114, -0.30162826, 0.945155197]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.15391, 0.09508, -0.03832], orientation: [0.012724286, -0.245681925, -0.569071138, -0.784625085]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.02239, 0.24626, 0.22714], orientation: [0.139027661, -0.298802604, -0.352475096, 0.875870778]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.09998, -0.24406, -0.13484], orientation: [0.655649715, 0.028955663, 0.322080692, 0.682311548]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.04422, 0.20313, -0.0162], orientation: [0.961947664, -0.082879939, -0.153199183, 0.210517498]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.20741, 0.22239, 0.09069], orientation: [0.250692274, 0.602631114, 0.72534334, -0.218783368]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.05711, -0.23629, -0.12447], orientation: [0.558918084, -0.79963474, -0.217239146, 0.031654566]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: t_shape
