# Success-rate floors for every cell of the committed Tables I-III, written by
# scripts/ci_thresholds.py from results/full/ (see results/README.md).
#
# Every cell of Tables I-III gets a floor: the committed percent minus 2 standard errors, rounded
# down to 0.1; where that is below 0, one valid grasp of the cell's validated ones (so a floor is 0
# only where nothing valid is committed).
# The test CommittedResults.EveryTableCellIsAtOrAboveItsFloor (tests/protocol/bench_test.cc) fails
# when a committed table has a cell without a floor or below it, so lowering a success rate takes an
# explicit, visible change of this file. The behaviour itself is guarded by the golden rows
# (tests/protocol/golden_rows_test.cc). ga_beats_random says whether the GA's lead in Table I is
# significant with the run as the unit (z_vs_random >= 2).
barrett:
  table1:
    A:
      ga: {committed: 26.69, se: 5.32, floor: 16.0}    # 26.69 - 2 * 5.32
      random: {committed: 29.49, se: 0.26, floor: 28.9}    # 29.49 - 2 * 0.26
      ga_beats_random: false    # z = -0.53, the run as the unit
    B:
      ga: {committed: 89.58, se: 3.57, floor: 82.4}    # 89.58 - 2 * 3.57
      random: {committed: 53.91, se: 0.53, floor: 52.8}    # 53.91 - 2 * 0.53
      ga_beats_random: true    # z = 9.88, the run as the unit
    C:
      ga: {committed: 96.73, se: 2.23, floor: 92.2}    # 96.73 - 2 * 2.23
      random: {committed: 63.85, se: 0.48, floor: 62.8}    # 63.85 - 2 * 0.48
      ga_beats_random: true    # z = 14.43, the run as the unit
    D:
      ga: {committed: 60.02, se: 5.37, floor: 49.2}    # 60.02 - 2 * 5.37
      random: {committed: 60.05, se: 0.40, floor: 59.2}    # 60.05 - 2 * 0.40
      ga_beats_random: false    # z = -0.01, the run as the unit
  table2:
    "1": {committed: 33.54, se: 7.15, floor: 19.2}    # 33.54 - 2 * 7.15
    "2": {committed: 0.21, se: 0.21, floor: 0.2}    # 0.21 - 2 * 0.21 < 0; at least 1 valid of 480
    "3": {committed: 21.46, se: 6.64, floor: 8.1}    # 21.46 - 2 * 6.64
    "4A": {committed: 30.33, se: 1.88, floor: 26.5}    # 30.33 - 2 * 1.88
    "4B": {committed: 78.71, se: 2.66, floor: 73.3}    # 78.71 - 2 * 2.66
    "4C": {committed: 71.66, se: 3.25, floor: 65.1}    # 71.66 - 2 * 3.25
    "4D": {committed: 75.41, se: 1.21, floor: 72.9}    # 75.41 - 2 * 1.21
  table3:
    "1":
      primitives: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
      table: {committed: 56.25, se: 12.40, floor: 31.4}    # 56.25 - 2 * 12.40
      table_own: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
    "2":
      primitives: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
      table: {committed: 31.25, se: 11.59, floor: 8.0}    # 31.25 - 2 * 11.59
      table_own: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
    "3":
      primitives: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
      table: {committed: 12.50, se: 8.27, floor: 6.2}    # 12.50 - 2 * 8.27 < 0; at least 1 valid of 16
      table_own: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
    "4A":
      primitives: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
      table: {committed: 67.25, se: 2.57, floor: 62.1}    # 67.25 - 2 * 2.57
      table_own: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
    "4B":
      primitives: {committed: 10.44, se: 0.53, floor: 9.3}    # 10.44 - 2 * 0.53
      table: {committed: 66.50, se: 2.71, floor: 61.0}    # 66.50 - 2 * 2.71
      table_own: {committed: 67.75, se: 2.40, floor: 62.9}    # 67.75 - 2 * 2.40
    "4C":
      primitives: {committed: 9.31, se: 0.49, floor: 8.3}    # 9.31 - 2 * 0.49
      table: {committed: 68.69, se: 2.53, floor: 63.6}    # 68.69 - 2 * 2.53
      table_own: {committed: 59.88, se: 2.77, floor: 54.3}    # 59.88 - 2 * 2.77
    "4D":
      primitives: {committed: 2.70, se: 0.13, floor: 2.4}    # 2.70 - 2 * 0.13
      table: {committed: 67.62, se: 2.44, floor: 62.7}    # 67.62 - 2 * 2.44
      table_own: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
