# Random clutter scene (SPEC section 6): object 'mug_small' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object B --seed 691664242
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
    pose: {position: [0.09963, 0.05151, -0.11764], orientation: [0.272573408, 0.921820756, -0.229485978, -0.152598873]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.20078, 0.01465, 0.04473], orientation: [0.400007909, -0.416542643, 0.493340487, -0.650462192]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.07305, 0.23322, -0.1145], orientation: [0.35705074, 0.43055776, -0.485948896, 0.67155674]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.0861, -0.13744, -0.1207], orientation: [0.257428744, 0.337229837, 0.878708942, -0.218808307]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.16967, -0.15321, 0.05211], orientation: [0.942131234, 0.263659053, -0.203269421, 0.039423141]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.23046, 0.19964, -0.22804], orientation: [0.136584953, -0.697068912, 0.345240066, 0.613391213]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.14519, -0.15256, -0.21367], orientation: [0.10164278, 0.00102404, -0.004656326, 0.994809537]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.19823, -0.02921, 0.24146], orientation: [0.408712732, 0.499747874, -0.756304618, 0.105873933]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.23812, 0.23856, -0.23436], orientation: [0.446122307, 0.188381986, -0.675191772, 0.556419973]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: mug
