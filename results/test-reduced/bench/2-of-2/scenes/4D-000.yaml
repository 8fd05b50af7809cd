# Random clutter scene (SPEC section 6): object 'dog_statue' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object D --seed 255241624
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
    pose: {position: [-0.00736, -0.0143, -0.20015], orientation: [0.783144851, -0.404180982, 0.351529953, 0.315829966]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.16969, 0.1748, -0.23405], orientation: [0.690436087, 0.665498172, -0.174346752, -0.223636764]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.18718, 0.14505, 0.14734], orientation: [0.22155008, -0.290054525, 0.897668877, -0.246930197]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.09986, -0.23765, -0.04174], orientation: [0.335900687, 0.403788907, -0.844282944, 0.106355802]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.15689, 0.02835, 0.13983], orientation: [0.005586363, 0.213420436, -0.45345565, 0.86533143]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.21134, -0.15505, 0.02318], orientation: [0.109235841, -0.185165287, -0.916480943, 0.337407807]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.09652, -0.07292, 0.17223], orientation: [0.596327906, 0.152330261, 0.767078141, 0.181051499]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.19167, -0.15589, -0.16519], orientation: [0.270822705, -0.263739723, -0.876156175, 0.299076543]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.18715, 0.03888, -0.12952], orientation: [0.236080258, -0.559219263, -0.787079465, 0.109753555]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: statue
