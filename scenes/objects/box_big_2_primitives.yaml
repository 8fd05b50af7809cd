# Primitive decomposition of box_big_2 for the shape-primitives baseline.
# Written by graspsynth_make_objects; do not edit.
primitives:
  - {type: box, size: [0.3, 0.1, 0.1], pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}}
