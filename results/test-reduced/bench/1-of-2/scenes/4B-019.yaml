# Random clutter scene (SPEC section 6): object 'mug_small' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object B --seed 164480116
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
    pose: {position: [0.22679, -0.07994, 0.14108], orientation: [0.291496288, -0.211902001, -0.450240896, -0.816952013]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.05936, 0.06223, -0.24371], orientation: [0.638592854, -0.571751362, 0.330094138, -0.395395255]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.14668, 0.14878, 0.11177], orientation: [0.581124822, 0.732129675, 0.254705612, 0.247800588]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.2367, 0.12231, 0.0442], orientation: [0.708507644, -0.439854405, 0.046228934, -0.549916272]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.10925, -0.23944, 0.02129], orientation: [0.959569619, -0.218367351, -0.145340137, 0.102069047]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.08104, 0.18001, 0.16176], orientation: [0.643251182, -0.412341946, -0.645136194, 0.001151964]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.04747, -0.12548, -0.18503], orientation: [0.338410234, 0.717533312, 0.446272031, -0.414084211]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.12765, -0.14564, -0.12166], orientation: [0.729904142, -0.361364066, 0.338820901, 0.471016297]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.23134, 0.1158, -0.17403], orientation: [0.39500243, -0.628901616, 0.669319676, -0.021610368]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: mug
