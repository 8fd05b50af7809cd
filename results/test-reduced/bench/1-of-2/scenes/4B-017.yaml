# Random clutter scene (SPEC section 6): object 'mug_small' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object B --seed 928153447
object:
  mesh: ../../../../../scenes/objects/mug_small.obj
  collision: ../../../../../scenes/objects/mug_small_pieces.obj
  decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.21178, -0.24491, -0.014], orientation: [0.104999139, 0.420571532, 0.544693323, 0.717916395]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.05345, -0.19297, 0.13795], orientation: [0.353732865, -0.723956926, -0.503201689, -0.312325933]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.17304, 0.16661, -0.0874], orientation: [0.335067138, 0.72082147, 0.584728211, -0.161985619]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.10365, 0.19043, 0.23653], orientation: [0.56333748, -0.760888093, 0.31785536, 0.051654273]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.13077, -0.08458, 0.20414], orientation: [0.333292548, -0.518680406, -0.285779997, -0.733632406]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.12711, 0.1591, -0.08831], orientation: [0.142504898, -0.658860188, -0.702084768, 0.229505088]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.24915, 0.127, 0.22346], orientation: [0.539009429, -0.139395227, -0.443446341, -0.702419496]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.21703, -0.23323, 0.24181], orientation: [0.02477814, 0.038939123, -0.759172693, 0.649250808]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.06338, -0.01568, 0.15731], orientation: [0.564575412, -0.170680112, 0.774425686, -0.228883728]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: mug
