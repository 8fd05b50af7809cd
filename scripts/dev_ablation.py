#!/usr/bin/env python3
"""The fidelity ablation on the dev split: each change to the cost, measured on its own.

    scripts/dev_ablation.py --out DIR [--rows scripts/ablation.yaml] [--only NAME,...] [--jobs 2]
                            [--binary build/apps/graspsynth]
    scripts/dev_ablation.py --out DIR --report [--markdown]   # the table from what has run

Each row of the ablation file names parameter changes (on top of configs/glpk.yaml) and the
preshape of each object (`preshapes: scene` keeps each scene's own). For each row the script
writes DIR/ROW/protocol.yaml (configs/protocol.yaml with the row's preshapes and the reduced
counts of the ablation file) and DIR/ROW/params.yaml, and runs

    graspsynth bench --protocol DIR/ROW/protocol.yaml --split dev --params DIR/ROW/params.yaml

with --resume, so an interrupted ablation continues. Only dev-split scenes run: bench seed 1's
generated scenes 0 .. scenes-1 (scenes <= the split's tune_scenes) and the split's Table I /
Fig. 9 scenes (scenes/4X-seed7.yaml). The report gives per row and object: Table II (the GA's
success, the scene as the unit, with the paired difference against the first row and its z),
Table I (the GA against random sampling, the run as the unit) and Fig. 9's Spearman rho between
cost decile and success (-1: success falls steadily with cost).
"""

import argparse
import collections
import math
import os
import subprocess
import sys
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
import raw_rows  # noqa: E402
import compare_benches  # noqa: E402
from diagnose import spearman  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def write_row(folder, row, counts):
    folder.mkdir(parents=True, exist_ok=True)
    protocol = yaml.safe_load((ROOT / "configs" / "protocol.yaml").read_text())
    protocol.pop("params", None)
    protocol.pop("preshapes", None)
    if row.get("preshapes", "scene") != "scene":
        protocol["preshapes"] = {"barrett": row["preshapes"]}
    protocol["objects"] = counts.get("objects", protocol["objects"])
    protocol["table1"]["methods"] = {"ga": counts["table1_runs"], "random": 1}
    protocol["table2"]["generated"] = counts["scenes"]
    protocol["table2"]["methods"] = {"ga": counts["runs"]}
    protocol["table2"]["handmade"] = []
    protocol["fig9"]["seeds"] = counts["fig9_seeds"]
    split = protocol["splits"]["dev"]
    if counts["scenes"] > split.get("tune_scenes", 0):
        sys.exit("dev_ablation.py: %d scenes is more than the dev split's %d" % (counts["scenes"], split.get("tune_scenes", 0)))
    (folder / "protocol.yaml").write_text(yaml.safe_dump(protocol, sort_keys=False))
    params = yaml.safe_load((ROOT / "configs" / "glpk.yaml").read_text()) or {}
    for section, values in (row.get("params") or {}).items():
        params.setdefault(section, {}).update(values)
    (folder / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))


def run_row(args, name, row, counts):
    folder = Path(args.out) / name
    write_row(folder, row, counts)
    cmd = [args.binary, "bench", "--protocol", str(folder / "protocol.yaml"), "--split", "dev",
           "--params", str(folder / "params.yaml"), "--out", str(folder / "bench"), "--resume"]
    with open(folder / "bench.log", "w") as log:
        return name, subprocess.run(cmd, stdout=log, stderr=log).returncode


def table1(rows, obj):
    runs = collections.defaultdict(list)
    rnd = []
    for r in rows:
        if r["experiment"] != "table1" or r["object"] != obj:
            continue
        if r["method"] == "ga":
            runs[r["run"]].append(r["valid"] == "1")
        elif r["method"] == "random":
            rnd.append(r["valid"] == "1")
    if not runs or not rnd:
        return None
    ga, se_ga = raw_rows.mean_se([sum(v) / len(v) for v in runs.values()])
    p = sum(rnd) / len(rnd)
    se_r = math.sqrt(p * (1 - p) / len(rnd))
    z = (ga - p) / math.hypot(se_ga, se_r) if math.hypot(se_ga, se_r) > 0 else float("nan")
    return 100 * ga, 100 * p, z


def fig9_rho(rows, obj):
    seeds = [(float(r["cost"]), r["valid"] == "1") for r in rows
             if r["experiment"] == "fig9" and r["object"] == obj and r["cost"] not in ("", "inf")
             and math.isfinite(float(r["cost"]))]
    if len(seeds) < 10:
        return None
    seeds.sort()
    deciles = []
    for k in range(10):
        part = seeds[k * len(seeds) // 10:(k + 1) * len(seeds) // 10]
        deciles.append(sum(v for _, v in part) / len(part))
    return spearman(list(range(1, 11)), deciles), deciles


def report(args, spec):
    """The table as CSV on stdout (and DIR/ablation.csv); with --markdown, as a Markdown table."""
    names = [n for n in spec["rows"] if (Path(args.out) / n / "bench").exists()]
    first = list(spec["rows"])[0]
    cache = {}

    def scenes_of(name):
        if name not in cache:
            cache[name] = compare_benches.per_scene(str(Path(args.out) / name / "bench"), "table2", "ga")
        return cache[name]

    lines = ["row,against,object,table2_ga,scenes,difference,se,z,table1_ga,table1_random,table1_z,fig9_rho"]
    for name in names:
        against = spec["rows"][name].get("against", first)
        rows = list(raw_rows.complete_rows([str(Path(args.out) / name / "bench")]))
        mine = scenes_of(name)
        paired = {}
        if name != against and (Path(args.out) / against / "bench").exists():
            paired = {c[0]: c for c in compare_benches.compare(scenes_of(against), mine)}
        for obj in spec["counts"].get("objects", ["A", "B", "C", "D"]):
            scenes = mine.get(obj, {})
            t2 = 100 * sum(scenes.values()) / len(scenes) if scenes else float("nan")
            d = paired.get(obj)
            t1 = table1(rows, obj)
            f9 = fig9_rho(rows, obj)
            lines.append("%s,%s,%s,%.1f,%d,%s,%s,%s,%s,%s,%s,%s" % (
                name, against if d else "", obj, t2, len(scenes),
                "%+.1f" % d[4] if d else "", "%.1f" % d[5] if d else "", "%.2f" % d[6] if d else "",
                "%.1f" % t1[0] if t1 else "", "%.1f" % t1[1] if t1 else "", "%.2f" % t1[2] if t1 else "",
                "%.2f" % f9[0] if f9 else ""))
    (Path(args.out) / "ablation.csv").write_text("\n".join(lines) + "\n")
    if not args.markdown:
        print("\n".join(lines))
        return
    print("| row | object | Table II, GA | vs | difference ± SE (z) | Table I, GA | Table I, random | z | Fig. 9 ρ |")
    print("|---|---|---|---|---|---|---|---|---|")
    for line in lines[1:]:
        f = line.split(",")
        diff = "%s ± %s (%s)" % (f[5], f[6], f[7]) if f[5] else ""
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (f[0], f[2], f[3], f[1], diff, f[8], f[9], f[10], f[11]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--rows", default=str(ROOT / "scripts" / "ablation.yaml"))
    ap.add_argument("--only", help="comma-separated row names to run")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--binary", default=str(ROOT / "build" / "apps" / "graspsynth"))
    ap.add_argument("--report", action="store_true", help="only print the table")
    ap.add_argument("--markdown", action="store_true", help="print the table as Markdown")
    args = ap.parse_args()
    spec = yaml.safe_load(Path(args.rows).read_text())
    if not args.report:
        from concurrent.futures import ThreadPoolExecutor
        todo = [n for n in spec["rows"] if not args.only or n in args.only.split(",")]
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for name, rc in pool.map(lambda n: run_row(args, n, spec["rows"][n], spec["counts"]), todo):
                print(name, "ok" if rc == 0 else "failed (exit %d; see %s)" % (rc, Path(args.out) / name / "bench.log"),
                      flush=True)
    report(args, spec)


if __name__ == "__main__":
    main()
