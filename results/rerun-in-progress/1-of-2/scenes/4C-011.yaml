# Random clutter scene (SPEC section 6): object 'mug_large' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object C --seed 439710637
object:
  mesh: ../../../../scenes/objects/mug_large.obj
  collision: ../../../../scenes/objects/mug_large_pieces.obj
  decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.0488, 0.1246, 0.10113], orientation: [0.240831912, 0.524409734, 0.467580651, -0.669598952]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.21305, 0.16646, 0.03249], orientation: [0.840685453, -0.230711514, -0.434089408, 0.227126731]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.1467, 0.21904, 0.17929], orientation: [0.460911903, -0.218703948, 0.142546737, 0.84817995]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.00309, 0.00085, -0.15122], orientation: [0.080933011, -0.079550361, 0.098390674, -0.988656089]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.16776, -0.21358, 0.1015], orientation: [0.723170774, 0.377113557, -0.525542939, -0.242103318]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.13942, -0.14603, -0.07127], orientation: [0.285740542, 0.334054767, 0.295778197, -0.848100828]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.10054, 0.10192, -0.07516], orientation: [0.523265342, -0.639915093, 0.049965508, 0.560540367]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.24592, 0.18559, 0.10852], orientation: [0.934203127, -0.004460116, -0.315583081, -0.166288738]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.00516, -0.06996, 0.18745], orientation: [0.291095502, 0.491836037, 0.496658214, -0.653216151]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: mug
