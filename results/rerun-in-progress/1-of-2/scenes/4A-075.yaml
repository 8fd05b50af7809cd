# Random clutter scene (SPEC section 6): object 't_shape' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object A --seed 439699543
object:
  mesh: ../../../../scenes/objects/t_shape.obj
  collision: ../../../../scenes/objects/t_shape_pieces.obj
  decomposition: ../../../../scenes/objects/t_shape_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.20368, 0.15012, 0.01531], orientation: [0.905682008, -0.092199466, -0.390878298, 0.135843712]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.24974, 0.06637, 0.08548], orientation: [0.220077006, -0.843799613, -0.482965893, -0.079449807]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.21301, -0.0465, 0.18399], orientation: [0.147376252, 0.071151739, 0.514080645, 0.841985012]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.1416, -0.21043, 0.02648], orientation: [0.000651611, -0.628400655, 0.742883034, 0.230731422]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.00168, 0.21068, -0.13707], orientation: [0.100248857, -0.221096392, -0.428972891, -0.870085519]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.22633, 0.05139, -0.24237], orientation: [0.541341089, 0.6803508, 0.48302276, -0.103738264]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.22947, -0.22533, -0.15473], orientation: [0.119696575, 0.736233724, -0.301149953, 0.594088663]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.10827, 0.08514, 0.16665], orientation: [0.775701217, 0.328808235, 0.160799522, 0.51411699]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.05545, 0.22605, 0.21847], orientation: [0.601947602, 0.471571401, 0.031809384, -0.643636281]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: t_shape
