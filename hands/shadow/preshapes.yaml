# Shadow hand (right) preshapes, one per object class (in the spirit of Berenson & Srinivasa 2008, Fig. 7).
# Values for every actuated joint = every joint that is not a coupling follower (xFJ1 = xFJ2 is
# implied): wrist, FF/MF/RF J4 J3 J2, LF J5 J4 J3 J2, thumb THJ5..THJ1. Radians.
# Thumb opposed in all of them: THJ5 > 0 turns the THJ4 axis toward the palm side and THJ4 > 0
# swings the thumb across, in front of the palm; THJ2 < 0 straightens the thumb so its pad faces
# the fingertips (THJ2/THJ1 then close toward +). Reasons for admissibility: NOTES.md.
hand: shadow.yaml   # the sidecar this set belongs to
preshapes:
  mug:   # wrap/opposition around a ~0.10 m mug: fingers slightly flexed, thumb opposed ~0.11-0.12 m from the FF/MF tips
    WRJ2: 0.0
    WRJ1: 0.0
    FFJ4: 0.0
    FFJ3: 0.3
    FFJ2: 0.3
    MFJ4: 0.0
    MFJ3: 0.3
    MFJ2: 0.3
    RFJ4: 0.0
    RFJ3: 0.3
    RFJ2: 0.3
    LFJ5: 0.0
    LFJ4: 0.0
    LFJ3: 0.3
    LFJ2: 0.3
    THJ5: 0.6
    THJ4: 1.2
    THJ3: 0.0
    THJ2: -0.4
    THJ1: 0.0
  t_shape:   # bar 0.05 m: fingers half flexed, thumb tip 0.059/0.068 m from the FF/MF tips, pads facing
    WRJ2: 0.0
    WRJ1: 0.0
    FFJ4: 0.0
    FFJ3: 0.6
    FFJ2: 0.5
    MFJ4: 0.0
    MFJ3: 0.6
    MFJ2: 0.5
    RFJ4: 0.0
    RFJ3: 0.6
    RFJ2: 0.5
    LFJ5: 0.0
    LFJ4: 0.0
    LFJ3: 0.6
    LFJ2: 0.5
    THJ5: 0.8
    THJ4: 1.1
    THJ3: 0.0
    THJ2: -0.5
    THJ1: 0.0
  statue:   # irregular object: fingers spread (FF, RF, LF abducted outward, LF metacarpal cupped), thumb opposed
    WRJ2: 0.0
    WRJ1: 0.0
    FFJ4: -0.2
    FFJ3: 0.4
    FFJ2: 0.4
    MFJ4: 0.0
    MFJ3: 0.4
    MFJ2: 0.4
    RFJ4: -0.2
    RFJ3: 0.4
    RFJ2: 0.4
    LFJ5: 0.3
    LFJ4: -0.3
    LFJ3: 0.4
    LFJ2: 0.4
    THJ5: 1.0
    THJ4: 0.9
    THJ3: 0.0
    THJ2: -0.5
    THJ1: 0.0
  box:   # flat faces ~0.07 m apart: fingers nearly straight, thumb opposed 0.090/0.097 m from the FF/MF tips
    WRJ2: 0.0
    WRJ1: 0.0
    FFJ4: 0.0
    FFJ3: 0.3
    FFJ2: 0.2
    MFJ4: 0.0
    MFJ3: 0.3
    MFJ2: 0.2
    RFJ4: 0.0
    RFJ3: 0.3
    RFJ2: 0.2
    LFJ5: 0.0
    LFJ4: 0.0
    LFJ3: 0.3
    LFJ2: 0.2
    THJ5: 0.8
    THJ4: 1.0
    THJ3: 0.0
    THJ2: -0.3
    THJ1: 0.0
  bottle:   # ketchup/pitcher-like body, dia ~0.06 m: fingers flexed more, thumb 0.066/0.076 m from the FF/MF tips
    WRJ2: 0.0
    WRJ1: 0.0
    FFJ4: 0.0
    FFJ3: 0.5
    FFJ2: 0.4
    MFJ4: 0.0
    MFJ3: 0.5
    MFJ2: 0.4
    RFJ4: 0.0
    RFJ3: 0.5
    RFJ2: 0.4
    LFJ5: 0.0
    LFJ4: 0.0
    LFJ3: 0.5
    LFJ2: 0.4
    THJ5: 0.8
    THJ4: 1.0
    THJ3: 0.0
    THJ2: -0.4
    THJ1: 0.0
