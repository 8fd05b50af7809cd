# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 54733724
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
    pose: {position: [-0.24481, 0.24364, 0.12439], orientation: [0.669690727, 0.501652787, -0.206377269, 0.507215175]}
  - name: mug_small_2
    mesh: ../../../../../scenes/objects/mug_small.obj
    collision: ../../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.12781, 0.21988, -0.14996], orientation: [0.268486307, 0.369208773, -0.887868441, 0.057355177]}
  - name: mug_large_1
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.07389, -0.13594, 0.03991], orientation: [0.293529768, -0.712520981, -0.145807146, 0.620398584]}
  - name: mug_large_2
    mesh: ../../../../../scenes/objects/mug_large.obj
    collision: ../../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.16958, 0.01117, 0.22156], orientation: [0.178106836, 0.758201027, -0.627198793, -0.005552608]}
  - name: box_big_1
    mesh: ../../../../../scenes/objects/box_big_1.obj
    collision: ../../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.21318, 0.22504, 0.12585], orientation: [0.534341055, -0.689425033, 0.362536697, -0.328237572]}
  - name: box_big_2
    mesh: ../../../../../scenes/objects/box_big_2.obj
    collision: ../../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.11111, -0.19177, -0.17379], orientation: [0.456591077, -0.684186582, -0.38043664, 0.422707076]}
  - name: pitcher
    mesh: ../../../../../scenes/objects/pitcher.obj
    collision: ../../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.08888, 0.24938, 0.24263], orientation: [0.343435685, 0.166066903, -0.222831043, -0.897117629]}
  - name: ketchup
    mesh: ../../../../../scenes/objects/ketchup.obj
    collision: ../../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.21023, 0.06677, -0.21466], orientation: [0.661837503, 0.627548404, 0.398347017, 0.097333316]}
  - name: dog_statue
    mesh: ../../../../../scenes/objects/dog_statue.obj
    collision: ../../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.10357, -0.20488, 0.19119], orientation: [0.137441367, 0.515402698, 0.471879119, -0.70199717]}
hand: ../../../../../hands/barrett/barrett.yaml
preshape: t_shape
