# Primitive decomposition of ketchup for the shape-primitives baseline.
# Written by graspsynth_make_objects; do not edit.
primitives:
  - {type: cylinder, radius: 0.0285, length: 0.118, pose: {position: [0, 0, -0.018500000000000003], orientation: [1, 0, 0, 0]}}
  - {type: cylinder, radius: 0.0215, length: 0.037000000000000005, pose: {position: [0, 0, 0.059], orientation: [1, 0, 0, 0]}}
