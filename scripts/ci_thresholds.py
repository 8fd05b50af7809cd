#!/usr/bin/env python3
"""Derives results/ci_thresholds.yaml from the committed full results.

    scripts/ci_thresholds.py [TABLES_DIR] > results/ci_thresholds.yaml

TABLES_DIR (default results/full) holds the tables of the full protocol, as `graspsynth tables`
writes them, with each cell's standard error (the se column: the run is the unit in Table I and
for scenes 1-3, the scene for the 4X groups; a single run's is binomial over its grasps).

Every cell of Tables I-III gets a floor: the committed percent minus 2 standard errors, rounded
down to 0.1; where that is below 0, one valid grasp of the cell's validated ones (so a floor is 0
only where nothing valid is committed).
The test CommittedResults.EveryTableCellIsAtOrAboveItsFloor (tests/protocol/bench_test.cc) fails
when a committed table has a cell without a floor or below it, so lowering a success rate takes an
explicit, visible change of this file. The behaviour itself is guarded by the golden rows
(tests/protocol/golden_rows_test.cc). ga_beats_random says whether the GA's lead in Table I is
significant with the run as the unit (z_vs_random >= 2).
"""
import argparse
import math
import sys
from pathlib import Path

from raw_rows import read_rows


def tenths_below(x):
    return max(0.0, math.floor(x * 10 + 1e-9) / 10)


def cell(row):
    p, se, n = float(row["percent"]), float(row["se"] or 0), int(row["validated"])
    floor = tenths_below(p - 2 * se)
    note = f"{p:.2f} - 2 * {se:.2f}"
    if floor == 0 and p > 0:
        floor = tenths_below(100 / n)  # at least one valid grasp of its n
        note += f" < 0; at least 1 valid of {n}"
    elif p == 0:
        note += "; nothing valid committed"
    return f"{{committed: {p:.2f}, se: {se:.2f}, floor: {floor:.1f}}}", note


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tables", nargs="?", default="results/full", metavar="TABLES_DIR",
                    help="the tables of the full protocol (default results/full)")
    tables = Path(ap.parse_args().tables)
    if not (tables / "table1_ga_vs_random.csv").is_file():
        sys.exit(f"ci_thresholds.py: {tables}/table1_ga_vs_random.csv: no such file (give the folder `graspsynth tables` wrote)")
    t1 = read_rows(tables / "table1_ga_vs_random.csv")
    t2 = read_rows(tables / "table2_scenes.csv")
    t3 = read_rows(tables / "table3_baselines.csv")
    print("# Success-rate floors for every cell of the committed Tables I-III, written by")
    print(f"# scripts/ci_thresholds.py from {tables}/ (see results/README.md).")
    for line in __doc__.strip().splitlines()[7:]:
        print("#" + (" " + line if line else ""))
    for hand in sorted({r["hand"] for r in t1 + t2 + t3}):
        print(f"{hand}:")
        print("  table1:")
        for o in sorted({r["object"] for r in t1 if r["hand"] == hand}):
            print(f"    {o}:")
            rows = {r["method"]: r for r in t1 if r["hand"] == hand and r["object"] == o}
            for method, r in sorted(rows.items()):
                value, note = cell(r)
                print(f"      {method}: {value}    # {note}")
            if "ga" in rows and rows["ga"]["z_vs_random"]:
                z = float(rows["ga"]["z_vs_random"])
                print(f"      ga_beats_random: {'true' if z >= 2 else 'false'}    # z = {z:.2f}, the run as the unit")
        print("  table2:")
        for r in [r for r in t2 if r["hand"] == hand]:
            value, note = cell(r)
            print(f"    \"{r['scene']}\": {value}    # {note}")
        print("  table3:")
        for scene in [r["scene"] for r in t2 if r["hand"] == hand]:
            rows = [r for r in t3 if r["hand"] == hand and r["scene"] == scene and r["method"] != "ga"]
            if not rows:
                continue
            print(f"    \"{scene}\":")
            for r in rows:
                value, note = cell(r)
                print(f"      {r['method']}: {value}    # {note}")


if __name__ == "__main__":
    main()
