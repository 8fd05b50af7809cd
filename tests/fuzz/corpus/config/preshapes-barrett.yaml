# Barrett preshapes, one per object class (in the spirit of Berenson & Srinivasa 2008, Fig. 7).
# Values for every actuated joint (non-followers): f1_spread (f2_spread follows it), and the
# three proximal joints (the distal joints follow at prox/3 + 0.733). Radians.
# Proximal convention (barrett.urdf): 0 = inner link flat, pointing outward; pi/2 = vertical
# (along the palm normal); 2.443 = fully closed, 50 deg past vertical. The preshapes that
# predate this convention (when 0 meant vertical) keep their inner-link directions: old + pi/2.
# Their fingertips are bent pi/6 more than before (the coupled distal is prox/3 + 0.733).
# Reasons for admissibility: NOTES.md.
hand: hands/barrett/barrett.yaml   # the sidecar this set belongs to
preshapes:
  mug:       # spread 0: F1+F2 side by side opposing F3; inner links 0.07 rad short of vertical
             # so that the (now more bent) fingertips meet at the mid-plane as before (tip
             # centres y = +-0.009, z = 0.165): pinch of rim, wall or handle. (pi/2 + 0.05, the
             # old value shifted, is not admissible: the tips then face the palm.)
    f1_spread: 0.0
    f1_prox: 1.5
    f2_prox: 1.5
    f3_prox: 1.5
  mug_wide:  # spread 0, opened 0.77 rad beyond vertical (inner links 46 deg above the
             # horizontal, outward): fingertip centres y = +-0.087, i.e. inner tip surfaces
             # ~0.155 m apart, enough to go round a 0.106 m mug body before closing on it
    f1_spread: 0.0
    f1_prox: 0.8
    f2_prox: 0.8
    f3_prox: 0.8
  t_shape:   # spread pi/2: F1 and F2 face each other across x; F3 closed further pushes the
             # bar from the third side
    f1_spread: 1.5707963268
    f1_prox: 1.6207963268
    f2_prox: 1.6207963268
    f3_prox: 1.8707963268
  statue:    # spread pi/3: the three finger planes 120 deg apart (tripod), all 0.05 rad past
             # vertical (the old 0.1 shifted, pi/2 + 0.1, is not admissible)
    f1_spread: 1.0471975512
    f1_prox: 1.6207963268
    f2_prox: 1.6207963268
    f3_prox: 1.6207963268
  box:       # spread 0, inner links vertical: parallel proximal links 0.080 m apart (inner
             # faces), F1+F2 on one face, F3 on the opposite face; fingertips bent 72 deg inward
    f1_spread: 0.0
    f1_prox: 1.5707963268
    f2_prox: 1.5707963268
    f3_prox: 1.5707963268
  bottle:    # spread 0, cylindrical wrap (ketchup/pitcher-like, dia ~0.06 m): inner links opened
             # 0.67 rad beyond vertical, fingertip centres at y = +-0.076, z = 0.177 (inner tip
             # surfaces ~0.13 m apart), so the fingers go round the body before closing on it.
             # (Nearer vertical the bent fingertips meet a 0.06 m cylinder's near side first:
             # random sampling on the cylinder alone, 64 validated, 64 valid at 0.9, 47 at 1.1,
             # 25 at 1.25, 0 at 1.5.)
    f1_spread: 0.0
    f1_prox: 0.9
    f2_prox: 0.9
    f3_prox: 0.9
  # Chosen on the dev split (bench seed 1, generated scenes 0-19 only) by scripts/preshape_sweep.py:
  # a grid of spreads {0, pi/3, pi/2} x proximal values {0.6 .. 1.4} (all three fingers alike) run
  # with the GA on scenes 0-9, the best three per object re-run on scenes 10-19 and the best of
  # those kept (results/README.md, "Choosing the preshapes"). configs/protocol.yaml freezes them.
  dev_s00_p130:   # the T, chosen again with the dev versions of scenes 1-3 (scenes/dev, scripts/
                  # dev_handmade_scenes.py; docs/fidelity.md): spread 0, inner links 0.27 rad short of
                  # vertical; fingertip surfaces about 40 mm apart at the tips, a pinch of the 50 mm bar
    f1_spread: 0.0
    f1_prox: 1.3
    f2_prox: 1.3
    f3_prox: 1.3
  dev_s00_p100:   # the T's first pick (generated scenes only): spread 0, inner links 33 deg short of vertical (outward): F1+F2 against F3
                  # across a 50 mm bar with room to spare; fingertips bent 0.333 + 0.733 further
    f1_spread: 0.0
    f1_prox: 1.0
    f2_prox: 1.0
    f3_prox: 1.0
  dev_s60_p120:   # the small mug: spread pi/3 (finger planes 120 deg apart, a tripod round the
                  # body), inner links 21 deg outward of vertical
    f1_spread: 1.0471975512
    f1_prox: 1.2
    f2_prox: 1.2
    f3_prox: 1.2
  dev_s90_p100:   # the large mug: spread pi/2 (F1 and F2 facing each other across x, F3 at right
                  # angles), inner links 33 deg outward of vertical
    f1_spread: 1.5707963268
    f1_prox: 1.0
    f2_prox: 1.0
    f3_prox: 1.0
  dev_s90_p080:   # the dog statue: spread pi/2 (F1 and F2 facing each other, F3 at right angles),
                  # inner links 44 deg outward of vertical: wide open round an irregular body
    f1_spread: 1.5707963268
    f1_prox: 0.8
    f2_prox: 0.8
    f3_prox: 0.8
  dev_s90_p120:   # chosen for the small mug under cost.fit_set: all (docs/fidelity.md): spread pi/2,
                  # inner links 0.37 rad outward of vertical
    f1_spread: 1.5707963268
    f1_prox: 1.2
    f2_prox: 1.2
    f3_prox: 1.2
