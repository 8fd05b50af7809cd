# Success-rate floors for the CI regression (tests/bench/regression_test.cc), written by
# scripts/ci_thresholds.py from the committed tables in results/reduced/ (see results/README.md).
# The CI regression (tests/bench/regression_test.cc) reruns exactly the cells written here, with
# the same bench seed, so an unchanged tool reproduces the committed numbers to the grasp; the
# floors leave room for a change that moves them by chance rather than by breaking something.
# floor = committed percent - 3 standard errors of the cell, SE = 100 sqrt(p (1 - p) / n), n the
# cell's validated grasps, rounded down to 0.1 and floored at 0. ga_beats_random is set where the
# committed GA rate is ahead of random sampling's by more than two standard errors of the
# difference.
table1:
  A:
    ga: {committed: 32.64, n: 1008, floor: 28.2}    # 32.64 - 3 * 1.48
    random: {committed: 15.48, n: 1008, floor: 12.0}    # 15.48 - 3 * 1.14
    ga_beats_random: true    # 32.64 vs 15.48, SE of the difference 1.87
  D:
    ga: {committed: 35.52, n: 1008, floor: 30.9}    # 35.52 - 3 * 1.51
    random: {committed: 29.27, n: 1008, floor: 24.9}    # 29.27 - 3 * 1.43
    ga_beats_random: true    # 35.52 vs 29.27, SE of the difference 2.08
table3_table:
  "1": {committed: 25.00, n: 16, floor: 0.0}    # 25.00 - 3 * 10.83 < 0
  "2": {committed: 18.75, n: 16, floor: 0.0}    # 18.75 - 3 * 9.76 < 0
  "3": {committed: 6.25, n: 16, floor: 0.0}    # 6.25 - 3 * 6.05 < 0
  "4A": {committed: 56.25, n: 80, floor: 39.6}    # 56.25 - 3 * 5.55
  "4D": {committed: 80.00, n: 80, floor: 66.5}    # 80.00 - 3 * 4.47
