# Primitive decomposition of t_shape for the shape-primitives baseline.
# Written by graspsynth_make_objects; do not edit.
primitives:
  - {type: box, size: [0.3, 0.05, 0.05], pose: {position: [0, 0, 0.125], orientation: [1, 0, 0, 0]}}
  - {type: box, size: [0.05, 0.05, 0.25], pose: {position: [0, 0, -0.025], orientation: [1, 0, 0, 0]}}
