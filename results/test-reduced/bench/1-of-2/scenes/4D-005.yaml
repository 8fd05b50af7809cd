# Random clutter scene (SPEC section 6): object 'dog_statue' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object D --seed 115477843
object:
  mesh: ../../../../../scenes/objects/dog_statue.obj
  collision: ../../../../../scenes/objects/dog_statue_pieces.obj
  decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.10359, 0.09737, 0.08946], orientation: [0.501736432, -0.45352962, -0.137493741, 0.723648331]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.23302, -0.04265, -0.19324], orientation: [0.821680863, -0.387401058, -0.152159868, -0.389369175]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.11937, 0.11924, -0.12173], orientation: [0.244602527, -0.75834262, -0.546257624, -0.258241519]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.10812, -0.23871, 0.0852], orientation: [0.178828822, -0.626852237, 0.447209438, 0.612437951]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.22312, 0.16752, -0.02393], orientation: [0.728688423, -0.303219341, -0.608656207, -0.081294749]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.15028, 0.14999, -0.23375], orientation: [0.134098308, -0.076549245, -0.603778916, 0.782054267]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.21228, -0.14818, 0.03761], orientation: [0.092731125, -0.420201112, 0.531793816, 0.729402016]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.22319, 0.15198, -0.24738], orientation: [0.64082412, 0.092754803, 0.672276641, -0.358866424]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.24733, -0.24313, -0.00042], orientation: [0.915621442, 0.000849561, 0.066281836, 0.396539242]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: statue
