# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 359640771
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
    pose: {position: [-0.16003, 0.01766, -0.15083], orientation: [0.468923717, -0.450974006, 0.399117634, 0.646094504]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.137, 0.07112, 0.24653], orientation: [0.115631243, -0.248703592, -0.674434, -0.68550326]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.18425, 0.22148, 0.15844], orientation: [0.957725182, -0.027548356, 0.202129847, 0.20284745]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.01128, -0.24407, 0.22258], orientation: [0.352747116, 0.192872473, -0.89186481, 0.207236198]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.18111, 0.23167, -0.0368], orientation: [0.369900021, 0.195428132, -0.60061338, 0.681355551]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.19949, 0.02223, 0.22461], orientation: [0.38824096, -0.01442726, -0.917037249, -0.090019412]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.20938, 0.20418, -0.16826], orientation: [0.118977559, 0.284452226, -0.152334436, -0.939002391]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.08719, 0.11456, 0.10243], orientation: [0.807014754, 0.513472812, -0.046762219, -0.287899554]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.03549, -0.1623, -0.04627], orientation: [0.365400475, -0.159424707, -0.726643965, 0.559513005]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: t_shape
