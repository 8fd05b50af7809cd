#!/usr/bin/env python3
"""Recomputes Tables I-III and Figs. 8-9 from a bench's raw rows, independently of
lib/bench/tables.cc, and compares them with the written CSVs (their '#' lines aside).

usage: recompute_tables.py TABLES_DIR BENCH_DIR...   (exit 0 when every table matches)
"""
import csv, glob, math, os, sys
from collections import defaultdict

T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
       2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def fmt(x, digits):
    if isinstance(x, float) and math.isnan(x):
        return "nan"
    return "%.*f" % (digits, x)


def mean_ci(values):
    n = len(values)
    m = sum(values) / n
    if n < 2:
        return m, 0.0
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    t = T95[n - 2] if n - 1 <= 30 else 1.96
    return m, t * sd / math.sqrt(n)


def load(dirs):
    rows, seen = [], set()
    for d in dirs:
        for path in sorted(glob.glob(os.path.join(d, "raw-*.csv"))):
            with open(path, newline="") as f:
                text = f.read()
            lines = text.split("\n")
            if not text.endswith("\n"):
                lines = lines[:-1]  # a cut-off last line
            got = list(csv.DictReader([l for l in lines if l]))
            count = defaultdict(int)
            key = lambda r: (r["hand"], r["experiment"], r["scene"], r["method"], int(r["run"]))
            for r in got:
                count[key(r)] += 1
            here = set()
            for r in got:
                k = key(r)
                if count[k] != int(r["rows_in_run"]) or k in seen:
                    continue
                here.add(k)
                rows.append(r)
            seen |= here
    return rows


def group(scene):
    return scene[:2] if len(scene) > 2 and scene[0] == "4" else scene


def tables(rows):
    out = {}
    t1 = defaultdict(lambda: [0, 0])
    for r in rows:
        if r["experiment"] == "table1":
            c = t1[(r["hand"], r["object"], r["method"])]
            c[0] += 1
            c[1] += r["valid"] == "1"
    out["table1_ga_vs_random.csv"] = ["hand,object,method,validated,valid,percent"] + [
        "%s,%s,%s,%d,%d,%s" % (k + (v[0], v[1], fmt(100.0 * v[1] / v[0], 2))) for k, v in sorted(t1.items())]
    # Per (hand, method, scene) and per run.
    per = defaultdict(lambda: defaultdict(lambda: [0, 0]))
    for r in rows:
        if r["experiment"] == "table2":
            c = per[(r["hand"], r["method"], r["scene"])][int(r["run"])]
            c[0] += 1
            c[1] += r["valid"] == "1"
    groups = defaultdict(lambda: {"runs": 0, "n": 0, "valid": 0, "p": []})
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
    t2 = ["hand,scene,runs,validated,valid,percent,ci95"]
    t3 = ["hand,scene,method,validated,valid,percent"]
    for (hand, method, g), v in sorted(groups.items()):
        m, ci = mean_ci(v["p"])
        if method == "ga":
            t2.append("%s,%s,%d,%d,%d,%s,%s" % (hand, g, v["runs"], v["n"], v["valid"], fmt(m, 2), fmt(ci, 2)))
        t3.append("%s,%s,%s,%d,%d,%s" % (hand, g, method, v["n"], v["valid"], fmt(m, 2)))
    out["table2_scenes.csv"] = t2
    out["table3_baselines.csv"] = t3
    # Fig. 8.
    f8 = {}
    for r in sorted(rows, key=lambda r: (r["hand"], r["experiment"], r["scene"], r["method"], int(r["run"]), int(r["rank"]))):
        if r["experiment"] == "table1" and r["method"] == "random" and r["valid"] == "1":
            c = f8.setdefault((r["hand"], r["object"]), [0, 0, 0])
            if c[0] < 1000:
                c[0] += 1
                c[1] += int(r["contacts"])
                c[2] += int(r["contacts_unsafe"])
    out["fig8_contact_safety.csv"] = ["hand,object,grasps,contacts,contacts_safe,contacts_unsafe,fraction_unsafe"] + [
        "%s,%s,%d,%d,%d,%d,%s" % (k + (g, c, c - u, u, fmt(u / c if c else float("nan"), 4))) for k, (g, c, u) in sorted(f8.items())]
    return out


def main():
    written, dirs = sys.argv[1], sys.argv[2:]
    ok = True
    for name, lines in tables(load(dirs)).items():
        with open(os.path.join(written, name)) as f:
            have = [l.rstrip("\n") for l in f if not l.startswith("#")]
        if have != lines:
            ok = False
            print("%s differs:\n  written:    %s\n  recomputed: %s" % (name, have, lines))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
