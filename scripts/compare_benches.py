#!/usr/bin/env python3
"""Compare two benches of the same scenes, the scene as the unit (paired).

    scripts/compare_benches.py BASE_DIR OTHER_DIR [--experiment table2] [--method ga]

For each object, the scenes both benches ran: the mean over scenes of each bench's per-scene
success rate, their difference (OTHER - BASE), the standard error of the paired differences
and z = difference / SE. A run's grasps are not independent trials; the scene is the unit.
Reads complete jobs only (scripts/raw_rows.py).
"""

import argparse
import collections
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import raw_rows  # noqa: E402


def per_scene(folder, experiment, method):
    rates = collections.defaultdict(lambda: collections.defaultdict(list))
    for r in raw_rows.complete_rows([folder]):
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("base")
    ap.add_argument("other")
    ap.add_argument("--experiment", default="table2")
    ap.add_argument("--method", default="ga")
    args = ap.parse_args()
    rows = compare(per_scene(args.base, args.experiment, args.method), per_scene(args.other, args.experiment, args.method))
    print("object,scenes,base,other,difference,se,z")
    for obj, n, a, b, d, se, z in rows:
        print("%s,%d,%.1f,%.1f,%+.1f,%.1f,%.2f" % (obj, n, a, b, d, se, z))


if __name__ == "__main__":
    main()
