#!/usr/bin/env python3
"""Prints results/README.md's tables (markdown) from a directory of `graspsynth tables` output,
each beside the paper's numbers (Berenson & Srinivasa 2008, Tables I-IV; Table III is the
Barrett hand's only in the paper).

    scripts/results_tables.py results/full        # the Barrett hand's rows
    scripts/results_tables.py DIR shadow          # the Shadow hand's rows of DIR

Table I's caption gives the paper's protocol: the runs of each method from --protocol FILE's
table1.methods (default configs/protocol.yaml) and random sampling's seeds (ga.population x
random.seed_multiplier) from the parameters of DIR's bench (DIR/bench/bench.yaml or the first
DIR/bench/*/bench.yaml), else configs/paper.yaml.
"""
import argparse
import csv
from pathlib import Path

import yaml

from protocol import PROTOCOL, bench_params, load_protocol

# The paper's Tables I, II and IV per hand; Table III (the baselines) for the Barrett hand only.
PAPER = {
    "barrett": {
        "table1": {"A": (98.8, 73.2), "B": (78.6, 31.9), "C": (72.2, 60.0), "D": (60.1, 39.3)},  # GA, random
        "table2": {"1": 96.3, "2": 97.5, "3": 83.3, "4A": 84.4, "4B": 88.7, "4C": 80.3, "4D": 54.7},
        "primitives": {"1": 0, "2": 0, "3": 0.95, "4A": 12.8, "4B": 12.2, "4C": 12.4, "4D": 10.2},
        "table": {"1": 0.68, "2": 0, "3": 2.33, "4A": 44.9, "4B": 51.7, "4C": 48.3, "4D": 53.2},
        # CylCM, ConCM, cost function, total (s), validation per grasp (s).
        "table4": {"A": (0.164, 1.15, 0.994, 2.31, 0.42), "B": (0.475, 1.90, 1.01, 3.38, 0.48),
                   "C": (0.552, 2.79, 1.13, 4.47, 0.50), "D": (0.413, 3.84, 1.31, 5.57, 0.42)},
    },
    "shadow": {
        "table1": {"A": (91.1, 81.3), "B": (94.8, 66.4), "C": (96.9, 81.4), "D": (68.3, 70.8)},
        "table2": {"1": 82.9, "2": 95.0, "3": 96.3, "4A": 91.9, "4B": 94.0, "4C": 90.0, "4D": 43.5},
        "table4": {"A": (0.169, 1.21, 1.28, 2.67, 0.78), "B": (0.475, 1.97, 1.47, 3.91, 1.20),
                   "C": (0.576, 2.88, 1.52, 4.98, 1.22), "D": (0.428, 4.03, 1.72, 6.18, 0.88)},
    },
}
SCENES = ["1", "2", "3", "4A", "4B", "4C", "4D"]
OBJECTS = {"A": "A (T)", "B": "B (small mug)", "C": "C (large mug)", "D": "D (dog)"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--protocol", default=str(PROTOCOL), metavar="FILE", help="the protocol Table I's caption gives")
    ap.add_argument("dir", nargs="?", default="results/full", metavar="DIR")
    ap.add_argument("hand", nargs="?", default="barrett", choices=sorted(PAPER))
    args = ap.parse_intermixed_args()
    d, hand = Path(args.dir), args.hand
    paper = PAPER[hand]
    protocol = load_protocol(args.protocol)
    runs = protocol["table1"]["methods"]
    # The protocol as the bench ran it, from the tables' context lines, when they have it.
    with open(d / "table1_ga_vs_random.csv") as f:
        context = "\n".join(line[2:].rstrip("\n") for line in f if line.startswith("# "))
    try:
        ran = yaml.safe_load(context.split("\nprotocol:\n", 1)[1].split("\nparams:\n", 1)[0])
        runs = ran["table1"]["methods"]
    except (IndexError, KeyError, TypeError, yaml.YAMLError):
        pass
    params = bench_params(d)
    seeds = int(params["ga.population"]) * int(params["random.seed_multiplier"])

    def rows(name):
        with open(d / name) as f:
            return [r for r in csv.DictReader(line for line in f if not line.startswith("#")) if r["hand"] == hand]

    t1 = {(r["object"], r["method"]): r for r in rows("table1_ga_vs_random.csv")}
    validated = sorted({r["validated"] for r in t1.values()})
    # The split the tables' rows come from: bench.yaml beside them (tables written before that
    # layout: their context's `# split:` line; neither: the dev split's).
    split = None
    if (d / "bench.yaml").is_file():
        split = (yaml.safe_load(open(d / "bench.yaml")) or {}).get("split")
    if split is None:
        with open(d / "table1_ga_vs_random.csv") as f:
            split = next((line.split(":", 1)[1].strip() for line in f if line.startswith("# split:")), "dev")
    pattern = protocol["splits"].get(split, {}).get("table1_scene", "generated")
    where = (f"the {split} split's scene `{pattern.replace('{object}', 'X')}`" if pattern != "generated"
             else f"the {split} split's generated scene 4X-t1")
    print(f"Table I (percent valid of {' or '.join(validated)} validated each; {where};")
    print(f"the protocol: GA × {runs['ga']} against random sampling × {runs['random']} with {seeds:,} seeds):\n")
    print("Here ± the 95 % interval with the run as the unit (the GA's between-run SE over its runs; random")
    print("sampling's single run: binomial over its grasps); z: the GA's lead over random sampling in SEs.\n")
    print("| object | paper, GA | here, GA | paper, random sampling | here, random sampling | z |")
    print("|---|---|---|---|---|---|")

    def pm(r):
        return f"{float(r['percent']):.2f} ± {float(r['ci95']):.2f}" if r.get("ci95") else f"{float(r['percent']):.2f}"

    for o, name in OBJECTS.items():
        if (o, "ga") not in t1 or (o, "random") not in t1:
            continue  # a bench of fewer objects
        ga, rs = paper["table1"][o]
        z = t1[(o, "ga")].get("z_vs_random") or ""
        print(f"| {name} | {ga} | {pm(t1[(o, 'ga')])} | {rs} | {pm(t1[(o, 'random')])} | {z} |")

    t2 = {r["scene"]: r for r in rows("table2_scenes.csv")}
    print("\nTable II (GA; percent valid ± 95 % interval: over runs for 1-3, over scenes for 4X):\n")
    print("| scene | " + " | ".join(SCENES) + " |")
    print("|---|" + "---|" * len(SCENES))
    print("| paper | " + " | ".join(f"{paper['table2'][s]}" for s in SCENES) + " |")
    print("| here | " + " | ".join(f"{float(t2[s]['percent']):.1f} ± {float(t2[s]['ci95']):.1f}" if s in t2 else "–"
                                   for s in SCENES) + " |")
    print("| runs | " + " | ".join(t2[s]["runs"] if s in t2 else "–" for s in SCENES) + " |")
    if all(t2[s].get("z_vs_table") is not None for s in SCENES if s in t2):
        print("| z, GA − grasp tables | " + " | ".join((t2[s]["z_vs_table"] or "–") if s in t2 else "–" for s in SCENES) + " |")

    t3 = {(r["scene"], r["method"]): r for r in rows("table3_baselines.csv")}
    print("\nTable III (percent valid; each baseline once per scene, mean over scenes for 4X):\n")
    print("| scene | " + " | ".join(SCENES) + " |")
    print("|---|" + "---|" * len(SCENES))
    for label, method in (("primitives", "primitives"), ("grasp tables", "table"),
                          ("grasp tables of the GA's preshape (like for like)", "table_own")):
        if not any(key[1] == method for key in t3):
            continue  # a bench without this method (table_own came later)
        if method in paper:
            print(f"| paper, {label} | " + " | ".join(f"{paper[method][s]}" for s in SCENES) + " |")
        print(f"| here, {label} | " + " | ".join(f"{float(t3[(s, method)]['percent']):.1f}" if (s, method) in t3 else "–"
                                                 for s in SCENES) + " |")
        print(f"| validated, {label} | " + " | ".join(t3[(s, method)]["validated"] if (s, method) in t3 else "–"
                                                      for s in SCENES) + " |")

    t4 = {r["object"]: r for r in rows("table4_runtimes.csv")}
    print("\nTable IV (seconds; CylCM and ConCM per scene, cost function per GA run, validation per grasp;")
    print("means over the generated scenes; the paper's on a 2.4 GHz dual core):\n")
    print("| object | CylCM | ConCM | cost fn | total | validation per grasp |")
    print("|---|---|---|---|---|---|")
    for o in [o for o in OBJECTS if o in t4]:
        p = paper["table4"][o]
        r = t4[o]
        print(f"| {o}, paper | {p[0]} | {p[1]} | {p[2]} | {p[3]} | {p[4]} |")
        print(f"| {o}, here | {float(r['cylcm_s']):.3f} | {float(r['concm_s']):.3f} | {float(r['cost_s']):.3f} | "
              f"{float(r['total_s']):.3f} | {float(r['validation_per_grasp_s']):.4f} |")

    f8 = {r["object"]: r for r in rows("fig8_contact_safety.csv")}
    print("\nFig. 8 (contacts of valid random-sampling grasps on samples the clearance map calls unsafe):\n")
    print("| object | grasps | contacts | on unsafe samples |")
    print("|---|---|---|---|")
    for o in [o for o in OBJECTS if o in f8]:
        r = f8[o]
        print(f"| {o} | {r['grasps']} | {r['contacts']} | {100 * float(r['fraction_unsafe']):.1f} % |")

    f9 = rows("fig9_cost_vs_success.csv")
    first = next((r["object"] for r in f9), "A")
    bins = [r["cost_bin"] for r in f9 if r["object"] == first]
    print("\nFig. 9 (percent valid per cost decile of the seeds, 1 = cheapest; inf = blocked approach):\n")
    print("| object | " + " | ".join(bins) + " |")
    print("|---|" + "---|" * len(bins))
    for o in [o for o in OBJECTS if any(r["object"] == o for r in f9)]:
        by = {r["cost_bin"]: r for r in f9 if r["object"] == o}
        print(f"| {o} | " + " | ".join(f"{float(by[b]['percent_valid']):.1f}" if b in by else "-" for b in bins) + " |")


if __name__ == "__main__":
    main()
