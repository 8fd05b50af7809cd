# Primitive decomposition of mug_small for the shape-primitives baseline.
# Written by graspsynth_make_objects; do not edit.
primitives:
  - {type: cylinder, radius: 0.053, length: 0.109, pose: {position: [0, 0, 0], orientation: [1, 0, 0, 0]}}
  - {type: box, size: [0.03100000000000002, 0.013, 0.0689642743185329], pose: {position: [0.0685, 0, 0.002], orientation: [1, 0, 0, 0]}}
