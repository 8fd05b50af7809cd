# A deliberately INADMISSIBLE Barrett preshape, used by a test.
# Spread = pi: F1 and F2 swing round beside F3, so all three fingers stand side by side at
# y = -0.05 and all close toward +y. Every fingertip's inward surface faces the same way
# (+y), so no fingertip pushes back: the fingertip directed points are not in force closure.
hand: ../../hands/barrett/barrett.yaml   # the sidecar this set belongs to
preshapes:   # prox pi/2 + 0.3: inner links 0.3 rad past vertical (0 = flat-open, see barrett.urdf)
  paddle:
    f1_spread: 3.14159265358979
    f1_prox: 1.8707963268
    f2_prox: 1.8707963268
    f3_prox: 1.8707963268
