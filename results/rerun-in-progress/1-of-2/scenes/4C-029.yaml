# Random clutter scene (SPEC section 6): object 'mug_large' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object C --seed 754297025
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
    pose: {position: [-0.1223, -0.21576, -0.24612], orientation: [0.283350724, 0.477223696, 0.401064229, -0.728778015]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.13215, 0.09301, -0.01755], orientation: [0.651201373, -0.321220284, -0.011729395, 0.687471252]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.20641, 0.21625, 0.22446], orientation: [0.419177529, 0.367010335, 0.812318372, 0.172431073]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [0.19416, -0.24363, -0.20026], orientation: [0.335224181, 0.659519393, -0.184502798, -0.647006674]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.07222, -0.00547, 0.20238], orientation: [0.29943997, 0.711600995, 0.582295857, 0.254737635]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [0.14398, 0.00269, -0.24465], orientation: [0.21371432, 0.357455796, -0.889193788, 0.189435874]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.10154, 0.14174, -0.03225], orientation: [0.70205521, -0.691526766, -0.120841477, 0.119609997]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.14823, -0.00032, 0.21804], orientation: [0.000721972, 0.931935468, 0.357300411, 0.061904597]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [0.03831, -0.18533, -0.02935], orientation: [0.782704049, -0.434910395, -0.329812313, -0.299083864]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: mug
