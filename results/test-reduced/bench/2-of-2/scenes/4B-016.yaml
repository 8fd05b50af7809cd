# Random clutter scene (SPEC section 6): object 'mug_small' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object B --seed 439366698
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
    pose: {position: [-0.19664, -0.20741, 0.20797], orientation: [0.318536946, 0.407810004, -0.633066835, 0.575718331]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.0967, 0.1516, -0.02548], orientation: [0.526793321, 0.080587791, -0.372818071, -0.759605879]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.1201, -0.11353, -0.11554], orientation: [0.597243575, -0.373153048, 0.185466497, -0.685316783]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.08704, 0.09034, -0.19807], orientation: [0.167044133, 0.064564097, -0.591758346, 0.785970607]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.23289, 0.07106, 0.07283], orientation: [0.464755165, -0.27521461, 0.7459189, 0.389698024]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.13554, -0.08092, -0.14616], orientation: [0.154090974, -0.98254799, 0.104039502, -0.005585813]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.1425, -0.07072, 0.10201], orientation: [0.304483072, -0.870917267, 0.384629501, 0.02921164]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.13615, 0.08767, -0.14176], orientation: [0.640929345, -0.529218291, 0.485227084, -0.271463168]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.04256, 0.03312, 0.22375], orientation: [0.109458487, -0.666218024, -0.690227437, 0.26030457]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: mug
