# Random clutter scene (SPEC section 6): object 'mug_large' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object C --seed 38266525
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
    pose: {position: [0.12442, -0.15331, 0.08187], orientation: [0.817528061, 0.255368843, -0.376048147, -0.353585089]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.23178, 0.07651, -0.13372], orientation: [0.829047434, -0.431482993, 0.043796811, 0.352965463]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.10193, -0.05191, -0.23633], orientation: [0.411636266, -0.251931592, -0.539693932, -0.689794547]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.21879, -0.23001, 0.01886], orientation: [0.24006983, -0.613960745, 0.518089446, -0.544978904]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.23456, 0.20481, 0.03806], orientation: [0.806375174, 0.348069508, -0.363673048, -0.310400724]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.08337, -0.0624, 0.19378], orientation: [0.865570126, 0.025552532, 0.457499351, 0.202063772]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.03114, 0.23518, 0.05163], orientation: [0.924057016, -0.100360663, 0.087884557, -0.358221541]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.03078, -0.14988, -0.14216], orientation: [0.037602205, 0.645625118, -0.564167278, 0.513292864]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.21909, -0.22273, -0.23595], orientation: [0.234532049, 0.721948004, 0.637728758, 0.130720425]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: mug
