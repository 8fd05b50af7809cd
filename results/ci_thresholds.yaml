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
      ga: {committed: 89.48, se: 3.59, floor: 82.3}    # 89.48 - 2 * 3.59
      random: {committed: 53.75, se: 0.55, floor: 52.6}    # 53.75 - 2 * 0.55
      ga_beats_random: true    # z = 9.84, the run as the unit
    C:
      ga: {committed: 96.73, se: 2.23, floor: 92.2}    # 96.73 - 2 * 2.23
      random: {committed: 63.68, se: 0.49, floor: 62.7}    # 63.68 - 2 * 0.49
      ga_beats_random: true    # z = 14.50, the run as the unit
    D:
      ga: {committed: 60.12, se: 5.38, floor: 49.3}    # 60.12 - 2 * 5.38
      random: {committed: 60.04, se: 0.39, floor: 59.2}    # 60.04 - 2 * 0.39
      ga_beats_random: false    # z = 0.01, the run as the unit
  table2:
    "1": {committed: 33.54, se: 7.15, floor: 19.2}    # 33.54 - 2 * 7.15
    "2": {committed: 0.21, se: 0.21, floor: 0.2}    # 0.21 - 2 * 0.21 < 0; at least 1 valid of 480
    "3": {committed: 21.46, se: 6.64, floor: 8.1}    # 21.46 - 2 * 6.64
    "4A": {committed: 30.33, se: 1.88, floor: 26.5}    # 30.33 - 2 * 1.88
    "4B": {committed: 78.70, se: 2.66, floor: 73.3}    # 78.70 - 2 * 2.66
    "4C": {committed: 71.40, se: 3.26, floor: 64.8}    # 71.40 - 2 * 3.26
    "4D": {committed: 75.43, se: 1.21, floor: 73.0}    # 75.43 - 2 * 1.21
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
      table: {committed: 64.12, se: 2.64, floor: 58.8}    # 64.12 - 2 * 2.64
      table_own: {committed: 67.75, se: 2.40, floor: 62.9}    # 67.75 - 2 * 2.40
    "4C":
      primitives: {committed: 9.17, se: 0.49, floor: 8.1}    # 9.17 - 2 * 0.49
      table: {committed: 68.12, se: 2.75, floor: 62.6}    # 68.12 - 2 * 2.75
      table_own: {committed: 58.81, se: 2.83, floor: 53.1}    # 58.81 - 2 * 2.83
    "4D":
      primitives: {committed: 2.86, se: 0.14, floor: 2.5}    # 2.86 - 2 * 0.14
      table: {committed: 67.88, se: 2.36, floor: 63.1}    # 67.88 - 2 * 2.36
      table_own: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
