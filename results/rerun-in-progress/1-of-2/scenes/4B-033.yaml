# Random clutter scene (SPEC section 6): object 'mug_small' at the origin and nine obstacles at
# random poses with centres in a 0.5 m cube, rejection-sampled until no two bodies are closer than 0.002 m.
# Made by: graspsynth scene --object B --seed 588672505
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
    pose: {position: [0.11296, 0.22041, -0.13263], orientation: [0.089049393, 0.429550525, 0.635295228, -0.635575743]}
  - name: mug_small_2
    mesh: ../../../../scenes/objects/mug_small.obj
    collision: ../../../../scenes/objects/mug_small_pieces.obj
    decomposition: ../../../../scenes/objects/mug_small_primitives.yaml
    pose: {position: [-0.11429, 0.23831, -0.02088], orientation: [0.785292217, -0.04483591, -0.574841799, -0.225527786]}
  - name: mug_large_1
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.24453, 0.05728, 0.01893], orientation: [0.931361167, -0.336512305, 0.017226053, -0.137946034]}
  - name: mug_large_2
    mesh: ../../../../scenes/objects/mug_large.obj
    collision: ../../../../scenes/objects/mug_large_pieces.obj
    decomposition: ../../../../scenes/objects/mug_large_primitives.yaml
    pose: {position: [-0.24668, -0.05521, 0.1938], orientation: [0.638682151, 0.080269547, -0.758850003, -0.098937262]}
  - name: box_big_1
    mesh: ../../../../scenes/objects/box_big_1.obj
    collision: ../../../../scenes/objects/box_big_1_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_1_primitives.yaml
    pose: {position: [0.05069, 0.11546, 0.2046], orientation: [0.025673615, -0.441851213, -0.896421845, -0.023156994]}
  - name: box_big_2
    mesh: ../../../../scenes/objects/box_big_2.obj
    collision: ../../../../scenes/objects/box_big_2_pieces.obj
    decomposition: ../../../../scenes/objects/box_big_2_primitives.yaml
    pose: {position: [-0.18483, -0.2229, -0.13652], orientation: [0.759702625, -0.272034154, 0.251824542, -0.534259993]}
  - name: pitcher
    mesh: ../../../../scenes/objects/pitcher.obj
    collision: ../../../../scenes/objects/pitcher_pieces.obj
    decomposition: ../../../../scenes/objects/pitcher_primitives.yaml
    pose: {position: [0.16657, -0.17999, -0.14061], orientation: [0.292142438, 0.166202779, 0.940352817, 0.052592878]}
  - name: ketchup
    mesh: ../../../../scenes/objects/ketchup.obj
    collision: ../../../../scenes/objects/ketchup_pieces.obj
    decomposition: ../../../../scenes/objects/ketchup_primitives.yaml
    pose: {position: [-0.03553, -0.04222, -0.18769], orientation: [0.041106017, -0.902276598, 0.428566438, -0.023195794]}
  - name: dog_statue
    mesh: ../../../../scenes/objects/dog_statue.obj
    collision: ../../../../scenes/objects/dog_statue_pieces.obj
    decomposition: ../../../../scenes/objects/dog_statue_primitives.yaml
    pose: {position: [-0.17544, -0.23045, 0.12525], orientation: [0.612055497, 0.075892807, 0.399648897, 0.67816599]}
hand: ../../../../hands/barrett/barrett.yaml
preshape: mug
