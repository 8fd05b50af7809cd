#!/usr/bin/env python3
"""Where a bench's time went, from its raw rows (.csv or .csv.xz; one or many shard directories).

    scripts/time_split.py DIR [DIR...]

Per experiment and method: the clearance maps (once per scene), the search or placement
(cost_s, once per run), and validation (validation_s, once per grasp), as CPU seconds of the
runs that made them. Shards run side by side, so their sum exceeds the wall time by about the
number of shards running at once.
"""
import csv
import sys
from collections import defaultdict

from raw_rows import open_text, raw_files, usage_error


def main():
    if len(sys.argv) >= 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        sys.exit(0)
    if len(sys.argv) < 2:
        usage_error("usage: scripts/time_split.py DIR [DIR...]")
    files = raw_files(sys.argv[1:])
    if not files:
        usage_error("no raw rows (raw-K-of-N.csv[.xz]) in " + ", ".join(sys.argv[1:]))
    maps, search, validation, grasps, runs = (defaultdict(float), defaultdict(float), defaultdict(float),
                                              defaultdict(int), defaultdict(int))
    seen_scene, seen_run = set(), set()
    for f in files:
        with open_text(f) as fh:
            for r in csv.DictReader(fh):
                key = (r["experiment"], r["object"], r["method"])
                scene = (r["hand"], r["experiment"], r["scene"])
                if scene not in seen_scene:
                    seen_scene.add(scene)
                    maps[(r["experiment"], r["object"])] += float(r["cylcm_s"]) + float(r["concm_s"])
                run = scene + (r["method"], r["run"])
                if run not in seen_run:
                    seen_run.add(run)
                    runs[key] += 1
                    search[key] += float(r["cost_s"])
                if r["reason"] not in ("no_candidate", "error"):
                    grasps[key] += 1
                    validation[key] += float(r["validation_s"])
    print("| experiment | object | method | runs | search s | validated | validation s | ms per grasp |")
    print("|---|---|---|---|---|---|---|---|")
    total_search = total_validation = 0.0
    for key in sorted(runs):
        n = grasps[key]
        total_search += search[key]
        total_validation += validation[key]
        per = f"{1000 * validation[key] / n:.1f}" if n else "-"
        print(f"| {' | '.join(key)} | {runs[key]} | {search[key]:.0f} | {n} | {validation[key]:.0f} | {per} |")
    total_maps = sum(maps.values())
    print()
    print(f"maps {total_maps:.0f} s ({len(seen_scene)} scenes), search and placement {total_search:.0f} s, "
          f"validation {total_validation:.0f} s; {total_maps + total_search + total_validation:.0f} s in all")


if __name__ == "__main__":
    main()
