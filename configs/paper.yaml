# Every parameter of graspsynth with the values of Berenson & Srinivasa (Humanoids 2008) and
# SPEC section 3. Units: metres, radians. These equal the built-in defaults (a test checks that);
# pass another file with --params to change them, or override per scene with a `params:` block.
sampling:
  object_spacing: 0.005             # m; spacing of the object samples O_dp (surface and hull)
  hand_spacing: 0.01                # m; spacing of the hand contact samples (S is a count of them)
  hand_facing_angle: 0.8726646259971648   # rad (50 deg); hand samples face the way they move when closing
  sampling_seed: 20080101           # seed of the fixed surface sampling (not of the runs)
clearance:
  cone_half_angle: 0.7853981633974483     # rad; phi = 45 deg, ConCM cone half-angle
  safety_threshold: 0.05            # m; beta, a sample is unsafe when its ConCM is below this
  cylinder_rings: 3                 # rings of CylCM rays around the axis ray
  cylinder_ray_spacing: 0.004       # m; arc spacing of CylCM rays on each ring (catches a 4 mm rod)
  cone_rings: 3                     # rings of ConCM rays around the axis ray
  cone_rays_per_ring: 12            # rays on the outermost ConCM ring
  ray_offset: 0.0001                # m; epsilon, rays start at p + eps * n
cost:
  match_radius: 0.02                # m; gamma, object samples within this count for S
  safety_weight: 0.02               # zeta, weight of S in C = (F + zeta S) / X
  direction_weight: 0.01            # alpha, weight of directions in the (p, alpha d) metric
  hull_matches: any                 # which hand samples may match convex-hull samples: any (the paper's
                                    # reading) or fixed_part (the palm only; fingers match the true surface)
  approach_check: pose              # where X tests the fixed part's cylinder: pose (the paper's, at the HPO)
                                    # or backoff (also backed off by the hand's estimated depth in the object)
  fit_at: pose                      # where a candidate is evaluated: pose (the paper's) or backoff (moved back
                                    # by that depth first, where refinement will put it; the GA keeps the move)
  safety_set: nearest               # which object samples S counts: nearest (each hand sample's match, when
                                    # within gamma) or radius (every object sample within gamma, counted once)
  fit_set: min                      # which hand samples F averages: min (the fingertips' mean or all samples',
                                    # the smaller) or all (all samples only: no fingertip-only fit)
  penetration_weight: 0             # weight in C of the hand's depth in the object, over every link's whole
                                    # collision surface (0, the paper's: not counted)
  penetration_tolerance: 0.001      # m; depth that penetration_weight does not count
ga:
  population: 160                   # individuals per generation (= seeds)
  parent_fraction: 0.5              # best 50 % kept as parents
  mutation_probability: 0.25        # per value of the 7 HPO values
  quaternion_mutation: 0.1          # +- uniform on a quaternion component
  position_mutation: 0.03           # m; +- uniform on a position component
  convergence_tolerance: 0.0001     # relative change of the best cost that counts as none
  convergence_generations: 4        # stop after this many generations without change
  convergence_top: 16               # ... of the mean cost of the 16 best (those validated); 1 = the best
                                    # individual's, the paper's literal rule, which stops after 6-9
                                    # generations far from the optimum (README, "The GA's stopping rule")
  max_generations: 200              # generation cap (reported when hit)
  validate_fraction: 0.1            # top 10 % validated (16 of 160)
  selection_separation: 0           # m; validated candidates at least this far apart (max(|dp|, 0.1 m x angle)),
                                    # best first, filled up by rank; 0 = the paper's top 16 by cost
random:
  seed_multiplier: 63               # random sampling draws 63 x 160 = 10,080 seeds
  validate_fraction: 0.1            # top 10 % validated
  selection_separation: 0           # m; the same rule for random sampling's top 10 %
force_closure:
  friction: 0.75                    # mu
  pyramid_edges: 8                  # rho, edges of the inscribed friction pyramid
  solver: ipopt                     # LP backend: ipopt (the design's) or glpk
  interior_margin: 0.000001         # normalised LP value m t must exceed this
  rank_tolerance: 0.000000001       # relative singular value threshold of the rank-6 test
validation:
  penetration_tolerance: 0.001      # m; deepest a refined hand may sit in the object (any obstacle touch is a collision)
  finger_step: 0.001                # m; the most a closing link's point moves in one controller step
  approach_step: 0.001              # m; refinement back-off / approach step
  contact_merge_distance: 0.002     # m; contacts of one link closer than this are one contact
  stuck_fingers: open               # refinement (b), a finger in contact from the start that never comes free
                                    # while uncurling: open (ends at its opening limits) or stay (at its start)
baselines:                          # SPEC section 5, the paper's Table III methods
  table_ray_spacing: 0.02           # m; grasp tables: approach rays on a grid over the bounding box's faces
  table_rolls: 8                    # rolls per direction (pi/4 steps)
  table_standoffs: 2                # standoffs 0, 2.5 cm, backed off from first contact
  table_standoff_step: 0.025        # m
  table_replay: 16                  # best CylCM-scored table grasps replayed in a scene
  table_size: 600                   # the table keeps a seeded uniform subsample of this many force-closure
                                    # grasps (the paper's "roughly 600"); 0 keeps every one found
  primitive_side_angles: 16         # shape primitives: approaches around an axis
  primitive_heights: 5              # heights along a cylinder's side
  primitive_cap_rolls: 8            # rolls onto a cap / base / end
  primitive_standoffs: 2            # standoffs 0, 2.5 cm
  primitive_standoff_step: 0.025    # m
  primitive_grasps: 300             # rule grasps per object (the paper's "roughly 300"): side angles, heights,
                                    # cap rolls and box-face grids from one target spacing, then a seeded
                                    # subsample of exactly this many; 0 uses the fixed counts above
two_handed:                         # the two-handed extension, paper section VI (its numbers are not given there)
  pair_normal_angle: 0.5235987756   # rad; a seed pair's normals oppose to within 30 degrees ("roughly opposing")
  pair_width_tolerance: 0.10        # m; a seed pair's distance lies within 0.10 m below the preshape's width ("roughly")
