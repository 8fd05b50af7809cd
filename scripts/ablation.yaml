# The fidelity ablation (scripts/dev_ablation.py): each change to the planner measured on the dev
# split only (bench seed 1: generated scenes 0 .. scenes-1, Table I / Fig. 9 on scenes/4X-seed7.yaml),
# each row compared with the row its `against:` names (default: the first; paired, the scene as the unit).
# Each row: parameter changes on top of configs/glpk.yaml, and the preshape of each object
# (`scene`: each scene's own, the preshapes the project had before).
counts:
  scenes: 20          # generated dev scenes per object (the split's tune_scenes)
  runs: 2             # GA runs per scene
  table1_runs: 20     # GA runs in Table I's scene (against one random-sampling run)
  fig9_seeds: 1000    # seeds validated per object for Fig. 9
  objects: [A, B, C, D]
rows:
  paper:              # the paper's letter with the preshapes of before
    preshapes: scene
  preshapes:          # the preshapes chosen on the dev split (hands/barrett/preshapes.yaml)
    preshapes: {A: dev_s00_p100, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
  hull_palm:          # + hull samples matched by the fixed part only
    against: preshapes
    preshapes: {A: dev_s00_p100, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
    params: {cost: {hull_matches: fixed_part}}
  hull_palm_xback:    # + X also along the estimated back-off
    against: hull_palm
    preshapes: {A: dev_s00_p100, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
    params: {cost: {hull_matches: fixed_part, approach_check: backoff}}
  distinct:           # the preshapes row + validated candidates at least 1 cm apart (GA and random sampling alike)
    against: preshapes
    preshapes: {A: dev_s00_p100, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
    params: {ga: {selection_separation: 0.01}, random: {selection_separation: 0.01}}
  top1:               # the preshapes row + the paper's literal stopping rule (the best individual's cost)
    against: preshapes
    preshapes: {A: dev_s00_p100, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
    params: {ga: {convergence_top: 1}}
  safety_radius:      # the preshapes row + S as the paper's sentence reads: every unsafe object sample within γ of the set's hand samples, once
    against: preshapes
    preshapes: {A: dev_s00_p100, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
    params: {cost: {safety_set: radius}}
  no_safety:          # the preshapes row without S (ζ = 0): does the safety term predict anything?
    against: preshapes
    preshapes: {A: dev_s00_p100, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
    params: {cost: {safety_weight: 0}}
  zeta_005:           # the preshapes row with ζ = 0.005 (a quarter of the paper's weight on S)
    against: preshapes
    preshapes: {A: dev_s00_p100, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
    params: {cost: {safety_weight: 0.005}}
  zeta_010:           # the preshapes row with ζ = 0.01 (half the paper's weight on S)
    against: preshapes
    preshapes: {A: dev_s00_p100, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
    params: {cost: {safety_weight: 0.01}}
  fit_all:            # the preshapes row with F over all hand samples only (no fingertip-only fit: the paper's sentence)
    against: preshapes
    preshapes: {A: dev_s00_p100, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
    params: {cost: {fit_set: all}}
  frozen:             # the frozen protocol: the preshapes row with the T's second pick (dev versions of scenes 1-3)
    against: preshapes
    preshapes: {A: dev_s00_p130, B: dev_s60_p120, C: dev_s90_p100, D: dev_s90_p080}
  fit_all_repicked:   # F over all hand samples, with every object's preshape chosen again under it (sweep + confirmation)
    against: frozen
    preshapes: {A: t_shape, B: dev_s90_p120, C: dev_s90_p080, D: statue}
    params: {cost: {fit_set: all}}
  stay_stuck:         # the frozen choices (fit_all_repicked) with refinement (b) leaving a finger that never comes free of what it touched at the start where it was (the paper's letter), not at its opening limits
    against: fit_all_repicked
    preshapes: {A: t_shape, B: dev_s90_p120, C: dev_s90_p080, D: statue}
    params: {cost: {fit_set: all}, validation: {stuck_fingers: stay}}
