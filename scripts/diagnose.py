#!/usr/bin/env python3
"""Which term of the cost fails to predict validity: success against each diagnostic of the raw
rows (version 2), per object and method, and why grasps failed.

    scripts/diagnose.py BENCH_DIR... [--experiment table2] [--methods ga,random,seed]

For every (hand, experiment, object, method) with enough grasps, and every term (the cost C, its
parts F, S and X, the share of hull matches, snap's displacement and turn, refinement's back-off):
the Spearman correlation of the term with success (negative: a lower value predicts a valid grasp,
as a cost should), and the percent valid per decile of the term's value (tied values share a
decile, so a decile may be empty: '-'). Grasps with a non-finite term are left out of that term's
line. Then the reasons and their details. Complete jobs only, as `graspsynth tables` reads them;
files of the first raw-row version (no diagnostics) are skipped with a message. Grasps of one run
are near copies, and scenes differ in difficulty, so these describe where success comes from;
they are not tests.
"""
import argparse
import math
import sys
from collections import Counter, defaultdict

from raw_rows import complete_rows

TERMS = ["cost", "F", "S", "X", "hull_share", "snap_mm", "snap_deg", "backoff_mm"]


def ranks(values):
    """Average ranks (1-based) of values, ties sharing their mean rank."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return r


def spearman(x, y):
    if len(x) < 3:
        return float("nan")
    rx, ry = ranks(x), ranks(y)
    mx, my = sum(rx) / len(rx), sum(ry) / len(ry)
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sx = math.sqrt(sum((a - mx) ** 2 for a in rx))
    sy = math.sqrt(sum((b - my) ** 2 for b in ry))
    return sxy / (sx * sy) if sx > 0 and sy > 0 else float("nan")


def number(text):
    try:
        x = float(text)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dirs", nargs="+", metavar="BENCH_DIR")
    ap.add_argument("--experiment", default=None, help="only this experiment (table1, table2, fig9)")
    ap.add_argument("--methods", default="ga,random,seed", help="comma-separated methods with a cost")
    args = ap.parse_args()
    methods = set(args.methods.split(","))
    rows = complete_rows(args.dirs)
    old = sum(1 for r in rows if r["_version"] < 2)
    if old:
        print(f"diagnose: {old} rows of the first raw-row version (no diagnostics) skipped", file=sys.stderr)
    rows = [r for r in rows if r["_version"] >= 2]
    if not rows:
        sys.exit("diagnose: no raw rows with diagnostics in " + ", ".join(args.dirs))
    groups = defaultdict(list)
    for r in rows:
        if r["reason"] in ("error", "no_candidate") or r["method"] not in methods:
            continue
        if args.experiment and r["experiment"] != args.experiment:
            continue
        groups[(r["hand"], r["experiment"], r["object"], r["method"])].append(r)
    for (hand, experiment, obj, method), rs in sorted(groups.items()):
        valid = [r["valid"] == "1" for r in rs]
        print(f"\n## {hand}, {experiment}, object {obj}, method {method}: {len(rs)} grasps, "
              f"{100 * sum(valid) / len(rs):.1f} % valid\n")
        if all(valid) or not any(valid):
            print("(all valid or none: nothing to correlate)")
        print("| term | n | Spearman ρ (term, valid) | % valid per decile, lowest first |")
        print("|---|---|---|---|")
        for term in TERMS:
            pairs = [(number(r[term]), v) for r, v in zip(rs, valid)]
            pairs = [(x, v) for x, v in pairs if x is not None]
            if len(pairs) < 10:
                continue
            xs = [p[0] for p in pairs]
            if min(xs) == max(xs):
                print(f"| {term} | {len(pairs)} | – (constant {xs[0]:g}) | |")
                continue
            rho = spearman(xs, [1.0 if p[1] else 0.0 for p in pairs])
            # Deciles by value: a value's decile from its average rank, so ties share one.
            bins = [[0, 0] for _ in range(10)]
            for r, (_, v) in zip(ranks(xs), pairs):
                b = min(9, int((r - 1) * 10 / len(pairs)))
                bins[b][0] += 1
                bins[b][1] += v
            deciles = " ".join(f"{100 * v / n:.0f}" if n else "-" for n, v in bins)
            shown = "–" if math.isnan(rho) else f"{rho:+.2f}"
            print(f"| {term} | {len(pairs)} | {shown} | {deciles} |")
        sets = Counter(r["fit_set"] or "-" for r in rs)
        print("\nfit set: " + ", ".join(f"{k} {n}" for k, n in sorted(sets.items())))
        reasons = Counter((r["reason"], r["reason_detail"]) for r in rs)
        print("reasons: " + ", ".join(f"{reason}{'/' + detail if detail else ''} {n}" for (reason, detail), n in reasons.most_common()))
        touches = Counter((r["touch_link"], r["touch_body"]) for r in rs if r["touch_body"])
        if touches:
            print("first touches: " + ", ".join(f"{link} on {body} {n}" for (link, body), n in touches.most_common(6)))


if __name__ == "__main__":
    main()
