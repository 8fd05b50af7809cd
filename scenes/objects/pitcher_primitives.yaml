# Primitive decomposition of pitcher for the shape-primitives baseline.
# Written by graspsynth_make_objects; do not edit.
primitives:
  - {type: cylinder, radius: 0.059, length: 0.151, pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}}
  - {type: box, size: [0.056999999999999995, 0.016, 0.106], pose: {position: [0.0875, 0, 0.008], orientation: [1, 0, 0, 0]}}
