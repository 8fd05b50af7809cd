# The parameters the frozen protocol (configs/protocol.yaml) runs with, on top of the paper's
# (configs/paper.yaml; every key not named here keeps its value there). Chosen on the dev split
# only (docs/fidelity.md, "The fit over all hand samples").
cost:
  fit_set: all    # F averages over all hand samples, as the paper's sentence reads (SPEC section 3.3
                  # takes the smaller of that and the fingertips' mean): with every object's preshape
                  # chosen again under it, Table II on the dev split +3.6 / -2.0 / -4.8 / +24.4 points
                  # on A-D and Fig. 9's Spearman rho -0.85 / -0.60 / -0.63 / -0.46 (was -0.07 / +0.07 /
                  # -0.16 / -0.18)
