#!/usr/bin/env python3
"""Recomputes Tables I-III and Fig. 8 from a bench's raw rows, independently of
lib/protocol/tables.cc, and compares them with the written CSVs (their '#' lines aside).

usage: recompute_tables.py [--protocol FILE] TABLES_DIR BENCH_DIR...   (exit 0 when every table matches)

FILE (default configs/protocol.yaml) gives Fig. 8's count of grasps (fig8.grasps).
"""
import argparse, math, os, sys
from collections import defaultdict

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from protocol import PROTOCOL, load_protocol  # noqa: E402
from raw_rows import complete_rows  # noqa: E402

T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
       2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def fmt(x, digits):
    if isinstance(x, float) and math.isnan(x):
        return "nan"
    return "%.*f" % (digits, x)


def t95(df):
    if df <= 30:
        return T95[df - 1]
    z = 1.959964  # Cornish-Fisher, as the tables document
    return z + (z ** 3 + z) / (4 * df) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * df * df)


def estimate(unit_percents, n, valid):
    """(percent, se, ci95): between-unit for two or more units, binomial over the grasps of one."""
    k = len(unit_percents)
    if k >= 2:
        m = sum(unit_percents) / k
        se = math.sqrt(sum((v - m) ** 2 for v in unit_percents) / (k - 1) / k)
        return m, se, t95(k - 1) * se
    p = valid / n
    if valid == 0 or valid == n:
        return 100 * p, float("nan"), float("nan")
    se = 100 * math.sqrt(p * (1 - p) / n)
    return 100 * p, se, 1.959964 * se


def z_of(a, b):
    se = math.hypot(a[1], b[1])
    return (a[0] - b[0]) / se if math.isfinite(se) and se > 0 else float("nan")


def paired_z(a, b):
    d = [a[s] - b[s] for s in a if s in b]
    if len(d) < 2:
        return float("nan")
    m = sum(d) / len(d)
    se = math.sqrt(sum((x - m) ** 2 for x in d) / (len(d) - 1) / len(d))
    return m / se if se > 0 else float("nan")


def cell(x):
    return "" if math.isnan(x) else "%.2f" % x


def group(scene):
    return scene[:2] if len(scene) > 2 and scene[0] == "4" else scene


def tables(rows, fig8_grasps):
    out = {}
    t1 = defaultdict(lambda: defaultdict(lambda: [0, 0]))
    for r in rows:
        if r["experiment"] == "table1" and r["reason"] != "error":
            c = t1[(r["hand"], r["object"], r["method"])][int(r["run"])]
            c[0] += 1
            c[1] += r["valid"] == "1"
    est1 = {}
    for k, runs in t1.items():
        n, valid = sum(v[0] for v in runs.values()), sum(v[1] for v in runs.values())
        est1[k] = (n, valid, len(runs), estimate([100.0 * v[1] / v[0] for _, v in sorted(runs.items())], n, valid))
    lines = ["hand,object,method,validated,valid,percent,runs,se,ci95,z_vs_random"]
    for k, (n, valid, units, e) in sorted(est1.items()):
        rnd = est1.get((k[0], k[1], "random"))
        z = z_of(e, rnd[3]) if k[2] != "random" and rnd else float("nan")
        lines.append("%s,%s,%s,%d,%d,%s,%d,%s,%s,%s" % (k + (n, valid, fmt(100.0 * valid / n, 2), units, cell(e[1]), cell(e[2]), cell(z))))
    out["table1_ga_vs_random.csv"] = lines
    # Per (hand, method, scene) and per run.
    per = defaultdict(lambda: defaultdict(lambda: [0, 0]))
    for r in rows:
        if r["experiment"] == "table2" and r["reason"] != "error":
            c = per[(r["hand"], r["method"], r["scene"])][int(r["run"])]
            c[0] += 1
            c[1] += r["valid"] == "1"
    groups = defaultdict(lambda: {"runs": 0, "n": 0, "valid": 0, "p": [], "scenes": {}})
    for (hand, method, scene), runs in sorted(per.items()):
        g = groups[(hand, method, group(scene))]
        g["runs"] += len(runs)
        n = sum(v[0] for v in runs.values())
        valid = sum(v[1] for v in runs.values())
        g["n"] += n
        g["valid"] += valid
        if group(scene) == scene:
            g["p"] += [100.0 * v[1] / v[0] for _, v in sorted(runs.items())]
        else:
            g["p"].append(100.0 * valid / n)
            g["scenes"][scene] = 100.0 * valid / n
    for v in groups.values():
        v["e"] = estimate(v["p"], v["n"], v["valid"])

    def between(a, b):
        return paired_z(a["scenes"], b["scenes"]) if a["scenes"] else z_of(a["e"], b["e"])

    t2 = ["hand,scene,runs,validated,valid,percent,ci95,se,z_vs_table"]
    t3 = ["hand,scene,method,validated,valid,percent,se,ci95,z_ga_lead"]
    for (hand, method, g), v in sorted(groups.items()):
        m, se, ci = v["e"]
        if method == "ga":
            table = groups.get((hand, "table", g))
            z = between(v, table) if table else float("nan")
            t2.append("%s,%s,%d,%d,%d,%s,%s,%s,%s" % (hand, g, v["runs"], v["n"], v["valid"], fmt(m, 2), cell(ci), cell(se), cell(z)))
        ga = groups.get((hand, "ga", g))
        z = between(ga, v) if method != "ga" and ga else float("nan")
        t3.append("%s,%s,%s,%d,%d,%s,%s,%s,%s" % (hand, g, method, v["n"], v["valid"], fmt(m, 2), cell(se), cell(ci), cell(z)))
    out["table2_scenes.csv"] = t2
    out["table3_baselines.csv"] = t3
    # Fig. 8.
    f8 = {}
    for r in sorted(rows, key=lambda r: (r["hand"], r["experiment"], r["scene"], r["method"], int(r["run"]), int(r["rank"]))):
        if r["experiment"] == "table1" and r["method"] == "random" and r["run"] == "1" and r["valid"] == "1":
            c = f8.setdefault((r["hand"], r["object"]), [0, 0, 0])
            if c[0] < fig8_grasps:
                c[0] += 1
                c[1] += int(r["contacts"])
                c[2] += int(r["contacts_unsafe"])
    out["fig8_contact_safety.csv"] = ["hand,object,grasps,contacts,contacts_safe,contacts_unsafe,fraction_unsafe"] + [
        "%s,%s,%d,%d,%d,%d,%s" % (k + (g, c, c - u, u, fmt(u / c if c else float("nan"), 4))) for k, (g, c, u) in sorted(f8.items())]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--protocol", default=str(PROTOCOL), metavar="FILE", help="the bench's protocol")
    ap.add_argument("written", metavar="TABLES_DIR")
    ap.add_argument("dirs", nargs="+", metavar="BENCH_DIR")
    args = ap.parse_intermixed_args()
    written, dirs = args.written, args.dirs
    fig8_grasps = int(load_protocol(args.protocol)["fig8"]["grasps"])
    ok = True
    for name, lines in tables(complete_rows(dirs), fig8_grasps).items():
        with open(os.path.join(written, name)) as f:
            have = [l.rstrip("\n") for l in f if not l.startswith("#")]
        if have != lines:
            ok = False
            print("%s differs:\n  written:    %s\n  recomputed: %s" % (name, have, lines))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
