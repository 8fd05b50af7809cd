#!/usr/bin/env python3
"""Derives results/ci_thresholds.yaml from committed tables (results/reduced by default).

    scripts/ci_thresholds.py [TABLES_DIR] > results/ci_thresholds.yaml

The CI regression (tests/bench/regression_test.cc) reruns exactly the cells written here, with
the same bench seed, so an unchanged tool reproduces the committed numbers to the grasp; the
floors leave room for a change that moves them by chance rather than by breaking something.
floor = committed percent - 3 standard errors of the cell, SE = 100 sqrt(p (1 - p) / n), n the
cell's validated grasps, rounded down to 0.1 and floored at 0. ga_beats_random is set where the
committed GA rate is ahead of random sampling's by more than two standard errors of the
difference.
"""
import csv
import math
import sys
from pathlib import Path

# The regression bench runs these objects: the exact polyhedron and the concave mesh (contacts on
# its true surface), about 4 minutes; all four take 10 (B's validation is the slowest).
TABLE1_OBJECTS = ["A", "D"]
TABLE3_SCENES = ["1", "2", "3", "4A", "4D"]  # grasp tables: scenes 1-3, means of 4X-000..004


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def se(percent, n):
    p = percent / 100
    return 100 * math.sqrt(p * (1 - p) / n) if n > 0 else 0.0


def floor_of(percent, n):
    return max(0.0, math.floor((percent - 3 * se(percent, n)) * 10 + 1e-9) / 10)


def cell(percent, n):
    s = se(percent, n)
    note = f"{percent:.2f} - 3 * {s:.2f}" + (" < 0" if percent - 3 * s < 0 else "")
    return f"{{committed: {percent:.2f}, n: {n}, floor: {floor_of(percent, n):.1f}}}", note


def main():
    tables = Path(sys.argv[1] if len(sys.argv) > 1 else "results/reduced")
    t1 = {(r["object"], r["method"]): r for r in rows(tables / "table1_ga_vs_random.csv") if r["hand"] == "barrett"}
    t3 = {(r["scene"], r["method"]): r for r in rows(tables / "table3_baselines.csv") if r["hand"] == "barrett"}
    print(f"# Success-rate floors for the CI regression (tests/bench/regression_test.cc), written by")
    print(f"# scripts/ci_thresholds.py from the committed tables in {tables}/ (see results/README.md).")
    for line in __doc__.strip().splitlines()[4:]:
        print("#" + (" " + line if line else ""))
    print("table1:")
    for o in TABLE1_OBJECTS:
        ga, rnd = t1[(o, "ga")], t1[(o, "random")]
        pg, ng, pr, nr = float(ga["percent"]), int(ga["validated"]), float(rnd["percent"]), int(rnd["validated"])
        diff_se = math.hypot(se(pg, ng), se(pr, nr))
        beats = pg - pr > 2 * diff_se
        print(f"  {o}:")
        for name, p, n in (("ga", pg, ng), ("random", pr, nr)):
            value, note = cell(p, n)
            print(f"    {name}: {value}    # {note}")
        print(f"    ga_beats_random: {'true' if beats else 'false'}    # {pg:.2f} vs {pr:.2f}, SE of the difference {diff_se:.2f}")
    print("table3_table:")
    for s in TABLE3_SCENES:
        r = t3[(s, "table")]
        value, note = cell(float(r["percent"]), int(r["validated"]))
        print(f"  \"{s}\": {value}    # {note}")


if __name__ == "__main__":
    main()
