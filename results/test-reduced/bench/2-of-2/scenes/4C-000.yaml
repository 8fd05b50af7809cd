# Random clutter scene (SPEC section 6): object 'mug_large' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object C --seed 124741739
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
    pose: {position: [0.17236, -0.09074, -0.10385], orientation: [0.288199217, 0.676502115, -0.279936047, -0.617188714]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.05901, -0.1577, -0.2419], orientation: [0.493793997, 0.75804572, 0.420702746, -0.067404561]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.21201, 0.21896, -0.19923], orientation: [0.47768103, -0.141209951, -0.619721913, 0.606486055]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.22113, 0.09311, -0.12606], orientation: [0.026560874, -0.421844504, 0.845442293, -0.326449173]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.10317, 0.17568, 0.22989], orientation: [0.794164396, -0.181070472, 0.340729771, -0.469488678]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.16483, -0.19561, 0.24708], orientation: [0.598184536, 0.746797733, 0.253805383, -0.141602381]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.12551, 0.20854, 0.03361], orientation: [0.453222428, 0.428242258, 0.165593396, 0.764052895]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.08427, 0.14663, -0.15508], orientation: [0.600168425, 0.312959421, -0.558503223, -0.479508511]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.06639, -0.10722, 0.12471], orientation: [0.94161707, -0.039479788, 0.130525736, 0.307833838]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: mug
