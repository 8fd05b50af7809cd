# Random clutter scene (SPEC section 6): object 'mug_small' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object B --seed 222433745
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
    pose: {position: [-0.14654, -0.13693, 0.00439], orientation: [0.089340714, -0.265845667, 0.495535317, -0.822063907]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [0.20459, -0.03451, 0.03413], orientation: [0.537482923, 0.217895983, 0.512517785, -0.633213208]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.19613, -0.07458, 0.21815], orientation: [0.529923711, -0.367911146, -0.759653366, 0.082152376]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.0131, 0.21108, 0.00326], orientation: [0.280026457, 0.289110131, 0.90740033, 0.120934513]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.11479, 0.15919, -0.21632], orientation: [0.72011652, 0.534052551, -0.039512655, -0.441201565]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.06042, -0.22347, 0.12083], orientation: [0.230180184, 0.315692224, 0.764718194, 0.512407636]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.08773, 0.13296, 0.11865], orientation: [0.062669411, 0.909201712, -0.23450836, -0.338275955]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [0.06388, 0.03888, -0.10094], orientation: [0.296261609, -0.570434883, -0.538361275, 0.544977284]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.21839, 0.04478, 0.13249], orientation: [0.213368978, 0.617361281, 0.723728686, -0.222610687]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: mug
