# The small mug alone (no obstacles): 4B-seed7 with obstacles: [], for the Barrett convention measurements.
object:
  mesh: objects/mug_small.obj
  collision: objects/mug_small_pieces.obj
  decomposition: objects/mug_small_primitives.yaml
  pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}
obstacles: []
hand: ../hands/barrett/barrett.yaml
preshape: mug
