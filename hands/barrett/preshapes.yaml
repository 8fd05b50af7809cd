# Barrett preshapes, one per object class (in the spirit of Berenson & Srinivasa 2008, Fig. 7).
# Values for every actuated joint (non-followers): f1_spread (f2_spread follows it), and the
# three proximal joints (the distal joints follow at prox/3 + 0.733). Radians.
# Reasons for admissibility: NOTES.md.
hand: barrett.yaml   # the sidecar this set belongs to
preshapes:
  mug:       # spread 0: F1+F2 side by side opposing F3; fingers slightly closed so the three
             # tips meet at the mid-plane (tip centres y = +-0.0106): pinch of rim, wall or handle
    f1_spread: 0.0
    f1_prox: 0.05
    f2_prox: 0.05
    f3_prox: 0.05
  t_shape:   # spread pi/2: F1 and F2 face each other across x (fingertip surfaces ~0.052 m
             # apart, the T bar is 0.05 m); F3 half-closed pushes the bar from the third side
    f1_spread: 1.5707963268
    f1_prox: 0.05
    f2_prox: 0.05
    f3_prox: 0.3
  statue:    # spread pi/3: the three finger planes 120 deg apart (tripod), all partly closed
    f1_spread: 1.0471975512
    f1_prox: 0.1
    f2_prox: 0.1
    f3_prox: 0.1
  box:       # spread 0, fully open: parallel proximal links 0.080 m apart (inner faces),
             # F1+F2 on one face, F3 on the opposite face; fingertips bent 42 deg inward
    f1_spread: 0.0
    f1_prox: 0.0
    f2_prox: 0.0
    f3_prox: 0.0
  bottle:    # spread 0, cylindrical wrap (ketchup/pitcher-like, dia ~0.06 m): proximal links
             # tilted 0.3 rad inward around the body, fingertips reach over its far side
    f1_spread: 0.0
    f1_prox: 0.3
    f2_prox: 0.3
    f3_prox: 0.3
