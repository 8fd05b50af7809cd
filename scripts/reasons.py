#!/usr/bin/env python3
"""Why validated grasps failed, from a bench's raw rows (one or many shard directories):
percent of each validation `reason` per experiment, scene group and method.

    scripts/reasons.py DIR [DIR...]
"""
import csv
import sys
from collections import Counter, defaultdict

from raw_rows import open_text, raw_files, usage_error

REASONS = ["ok", "not_force_closure", "too_few_contacts", "start_in_collision", "obstacle_collision", "no_candidate", "error"]


def main():
    if len(sys.argv) >= 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        sys.exit(0)
    if len(sys.argv) < 2:
        usage_error("usage: scripts/reasons.py DIR [DIR...]")
    files = raw_files(sys.argv[1:])
    if not files:
        usage_error("no raw rows (raw-K-of-N.csv[.xz]) in " + ", ".join(sys.argv[1:]))
    counts = defaultdict(Counter)
    for f in files:
        with open_text(f) as fh:
            for r in csv.DictReader(fh):
                group = r["scene"][:2] if r["scene"].startswith("4") else r["scene"]
                counts[(r["experiment"], group, r["method"])][r["reason"]] += 1
    print("| experiment | scene | method | validated | " + " | ".join(REASONS) + " |")
    print("|---|---|---|---|" + "---|" * len(REASONS))
    for key in sorted(counts):
        c = counts[key]
        n = sum(c.values())
        print(f"| {' | '.join(key)} | {n} | " + " | ".join(f"{100 * c[x] / n:.1f}" for x in REASONS) + " |")


if __name__ == "__main__":
    main()
