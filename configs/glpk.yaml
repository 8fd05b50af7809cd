# The paper's parameters with GLPK's simplex as the force-closure LP backend instead of Ipopt.
# The committed results/ use it: both backends agree on every non-borderline contact set (README,
# "Force closure"), and GLPK takes ~0.25 ms per set against Ipopt's ~15 ms.
#   graspsynth bench ... --params configs/glpk.yaml
force_closure:
  solver: glpk
