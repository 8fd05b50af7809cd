#!/usr/bin/env python3
"""Derives results/ci_thresholds.yaml from the committed full results.

    scripts/ci_thresholds.py [--protocol FILE] [TABLES_DIR [BENCH_DIR...]] > results/ci_thresholds.yaml

TABLES_DIR (default results/full) holds the tables of the full protocol; BENCH_DIR (default
TABLES_DIR/bench/*) its raw rows (.csv or .csv.xz), for the spread of the grasp tables' rate across scenes.
FILE (default configs/regression.yaml) is the regression's protocol: its objects are the Table I
objects, its table2.handmade scenes and the 4X groups of its objects the grasp-table scenes, and
its table2.generated is REGRESSION_SCENES; the grasps a table replays per scene are
configs/paper.yaml's baselines.table_replay (the regression runs with the paper's parameters).

The CI regression (tests/protocol/regression_test.cc) reruns Table I for the objects named here and
the grasp tables in scenes 1-3 and in the first REGRESSION_SCENES generated scenes of the 4X
groups named here, with the bench seed of the full run (so its Table I and its scenes are the
full run's own). Each floor is the committed percent minus 3 standard errors of the cell the
regression measures, rounded down to 0.1 and floored at 0:
- a Table I cell or a single scene (1-3): SE = 100 sqrt(p (1 - p) / n), n its validated grasps;
- a 4X cell, the mean over REGRESSION_SCENES scenes of each scene's percent: SE = the larger of
  that binomial SE (n = the grasps of those scenes) and the standard deviation of the per-scene
  percents over the full run's scenes divided by sqrt(REGRESSION_SCENES).
ga_beats_random is set where the committed GA rate is ahead of random sampling's by more than
two standard errors of the difference.
"""
import argparse
import glob
import math
import statistics
import sys
from collections import defaultdict
from pathlib import Path

from protocol import REGRESSION, load_params, load_protocol
from raw_rows import raw_files, read_rows


def regression_slice(path):
    """From the regression's protocol file: the Table I objects (the exact polyhedron A and the
    concave mesh D, contacts on its true surface, take about 4 minutes; all four take 10, B's
    validation is the slowest), the grasp-table scenes (1-3, and 4X-000.. of the 4X groups), the
    generated scenes per 4X group (the regression's --scenes), and the grasps a grasp table
    replays per scene (configs/paper.yaml's; the regression runs with the paper's parameters)."""
    p = load_protocol(path)
    for table, methods in (("table1", ("ga", "random")), ("table2", ("table",))):
        for m in methods:
            if not p[table]["methods"].get(m):
                sys.exit(f"ci_thresholds: {path} runs no {m} in {table}, whose floors this derives")
    table3_scenes = [s["id"] for s in p["table2"]["handmade"]] + ["4" + o for o in p["objects"]]
    return p["objects"], table3_scenes, int(p["table2"]["generated"]), int(load_params()["baselines.table_replay"])


def se(percent, n):
    p = percent / 100
    return 100 * math.sqrt(p * (1 - p) / n) if n > 0 else 0.0


def floor_of(percent, s):
    return max(0.0, math.floor((percent - 3 * s) * 10 + 1e-9) / 10)


def cell(percent, n, s=None):
    s = se(percent, n) if s is None else s
    note = f"{percent:.2f} - 3 * {s:.2f}" + (" < 0" if percent - 3 * s < 0 else "")
    return f"{{committed: {percent:.2f}, n: {n}, floor: {floor_of(percent, s):.1f}}}", note


def table_percents_by_scene(bench_dirs):
    """(group, scene) -> percent of the grasp tables' replayed grasps, from raw rows."""
    counts = defaultdict(lambda: [0, 0])
    for f in raw_files(bench_dirs):
        for r in read_rows(f):
            if r["experiment"] == "table2" and r["method"] == "table" and r["hand"] == "barrett":
                c = counts[r["scene"]]
                c[0] += 1
                c[1] += r["valid"] == "1"
    by_group = defaultdict(list)
    for scene, (validated, valid) in counts.items():
        by_group[scene[:2]].append(100 * valid / validated)
    return by_group


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--protocol", default=str(REGRESSION), metavar="FILE", help="the regression's protocol")
    ap.add_argument("tables", nargs="?", default="results/full", metavar="TABLES_DIR")
    ap.add_argument("bench_dirs", nargs="*", metavar="BENCH_DIR")
    args = ap.parse_intermixed_args()
    objects, table3_scenes, regression_scenes, table_replay = regression_slice(args.protocol)
    tables = Path(args.tables)
    bench_dirs = args.bench_dirs or sorted(glob.glob(str(tables / "bench" / "*")))
    t1 = {(r["object"], r["method"]): r for r in read_rows(tables / "table1_ga_vs_random.csv") if r["hand"] == "barrett"}
    t3 = {(r["scene"], r["method"]): r for r in read_rows(tables / "table3_baselines.csv") if r["hand"] == "barrett"}
    per_scene = table_percents_by_scene(bench_dirs)
    print(f"# Success-rate floors for the CI regression (tests/protocol/regression_test.cc), written by")
    print(f"# scripts/ci_thresholds.py from the committed tables in {tables}/ (see results/README.md).")
    doc = __doc__.strip().splitlines()
    for line in doc[next(i for i, l in enumerate(doc) if l.startswith("The CI regression")):]:
        print("#" + (" " + line if line else ""))
    print("table1:")
    for o in objects:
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
    for s in table3_scenes:
        r = t3[(s, "table")]
        percent = float(r["percent"])
        if s.startswith("4"):
            n = regression_scenes * table_replay
            spread = per_scene.get(s, [])
            if len(spread) < 2:
                sys.exit(f"ci_thresholds: no per-scene raw rows for {s} in {bench_dirs}")
            s_scenes = statistics.stdev(spread) / math.sqrt(regression_scenes)
            value, note = cell(percent, n, max(se(percent, n), s_scenes))
            note += f" (SE over {regression_scenes} of the {len(spread)} scenes)"
        else:
            value, note = cell(percent, int(r["validated"]))
        print(f"  \"{s}\": {value}    # {note}")


if __name__ == "__main__":
    main()
