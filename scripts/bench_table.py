#!/usr/bin/env python3
"""Prints the planner-benchmark table (medians) from Google Benchmark's JSON output.

    scripts/bench_table.py [results/planner_bench.json]   (side by side with the baseline when it has one)
"""
import argparse
import json
import os
import sys

ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
ap.add_argument("path", nargs="?", default="results/planner_bench.json", help="scripts/bench.sh's JSON (default %(default)s)")
path = ap.parse_args().path
if not os.path.isfile(path):
    sys.exit(f"bench_table.py: {path}: no such file (make it with scripts/bench.sh)")
d = json.load(open(path))
if "baseline" in d:
    # scripts/bench.sh --baseline: both builds, measured alternately in one run.
    base = {b["name"]: b for b in d["baseline"]["benchmarks"]}
    print(f"| median (5 alternating repetitions) | baseline {d['baseline']['revision'][:7]} | this tree | ratio |")
    print("|---|---|---|---|")
    for b in d["benchmarks"]:
        a = base.get(b["name"])
        if a is None:
            continue
        label = b["name"] + (f" ({b['label']})" if b.get("label") else "")
        t, u = b["real_time"], b["time_unit"]
        print(f"| {label} | {a['real_time']:.3g} {u} | {t:.3g} {u} | {t / a['real_time']:.3f} |")
    ctx = d["context"]
    print()
    print(f"Context: {ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz, {ctx['date']}; {ctx.get('method', '')}.")
    sys.exit(0)
rows = {}
for b in d["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    name, arg = b["run_name"].split("/")
    rows.setdefault(name, {})[int(arg)] = b
names = {
    "BM_CylCM": "CylCM, all samples",
    "BM_ConCM": "ConCM, all samples",
    "BM_CostEvaluation": "one cost evaluation",
    "BM_FitOnly": "F and S only (no X test)",
    "BM_GaRun": "one GA run (160 seeds to convergence, snap of the top 16)",
    "BM_RandomSampling": "random sampling (10,080 seeds ranked)",
}


def fmt(b):
    t, u = b["real_time"], b["time_unit"]
    return f"{t:.1f} {u}" if t >= 10 else f"{t:.2f} {u}"


print("| median | bundled 4B-seed7 | random B (seed 21) | random D (seed 22) |")
print("|---|---|---|---|")
for key, label in names.items():
    print(f"| {label} | " + " | ".join(fmt(rows[key][i]) for i in range(3)) + " |")
print("| object samples | " + " | ".join(str(int(rows["BM_CylCM"][i]["samples"])) for i in range(3)) + " |")
print("| CylCM bundle rays/s | " + " | ".join(f"{rows['BM_CylCM'][i]['rays_per_s'] / 1e6:.2f} M" for i in range(3)) + " |")
print("| GA cost evaluations per run | "
      + " | ".join(f"{rows['BM_GaRun'][i]['evaluations_per_run']:.0f}" for i in range(3)) + " |")
ga = [rows["BM_GaRun"][i]["real_time"] / rows["BM_RandomSampling"][i]["real_time"] for i in range(3)]
print()
print("Ratios in the same run: a GA run costs " + " / ".join(f"{r:.3f}" for r in ga)
      + " of a random-sampling run (the baseline) on the three scenes.")
ctx = d["context"]
print()
print(f"Context: {ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz, graspsynth Release (Google Benchmark's "
      f"own library: {ctx.get('library_build_type', '?')}), {ctx['date']}; command `scripts/bench.sh`, "
      "5 repetitions, medians.")
