# Primitive decomposition of mug_large for the shape-primitives baseline.
# Written by graspsynth_make_objects; do not edit.
primitives:
  - {type: cylinder, radius: 0.051, length: 0.136, pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}}
  - {type: box, size: [0.05400000000000001, 0.014, 0.09], pose: {position: [0.078, 0, 0.004], orientation: [1, 0, 0, 0]}}
