# Barrett hand (BH8-series) sidecar for barrett.urdf. Units: metres, radians.
# Root link `palm`: origin at the centre of the mounting face, +z = palm normal.
name: barrett
urdf: barrett.urdf
approach_frame:            # hand frame H: origin = centre of the palm's top (contact) face, +z = approach = palm normal
  link: palm
  pose: {position: [0, 0, 0.080], orientation: [1, 0, 0, 0]}   # (w, x, y, z), in `link`
fixed_part:
  links: [palm]
  # Bounds the palm cylinder (r 0.045, z 0..0.080) and the fixed F3 knuckle housing box
  # (x +-0.013, y -0.065..-0.035, z 0.060..0.080): farthest corner hypot(0.013, 0.065) =
  # 0.066287 m, rounded up to the mm. Length = palm extent below H (z 0.080 down to 0).
  cylinder: {radius: 0.067, length: 0.080}
fingers:                   # joints proximal -> distal (spread included), and the fingertip links
  - {name: f1, joints: [f1_spread, f1_prox, f1_dist], distal_links: [f1_distal]}
  - {name: f2, joints: [f2_spread, f2_prox, f2_dist], distal_links: [f2_distal]}
  - {name: f3, joints: [f3_prox, f3_dist], distal_links: [f3_distal]}
closing:                   # +1 = increasing the joint value closes (flexes the finger inward)
  f1_prox: 1
  f2_prox: 1
  f3_prox: 1
  # the distal joints are coupling followers; listed so the controller knows their closing
  # sign when they keep closing alone after breakaway (TorqueSwitch)
  f1_dist: 1
  f2_dist: 1
  f3_dist: 1
couplings:                 # follower = ratio * leader + offset
  # distal = proximal / 3 + 42 deg (Barrett drivetrain 125:1 vs 93.75:1; 42 deg = Phi3, the
  # fingertip bend at the flat-open pose prox = 0, as in the DH table); breakaway: after the
  # proximal link stops on contact, the fingertip keeps closing alone up to its limit 1.548
  # (= 0.733 + 2.443/3, so the coupled value stays within limits over the proximal's range).
  - {joint: f1_dist, leader: f1_prox, ratio: 0.3333333333, offset: 0.733, breakaway: true}
  - {joint: f2_dist, leader: f2_prox, ratio: 0.3333333333, offset: 0.733, breakaway: true}
  - {joint: f3_dist, leader: f3_prox, ratio: 0.3333333333, offset: 0.733, breakaway: true}
  # one spread motor drives F1 (about -z) and F2 (about +z) with the same joint value
  - {joint: f2_spread, leader: f1_spread, ratio: 1.0, offset: 0.0}
l_max: 0.120               # inner link 0.070 + fingertip 0.050, fully extended
preshapes: preshapes.yaml
