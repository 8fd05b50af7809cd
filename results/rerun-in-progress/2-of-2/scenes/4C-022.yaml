# Random clutter scene (SPEC section 6): object 'mug_large' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object C --seed 358607116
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
    pose: {position: [0.08224, 0.11267, -0.14339], orientation: [0.146189051, -0.567381533, -0.368427224, 0.721781365]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.11751, -0.04175, 0.01878], orientation: [0.053658975, -0.02543338, -0.497472315, 0.865445061]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.17664, -0.14844, 0.1603], orientation: [0.858769026, -0.494019345, -0.08155191, 0.108673515]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.24786, -0.05399, 0.19751], orientation: [0.825860641, 0.494917414, -0.19706997, -0.184863142]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.02139, 0.16075, 0.225], orientation: [0.246427424, -0.598187118, -0.761657819, 0.03637395]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.15608, 0.02238, -0.21739], orientation: [0.41009291, -0.830930503, 0.260464457, 0.271176273]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.20092, -0.11411, -0.24715], orientation: [0.169545807, -0.050083503, 0.233166972, 0.95623168]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.0864, 0.10942, -0.16625], orientation: [0.260793871, -0.325714142, -0.908566954, -0.020073479]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.23357, 0.23142, -0.15257], orientation: [0.26859677, 0.705586883, 0.056843474, -0.653277694]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: mug
