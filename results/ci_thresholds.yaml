# Success-rate floors for the CI regression (tests/protocol/regression_test.cc), written by
# scripts/ci_thresholds.py from the committed tables in results/full/ (see results/README.md).
# The CI regression (tests/protocol/regression_test.cc) reruns Table I for the objects named here and
# the grasp tables in scenes 1-3 and in the first REGRESSION_SCENES generated scenes of the 4X
# groups named here, with the bench seed of the full run (so its Table I and its scenes are the
# full run's own). Each floor is the committed percent minus 3 standard errors of the cell the
# regression measures, rounded down to 0.1 and floored at 0:
# - a Table I cell or a single scene (1-3): SE = 100 sqrt(p (1 - p) / n), n its validated grasps;
# - a 4X cell, the mean over REGRESSION_SCENES scenes of each scene's percent: SE = the larger of
#   that binomial SE (n = the grasps of those scenes) and the standard deviation of the per-scene
#   percents over the full run's scenes divided by sqrt(REGRESSION_SCENES).
# ga_beats_random is set where the committed GA rate is ahead of random sampling's by more than
# two standard errors of the difference.
table1:
  A:
    ga: {committed: 33.13, n: 1008, floor: 28.6}    # 33.13 - 3 * 1.48
    random: {committed: 15.48, n: 1008, floor: 12.0}    # 15.48 - 3 * 1.14
    ga_beats_random: true    # 33.13 vs 15.48, SE of the difference 1.87
  D:
    ga: {committed: 35.52, n: 1008, floor: 30.9}    # 35.52 - 3 * 1.51
    random: {committed: 29.27, n: 1008, floor: 24.9}    # 29.27 - 3 * 1.43
    ga_beats_random: true    # 35.52 vs 29.27, SE of the difference 2.08
table3_table:
  "1": {committed: 25.00, n: 16, floor: 0.0}    # 25.00 - 3 * 10.83 < 0
  "2": {committed: 18.75, n: 16, floor: 0.0}    # 18.75 - 3 * 9.76 < 0
  "3": {committed: 6.25, n: 16, floor: 0.0}    # 6.25 - 3 * 6.05 < 0
  "4A": {committed: 65.69, n: 80, floor: 21.7}    # 65.69 - 3 * 14.64 (SE over 5 of the 100 scenes)
  "4D": {committed: 71.88, n: 80, floor: 34.1}    # 71.88 - 3 * 12.58 (SE over 5 of the 100 scenes)
