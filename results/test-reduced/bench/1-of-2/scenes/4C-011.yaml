# Random clutter scene (SPEC section 6): object 'mug_large' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object C --seed 628449970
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
    pose: {position: [-0.0349, -0.06891, 0.24697], orientation: [0.821477804, 0.06523436, 0.286438993, 0.488744719]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.23132, 0.17263, -0.0074], orientation: [0.707049368, -0.573043861, -0.409662733, -0.062276555]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.18806, 0.2234, 0.03212], orientation: [0.168854604, 0.030457542, -0.055900125, 0.98358306]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.08783, -0.20459, 0.06155], orientation: [0.265752554, 0.380897291, 0.697098023, -0.546211663]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.21004, 0.00145, 0.20755], orientation: [0.440166261, 0.25052507, -0.795384745, 0.332947383]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.17943, 0.23988, -0.18054], orientation: [0.152646668, -0.142365052, 0.849703408, 0.484185198]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.21227, 0.00521, 0.03449], orientation: [0.239903061, 0.006303484, -0.159906265, -0.957515939]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.02589, -0.22537, -0.09883], orientation: [0.01120816, 0.59210883, -0.605578679, -0.531559944]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.05072, -0.22282, 0.22877], orientation: [0.264519438, -0.382418508, 0.359779865, 0.808915323]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: mug
