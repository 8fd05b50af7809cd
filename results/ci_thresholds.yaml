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
      ga: {committed: 33.13, se: 5.40, floor: 22.3}    # 33.13 - 2 * 5.40
      random: {committed: 15.48, se: 1.14, floor: 13.2}    # 15.48 - 2 * 1.14
      ga_beats_random: true    # z = 3.20, the run as the unit
    B:
      ga: {committed: 89.78, se: 3.73, floor: 82.3}    # 89.78 - 2 * 3.73
      random: {committed: 54.96, se: 1.57, floor: 51.8}    # 54.96 - 2 * 1.57
      ga_beats_random: true    # z = 8.61, the run as the unit
    C:
      ga: {committed: 65.08, se: 5.54, floor: 54.0}    # 65.08 - 2 * 5.54
      random: {committed: 55.36, se: 1.57, floor: 52.2}    # 55.36 - 2 * 1.57
      ga_beats_random: false    # z = 1.69, the run as the unit
    D:
      ga: {committed: 35.52, se: 5.64, floor: 24.2}    # 35.52 - 2 * 5.64
      random: {committed: 29.27, se: 1.43, floor: 26.4}    # 29.27 - 2 * 1.43
      ga_beats_random: false    # z = 1.07, the run as the unit
  table2:
    "1": {committed: 40.21, se: 8.64, floor: 22.9}    # 40.21 - 2 * 8.64
    "2": {committed: 32.08, se: 8.46, floor: 15.1}    # 32.08 - 2 * 8.46
    "3": {committed: 26.46, se: 6.41, floor: 13.6}    # 26.46 - 2 * 6.41
    "4A": {committed: 32.69, se: 1.30, floor: 30.0}    # 32.69 - 2 * 1.30
    "4B": {committed: 51.37, se: 2.33, floor: 46.7}    # 51.37 - 2 * 2.33
    "4C": {committed: 39.17, se: 2.03, floor: 35.1}    # 39.17 - 2 * 2.03
    "4D": {committed: 23.31, se: 1.57, floor: 20.1}    # 23.31 - 2 * 1.57
  table3:
    "1":
      primitives: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
      table: {committed: 25.00, se: 10.83, floor: 3.3}    # 25.00 - 2 * 10.83
    "2":
      primitives: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
      table: {committed: 18.75, se: 9.76, floor: 6.2}    # 18.75 - 2 * 9.76 < 0; at least 1 valid of 16
    "3":
      primitives: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
      table: {committed: 6.25, se: 6.05, floor: 6.2}    # 6.25 - 2 * 6.05 < 0; at least 1 valid of 16
    "4A":
      primitives: {committed: 0.00, se: 0.00, floor: 0.0}    # 0.00 - 2 * 0.00; nothing valid committed
      table: {committed: 65.69, se: 3.27, floor: 59.1}    # 65.69 - 2 * 3.27
    "4B":
      primitives: {committed: 13.86, se: 0.73, floor: 12.4}    # 13.86 - 2 * 0.73
      table: {committed: 65.69, se: 2.98, floor: 59.7}    # 65.69 - 2 * 2.98
    "4C":
      primitives: {committed: 14.27, se: 0.68, floor: 12.9}    # 14.27 - 2 * 0.68
      table: {committed: 73.44, se: 2.76, floor: 67.9}    # 73.44 - 2 * 2.76
    "4D":
      primitives: {committed: 3.90, se: 0.19, floor: 3.5}    # 3.90 - 2 * 0.19
      table: {committed: 71.88, se: 2.81, floor: 66.2}    # 71.88 - 2 * 2.81
