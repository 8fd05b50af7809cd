# Parameters of the golden slice (configs/golden.yaml): the paper's (configs/paper.yaml) but for
# GLPK as the LP backend and smaller random-sampling and baseline sets (two standoffs each, so the
# standoff steps run), so that the slice is quick. Ipopt is the other backend's tests' business.
force_closure:
  solver: glpk
random:
  seed_multiplier: 2          # 320 seeds, the top 32 validated
baselines:
  table_ray_spacing: 0.04     # m; a coarser grid of approach rays
  table_rolls: 4
  table_standoffs: 2
  primitive_grasps: 40        # rule grasps per object (the spacing rule and its subsample run)
  primitive_standoffs: 2
