#!/usr/bin/env python3
"""Choose a preshape per object on the dev split: run the GA with each candidate of a grid.

    scripts/preshape_sweep.py --out /tmp/sweep --confirm      # the procedure that chose them
    scripts/preshape_sweep.py --report DIR/sweep.csv             # a sweep CSV as Markdown tables
    scripts/preshape_sweep.py --out /tmp/sweep [--hand barrett] [--scenes 10] [--runs 2]
                              [--first-scene 0] [--jobs 2] [--candidates FILE.yaml]
                              [--objects A,B,C,D] [--params FILE] [--binary FILE] [--confirm]

For every candidate preshape (a grid over the hand's actuated joints, or the named entries of
--candidates), the script writes a data folder whose hand gives that candidate to every object
(the object's own preshape name, e.g. `mug`, is overridden), and runs

    graspsynth bench --split dev --methods ga --scenes N --runs R --no-handmade
                     --table1-runs 0 --fig9-seeds 0 --params FILE (default configs/glpk.yaml)

on it: generated dev scenes only (bench seed 1, scenes 0 .. N-1), which the dev split allows
tuning on. It prints, per object, each candidate's success rate with the scene as the unit
(mean over scenes of the scene's success rate, and its standard error), and writes the same
as DIR/sweep.csv. Inadmissible candidates (fingertip samples not in force closure) are
reported as such. Reported results never come from these scenes (see SPEC section 10).
"""

import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
import raw_rows  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
BINARY = ROOT / "build" / "apps" / "graspsynth"
OBJECT_PRESHAPE = {"A": "t_shape", "B": "mug", "C": "mug", "D": "statue"}  # the scenes' names

BARRETT_SPREADS = [0.0, 1.0471975512, 1.5707963268]
BARRETT_PROX = [0.6, 0.8, 1.0, 1.2, 1.4]


def barrett_grid():
    grid = {}
    for s in BARRETT_SPREADS:
        for p in BARRETT_PROX:
            name = "s%02d_p%03d" % (round(math.degrees(s)), round(100 * p))
            grid[name] = {"f1_spread": s, "f1_prox": p, "f2_prox": p, "f3_prox": p}
    # and the hand's own preshapes, as they are
    doc = yaml.safe_load((ROOT / "hands" / "barrett" / "preshapes.yaml").read_text())
    for name in ("mug", "mug_wide", "t_shape", "statue"):
        grid["own_" + name] = doc["preshapes"][name]
    return grid


def make_data_dir(folder, hand, values, handmade=()):
    """A data folder: the repository's scenes and configs, the hand with `values` for every object."""
    if folder.exists():
        shutil.rmtree(folder)
    (folder / "scenes").mkdir(parents=True)
    for f in (ROOT / "scenes").glob("*.yaml"):
        shutil.copy(f, folder / "scenes" / f.name)
    os.symlink(ROOT / "scenes" / "objects", folder / "scenes" / "objects")
    if handmade:
        (folder / "scenes" / "dev").mkdir()
        for f in handmade:
            shutil.copy(ROOT / f, folder / f)
    # The protocol without its frozen preshapes and parameters: the candidate is what runs.
    (folder / "configs").mkdir()
    protocol = yaml.safe_load((ROOT / "configs" / "protocol.yaml").read_text())
    protocol.pop("preshapes", None)
    protocol.pop("params", None)
    if handmade:  # the dev versions of the hand-made scenes instead of the reported ones
        protocol["table2"]["handmade"] = [{"id": Path(f).stem, "file": f, "object": "A"} for f in handmade]
    (folder / "configs" / "protocol.yaml").write_text(yaml.safe_dump(protocol, sort_keys=False))
    hand_dir = folder / "hands" / hand
    hand_dir.mkdir(parents=True)
    for other in (ROOT / "hands").iterdir():  # the other hands, as they are (scenes may name one)
        if other.is_dir() and other.name != hand:
            os.symlink(other, folder / "hands" / other.name)
    for f in (ROOT / "hands" / hand).iterdir():
        if f.name != "preshapes.yaml":
            os.symlink(f, hand_dir / f.name)
    doc = yaml.safe_load((ROOT / "hands" / hand / "preshapes.yaml").read_text())
    for name in set(OBJECT_PRESHAPE.values()):
        doc["preshapes"][name] = dict(values)
    (hand_dir / "preshapes.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))


def run_candidate(args, name, values):
    folder = Path(args.out) / name
    data = folder / "data"
    bench = folder / "bench"
    done = folder / "done"
    if done.exists() and done.read_text().strip() == "ok":
        return name, "ok"  # a failed candidate is tried again
    make_data_dir(data, args.hand, values, args.handmade)
    if bench.exists():
        shutil.rmtree(bench)
    cmd = [str(args.binary), "bench", "--protocol", str(data / "configs" / "protocol.yaml"), "--split", "dev", "--methods", "ga", "--hands", args.hand,
           "--objects", args.objects, "--scenes", str(args.first_scene + args.scenes), "--runs", str(args.runs),
           *([] if args.handmade else ["--no-handmade"]), "--table1-runs", "0", "--fig9-seeds", "0",
           "--params", str(Path(args.params).resolve()), "--out", str(bench)]
    env = dict(os.environ, GRASPSYNTH_DATA=str(data))
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    status = "ok" if p.returncode == 0 else "failed: " + (p.stderr.strip().splitlines() or ["?"])[-1]
    done.write_text(status + "\n")
    return name, status


def summarise(args, names):
    out = []
    for name in names:
        folder = Path(args.out) / name / "bench"
        rows = list(raw_rows.complete_rows([str(folder)]))
        failed = [r for r in rows if r.get("error")]
        if failed:  # a job that failed is no measurement: say so rather than count it invalid
            sys.exit("preshape_sweep.py: %s: %d rows of failed jobs, e.g. %s: %s"
                     % (folder, len(failed), failed[0]["scene"], failed[0]["error"][:300]))
        for obj in args.objects.split(","):
            per_scene = {}
            for r in rows:
                if r["object"] != obj or r["experiment"] != "table2":
                    continue
                tail = r["scene"].rsplit("-", 1)[1]
                if tail.isdigit() and int(tail) < args.first_scene:
                    continue
                per_scene.setdefault(r["scene"], []).append(r["valid"] == "1")
            groups = {"generated": [k for k in per_scene if k.rsplit("-", 1)[1].isdigit()]}
            for k in per_scene:
                if not k.rsplit("-", 1)[1].isdigit():  # a dev hand-made scene: grouped by kind (1-rack-d00 -> 1-rack)
                    groups.setdefault(k.rsplit("-", 1)[0], []).append(k)
            for group, scenes in groups.items():
                if group != "generated" and not scenes:
                    continue
                mean, se = raw_rows.mean_se([sum(per_scene[k]) / len(per_scene[k]) for k in scenes])
                out.append({"candidate": name, "object": obj if group == "generated" else obj + ":" + group,
                            "scenes": len(scenes), "percent": 100 * mean, "se": 100 * se})
    return out


def kinds_means(table):
    """For an object also run on dev hand-made scenes (rows 'A:1-rack', ...): per candidate, each
    kind's percent and the mean over its kinds, generated scenes included, equal weights (the
    rule the T's preshape is chosen by: the kinds of scene it is reported in). Best first."""
    by = {}
    for r in table:
        obj, _, kind = r["object"].partition(":")
        by.setdefault(obj, {}).setdefault(r["candidate"], {})[kind or "generated"] = r
    out = {}
    for obj, candidates in by.items():
        if not any(len(kinds) > 1 for kinds in candidates.values()):
            continue
        ranked = [(sum(k["percent"] for k in kinds.values()) / len(kinds), name, kinds) for name, kinds in candidates.items()]
        out[obj] = sorted(ranked, key=lambda t: -t[0])
    return out


def markdown(table):
    """The sweep as Markdown tables: per object, candidates best first, ± one SE (scene as unit);
    for an object with hand-made kinds, one column per kind and their mean (kinds_means)."""
    lines = []
    kinds = kinds_means(table)
    for obj in dict.fromkeys(r["object"].partition(":")[0] for r in table):
        if obj in kinds:
            names = list(kinds[obj][0][2])
            lines += ["", "object %s:" % obj, "", "| candidate | " + " | ".join("%s (%d)" % (k, kinds[obj][0][2][k]["scenes"]) for k in names) + " | mean of the kinds |",
                      "|---|" + "---|" * (len(names) + 1)]
            for mean, name, ks in kinds[obj]:
                lines.append("| `%s` | " % name + " | ".join("%.1f ± %.1f" % (ks[k]["percent"], ks[k]["se"]) if k in ks else "–" for k in names)
                             + " | %.1f |" % mean)
        else:
            ranked = sorted((r for r in table if r["object"] == obj), key=lambda r: -r["percent"])
            lines += ["", "object %s:" % obj, "", "| candidate | percent valid (scenes) |", "|---|---|"]
            lines += ["| `%s` | %.1f ± %.1f (%d) |" % (r["candidate"], r["percent"], r["se"], r["scenes"]) for r in ranked]
    return "\n".join(lines[1:])


def read_csv(path):
    return [{"candidate": r["candidate"], "object": r["object"], "scenes": int(r["scenes"]),
             "percent": float(r["percent"]), "se": float(r["se"])} for r in raw_rows.read_rows(path)]


def write_csv(path, table, note):
    """A plain CSV (no comment lines: pandas reads it as it is); what it holds goes to NAME.md."""
    Path(path).with_suffix(".md").write_text("`%s`: %s\n" % (Path(path).name, note))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["candidate", "object", "scenes", "percent", "se"])
        w.writeheader()
        for r in table:
            w.writerow({k: (("%.1f" % v) if isinstance(v, float) else v) for k, v in r.items()})


def confirm(args, grid, table):
    """Stage 2: the best three per object re-run on dev scenes 10-19 (3 runs each); the pick."""
    finalists = {}
    for obj in args.objects.split(","):
        ranked = sorted((r for r in table if r["object"] == obj and r["scenes"]), key=lambda r: -r["percent"])
        for r in ranked[:3]:
            finalists.setdefault(r["candidate"], []).append(obj)
    stage = argparse.Namespace(**vars(args))
    stage.out = str(Path(args.out) / "confirm")
    stage.first_scene, stage.scenes, stage.runs = 10, 10, 3
    Path(stage.out).mkdir(parents=True, exist_ok=True)
    jobs = []
    for name, objs in finalists.items():
        one = argparse.Namespace(**vars(stage))
        one.objects = ",".join(objs)
        jobs.append((one, name))
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for name, status in pool.map(lambda j: run_candidate(j[0], j[1], grid[j[1]]), jobs):
            print("confirm", name, status, flush=True)
    result = []
    for one, name in jobs:
        result.extend(summarise(one, [name]))
    write_csv(Path(args.out) / "confirm.csv", result,
              "the best three per object of sweep.csv, GA on dev scenes 10-19, 3 runs each (scene as unit)")
    for obj in args.objects.split(","):
        ranked = sorted((r for r in result if r["object"] == obj and r["scenes"]), key=lambda r: -r["percent"])
        if not ranked:
            print("pick %s: none (no finalist ran)" % obj)
            continue
        print("pick %s: %s (%s)" % (obj, ranked[0]["candidate"], ", ".join("%s %.1f±%.1f" % (r["candidate"], r["percent"], r["se"])
                                                                        for r in ranked)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", help="the sweep's folder (required unless --report)")
    ap.add_argument("--hand", default="barrett")
    ap.add_argument("--objects", default="A,B,C,D")
    ap.add_argument("--scenes", type=int, default=10)
    ap.add_argument("--first-scene", type=int, default=0)
    ap.add_argument("--runs", type=int, default=2)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--candidates", help="a YAML map name -> joint values, instead of the grid")
    ap.add_argument("--handmade", nargs="*", default=[],
                    help="dev hand-made scenes (paths from the repository root, e.g. scenes/dev/*.yaml; "
                         "scripts/dev_handmade_scenes.py) run for object A as well, reported per kind")
    ap.add_argument("--params", default=str(ROOT / "configs" / "glpk.yaml"),
                    help="the parameters every bench runs with (default configs/glpk.yaml)")
    ap.add_argument("--binary", default=str(BINARY), help="the graspsynth to run (default build/apps/graspsynth)")
    ap.add_argument("--report", metavar="CSV", help="only print a sweep CSV (this script's) as Markdown tables")
    ap.add_argument("--confirm", action="store_true",
                    help="then re-run the best three per object on dev scenes 10-19 (3 runs) and pick the best")
    args = ap.parse_args()
    if args.report:
        print(markdown(read_csv(args.report)))
        return
    if not args.out:
        ap.error("--out is required")
    if args.first_scene + args.scenes > 20:
        sys.exit("preshape_sweep.py: the dev split tunes on generated scenes 0-19 only")
    if args.candidates:
        grid = yaml.safe_load(Path(args.candidates).read_text())
    elif args.hand == "barrett":
        grid = barrett_grid()
    else:
        sys.exit("preshape_sweep.py: no built-in grid for hand %s; pass --candidates" % args.hand)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for name, status in pool.map(lambda kv: run_candidate(args, *kv), grid.items()):
            print(name, status, flush=True)
    table = summarise(args, list(grid))
    write_csv(Path(args.out) / "sweep.csv", table,
              "GA on dev scenes %d-%d, %d runs each (scene as unit)" % (args.first_scene, args.first_scene + args.scenes - 1, args.runs))
    for obj in dict.fromkeys(r["object"] for r in table):
        ranked = sorted((r for r in table if r["object"] == obj and r["scenes"]), key=lambda r: -r["percent"])
        print("object %s:" % obj, ", ".join("%s %.1f±%.1f" % (r["candidate"], r["percent"], r["se"]) for r in ranked[:6]))
    for obj, ranked in kinds_means(table).items():
        print("object %s, mean of its kinds:" % obj, ", ".join("%s %.1f" % (name, mean) for mean, name, _ in ranked[:6]))
    if args.confirm:
        confirm(args, grid, table)


if __name__ == "__main__":
    main()
