# Primitive decomposition of dog_statue for the shape-primitives baseline.
# Written by graspsynth_make_objects; do not edit.
primitives:
  - {type: sphere, radius: 0.064, pose: {position: [0, -0.055, -0.06], orientation: [1, 0, 0, 0]}}
  - {type: cylinder, radius: 0.05, length: 0.13, pose: {position: [0, 0.005, -0.005], orientation: [0.9847265389049336, -0.174108137593596, 0, 0]}}
  - {type: sphere, radius: 0.042, pose: {position: [0, 0.045, 0.068], orientation: [1, 0, 0, 0]}}
  - {type: box, size: [0.042, 0.06, 0.038], pose: {position: [0, 0.098, 0.058], orientation: [1, 0, 0, 0]}}
  - {type: cylinder, radius: 0.015, length: 0.09, pose: {position: [0.024, 0.04, -0.058], orientation: [1, 0, 0, 0]}}
  - {type: cylinder, radius: 0.015, length: 0.09, pose: {position: [-0.024, 0.04, -0.058], orientation: [1, 0, 0, 0]}}
  - {type: cone, radius: 0.012, length: 0.05, pose: {position: [0.028, 0.03, 0.1], orientation: [1, 0, 0, 0]}}
  - {type: cone, radius: 0.012, length: 0.05, pose: {position: [-0.028, 0.03, 0.1], orientation: [1, 0, 0, 0]}}
