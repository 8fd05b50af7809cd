#!/usr/bin/env python3
"""Compare two benches of the same scenes, the scene as the unit (paired).

    scripts/compare_benches.py BASE_DIR OTHER_DIR [--experiment table2] [--method ga]
    scripts/compare_benches.py BASE_DIR[,DIR...] OTHER_DIR[,DIR...] --rows


For each object, the scenes both benches ran: the mean over scenes of each bench's per-scene
success rate, their difference (OTHER - BASE), the standard error of the paired differences
and z = difference / SE. A run's grasps are not independent trials; the scene is the unit.
Reads complete jobs only (scripts/raw_rows.py). Each side may be several shard folders, comma-
separated.

With --rows (two runs of the same protocol and seeds, e.g. before and after a fix): every row
paired by (hand, experiment, scene, method, run, rank); per experiment and method, how many rows
changed validity (lost, gained), then the commonest changes of reason. Counts, not rates: no
statement about significance is made from them.
"""

import argparse
import collections
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import raw_rows  # noqa: E402


def per_scene(folders, experiment, method):
    rates = collections.defaultdict(lambda: collections.defaultdict(list))
    for r in raw_rows.complete_rows(folders):
        if r["experiment"] == experiment and r["method"] == method:
            rates[r["object"]][r["scene"]].append(r["valid"] == "1")
    return {o: {s: sum(v) / len(v) for s, v in scenes.items()} for o, scenes in rates.items()}


def compare(base, other):
    out = []
    for obj in sorted(set(base) & set(other)):
        scenes = sorted(set(base[obj]) & set(other[obj]))
        if not scenes:
            continue
        a = [base[obj][s] for s in scenes]
        b = [other[obj][s] for s in scenes]
        d = [y - x for x, y in zip(a, b)]
        n = len(d)
        mean, se = raw_rows.mean_se(d)
        z = mean / se if se > 0 else float("nan")
        out.append((obj, n, 100 * sum(a) / n, 100 * sum(b) / n, 100 * mean, 100 * se, z))
    return out


def paired_rows(base_folders, other_folders):
    def keyed(folders):
        return {(r["hand"], r["experiment"], r["scene"], r["method"], r["run"], r["rank"]): (r["valid"], r["reason"])
                for r in raw_rows.complete_rows(folders)}
    base, other = keyed(base_folders), keyed(other_folders)
    common = base.keys() & other.keys()
    print(f"rows: base {len(base)}, other {len(other)}, paired {len(common)}")
    print("experiment,method,rows,changed,lost,gained")
    per = collections.Counter()
    lost, gained, reasons = collections.Counter(), collections.Counter(), collections.Counter()
    for k in common:
        group = (k[1], k[3])
        per[group] += 1
        (vb, rb), (vo, ro) = base[k], other[k]
        if vb != vo:
            (lost if vb == "1" else gained)[group] += 1
        if rb != ro:
            reasons[(k[3], rb, ro)] += 1
    for g in sorted(per):
        print(f"{g[0]},{g[1]},{per[g]},{lost[g] + gained[g]},{lost[g]},{gained[g]}")
    print("method,base reason,other reason,rows")
    for (method, rb, ro), n in reasons.most_common(15):
        print(f"{method},{rb},{ro},{n}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("base")
    ap.add_argument("other")
    ap.add_argument("--experiment", default="table2")
    ap.add_argument("--method", default="ga")
    ap.add_argument("--rows", action="store_true", help="pair every row and count changes of validity and reason")
    args = ap.parse_args()
    base, other = args.base.split(","), args.other.split(",")
    if args.rows:
        paired_rows(base, other)
        return
    rows = compare(per_scene(base, args.experiment, args.method), per_scene(other, args.experiment, args.method))
    print("object,scenes,base,other,difference,se,z")
    for obj, n, a, b, d, se, z in rows:
        print("%s,%d,%.1f,%.1f,%+.1f,%.1f,%.2f" % (obj, n, a, b, d, se, z))


if __name__ == "__main__":
    main()
