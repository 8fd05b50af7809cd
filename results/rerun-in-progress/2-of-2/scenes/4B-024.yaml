# Random clutter scene (SPEC section 6): object 'mug_small' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object B --seed 808522777
object:
  mesh: ../../../../scenes/objects/mug_small.obj
  collision: ../../../../scenes/objects/mug_small_pieces.obj
  decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles:
  - name: mug_small_1
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.13025, 0.22652, 0.0698], orientation: [0.098287456, -0.601086231, -0.56801338, 0.553530232]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.24786, -0.09659, -0.05713], orientation: [0.824858181, 0.453073441, 0.163821525, -0.295797136]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.04532, 0.12411, 0.22805], orientation: [0.068563774, -0.365686135, -0.765324235, -0.525215645]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.0681, -0.1778, -0.23892], orientation: [0.14307988, -0.636084234, 0.43181893, -0.623263513]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [-0.03464, -0.01451, 0.17008], orientation: [0.00608636, -0.138714748, 0.904596588, 0.403021324]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.17854, 0.11231, -0.11209], orientation: [0.272748889, 0.680631074, -0.508221691, 0.451730116]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [-0.08416, -0.15919, -0.06606], orientation: [0.424694476, -0.225551812, -0.341225812, -0.807666966]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.23175, 0.24195, 0.22732], orientation: [0.077746587, -0.339528905, 0.813356566, -0.465968547]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.18035, -0.01779, 0.01923], orientation: [0.882663747, 0.375053162, -0.187201172, -0.212592467]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: mug
