# The parameters the frozen protocol (configs/protocol.yaml) runs with, on top of the paper's
# (configs/paper.yaml; every key not named here keeps its value there). Chosen on the dev split
# only (docs/fidelity.md, "The fit over all hand samples").
cost:
  fit_set: all    # F averages over all hand samples, as the paper's sentence reads (SPEC section 3.3
                  # takes the smaller of that and the fingertips' mean); chosen with every object's
                  # preshape chosen again under it: results/dev/ablation_fit_set.csv, rows frozen and
                  # fit_all_repicked
