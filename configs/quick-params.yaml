# Parameters of the quick bench (configs/quick.yaml), on top of the protocol's: GLPK as the LP
# backend, and random sampling and the baselines cut down so that the bench takes minutes.
force_closure:
  solver: glpk
random:
  seed_multiplier: 2          # 320 seeds, the top 32 validated
baselines:
  table_ray_spacing: 0.04     # m; a coarser grid of approach rays
  table_rolls: 4
  table_standoffs: 2
  primitive_grasps: 40
  primitive_standoffs: 2
