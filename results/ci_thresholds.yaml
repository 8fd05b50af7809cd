# Success-rate floors for the CI regression (tests/bench/regression_test.cc), derived from the
# committed results in results/reduced/ (the reduced protocol of results/README.md, GLPK, bench
# seed 1). The CI bench reruns exactly those cells (same derived seeds, so an unchanged tool
# reproduces them to the grasp): Table I for object A (GA x 63 vs random sampling x 1, 1008 each)
# and the grasp tables in scenes 1-3 and generated scenes 4A-000..004.
#
# floor = committed percent - 3 standard errors of that cell, SE = 100 sqrt(p (1 - p) / n) with
# n the cell's validated grasps, rounded down to 0.1 and floored at 0. ga_beats_random: the
# committed GA rate is ahead of random sampling's by more than two standard errors of the
# difference (5.16 vs 0.30 %, SE 0.72 points), so CI fails if the GA stops beating it.
table1:
  A:
    ga: {committed: 5.16, n: 1008, floor: 3.0}        # 5.16 - 3 * 0.70
    random: {committed: 0.30, n: 1008, floor: 0.0}    # 0.30 - 3 * 0.17 < 0
    ga_beats_random: true
table3_table:
  "1": {committed: 50.00, n: 16, floor: 12.5}         # 50.00 - 3 * 12.50
  "2": {committed: 25.00, n: 16, floor: 0.0}          # 25.00 - 3 * 10.83 < 0
  "3": {committed: 0.00, n: 16, floor: 0.0}
  4A: {committed: 58.75, n: 80, floor: 42.2}          # 58.75 - 3 * 5.50
