# Shadow Dexterous Hand (right) sidecar for shadow.urdf. Units: metres, radians.
# Palm frame: origin on the WRJ1 axis, +z toward the fingers, palm faces -y.
name: shadow
urdf: shadow.urdf
approach_frame:            # hand frame H: +z = approach = palm normal (-y) tilted 45 deg toward the fingers (+z):
                           # H z = (0, -0.7071067812, 0.7071067812), H x = palm x, H y = (0, 0.7071, 0.7071).
                           # Quaternion = 45 deg about the palm's +x axis.
                           # Origin: with the approach tilted, the palm cannot lie flush; the origin is on the
                           # axis through the middle of the palm plate's outline seen along +z_H, at the depth
                           # of its foremost edge (palm top front edge, y = -0.012, z = 0.091), so that no part
                           # of the palm lies in front of H (h = 0 in Eq. 1 = that edge touching).
  link: palm
  pose: {position: [0.011, -0.0315, 0.0715], orientation: [0.9238795325, 0.3826834324, 0, 0]}   # (w, x, y, z)
fixed_part:
  links: [palm]            # the wrist joints hold their preshape values; forearm/wrist are not part of it
  # Bounds both palm collision boxes in H (graspsynth check verifies it): the plate's back
  # bottom edge lies 0.0891 m behind H; radius from the plate and thumb-base block corners.
  # Rounded up to the mm.
  cylinder: {radius: 0.062, length: 0.090}
  held:   # what the held wrist joints carry, still while the fingers close: X keeps their cylinders clear too
    - {link: wrist, radius: 0.040, length: 0.060, pose: {position: [0.0025, 0, 0.046], orientation: [1, 0, 0, 0]}}
    - {link: forearm, radius: 0.031, length: 0.062, pose: {position: [0, 0, 0.061], orientation: [1, 0, 0, 0]}}
fingers:                   # joints proximal -> distal (abduction joints included), and the fingertip links
  - {name: ff, joints: [FFJ4, FFJ3, FFJ2, FFJ1], distal_links: [ffdistal]}
  - {name: mf, joints: [MFJ4, MFJ3, MFJ2, MFJ1], distal_links: [mfdistal]}
  - {name: rf, joints: [RFJ4, RFJ3, RFJ2, RFJ1], distal_links: [rfdistal]}
  - {name: lf, joints: [LFJ5, LFJ4, LFJ3, LFJ2, LFJ1], distal_links: [lfdistal]}
  - {name: th, joints: [THJ5, THJ4, THJ3, THJ2, THJ1], distal_links: [thdistal]}
closing:                   # +1 = increasing the joint value closes
  # Fingers: J3, J2, J1 all turn about +x; +value moves the tip toward -y (the palm side): flexion.
  FFJ3: 1
  FFJ2: 1
  FFJ1: 1
  MFJ3: 1
  MFJ2: 1
  MFJ1: 1
  RFJ3: 1
  RFJ2: 1
  RFJ1: 1
  LFJ3: 1
  LFJ2: 1
  LFJ1: 1
  # Thumb: THJ2 (about the hub's -y) and THJ1 (about the distal's +x = the middle link's -y) bend
  # the thumb in the same sense, toward its pad side. With the thumb opposed (THJ5 0.6..1.05,
  # THJ4 0.9..1.22) a +value moves the thumb tip toward the FF/MF fingertips and the palm
  # (d tip/d q has a positive component toward the fingertips, 0.02..0.06 m/rad, in every
  # preshape), so +1 closes. THJ3 is NOT a closing joint: it turns about the same axis as THJ4
  # (an abduction-like DOF, range only +-0.209) and its +value moves the tip away from the
  # fingertips (toward the little-finger side and down); like THJ5/THJ4 it holds its preshape value.
  THJ2: 1
  THJ1: 1
couplings:                 # follower = ratio * leader + offset; the real hand only guarantees J1 <= J2
  - {joint: FFJ1, leader: FFJ2, ratio: 1.0, offset: 0.0, breakaway: false}
  - {joint: MFJ1, leader: MFJ2, ratio: 1.0, offset: 0.0, breakaway: false}
  - {joint: RFJ1, leader: RFJ2, ratio: 1.0, offset: 0.0, breakaway: false}
  - {joint: LFJ1, leader: LFJ2, ratio: 1.0, offset: 0.0, breakaway: false}
l_max: 0.096               # proximal 0.045 + middle 0.025 + distal 0.026, fully extended
preshapes: preshapes.yaml
