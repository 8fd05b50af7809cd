#!/usr/bin/env python3
"""The GA against random sampling in clutter scenes built around third-party meshes.

    scripts/third_party_scenes.py --external DIR --out OUT [--runs 10] [--random-runs 3] [--jobs 2]
                                  [--binary build/apps/graspsynth] [--params configs/glpk.yaml]
    scripts/third_party_scenes.py --out OUT --report     # the table from what has run

A check of the planner on objects nobody chose anything on, as a new user would run it: five
meshes from DIR (a copy of the workplace's external inputs: the YCB mug, mustard bottle,
pitcher and cracker box, and the Stanford bunny), each at the origin of a scene made by the 4X
generator (`graspsynth scene --object-mesh FILE --seed K`, seeds 1-5, one per mesh), the
Barrett hand with the preshape frozen for the paper object of the same class (the mug: the small
mug's; the pitcher: the large mug's; the bunny: the dog statue's) or, for classes the paper has
no object of, the hand's class preshape (the mustard bottle: `bottle`; the cracker box: `box`).
Then in each scene the GA `--runs` times (seeds 1..runs) and random sampling `--random-runs`
times (each validating the cheapest 10 % of its 10,080 seeds), both judged by the same validator.

Never a tuning target: nothing in the project is chosen on these scenes. The meshes are not in
the repository and the project's tests never need them; the scenes name them by paths relative
to OUT/scenes, so OUT must stay where it was made relative to DIR.

Writes OUT/scenes/*.yaml, OUT/runs/*.json (the grasp files) and OUT/third_party.csv: per scene and
method, the percent valid as the mean over runs with its between-run SE (the run is the unit of
both sides), z of the GA's lead, and a verdict: "ahead" or "behind" when |z| >= 2, "level" when
not. A run already on disk is not redone (the scenes are rewritten, byte for byte the same).
Exit status 1 when a run failed.
"""

import argparse
import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import raw_rows  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent

# (mesh file under --external, scene seed, preshape, why this preshape)
SCENES = [
    ("ycb/025_mug_google16k_nontextured.ply", 1, "dev_s60_p120", "the small mug's frozen preshape"),
    ("ycb/006_mustard_bottle_textured_simple_reoriented.obj", 2, "bottle", "the hand's bottle preshape (no paper object)"),
    ("ycb/019_pitcher_base_google16k_nontextured.ply", 3, "dev_s90_p100", "the large mug's frozen preshape"),
    ("ycb/003_cracker_box_google16k_nontextured.ply", 4, "box", "the hand's box preshape (no paper object)"),
    ("stanford_bunny/bun_zipper_res2.ply", 5, "dev_s90_p080", "the dog statue's frozen preshape"),
]


def name_of(mesh):
    return Path(mesh).stem.split("_google16k")[0].split("_textured")[0]


def run(cmd, log):
    with open(log, "w") as f:
        return subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT).returncode


def build_scenes(args, out):
    (out / "scenes").mkdir(parents=True, exist_ok=True)
    made = []
    for mesh, seed, preshape, _ in SCENES:
        path = Path(args.external) / mesh
        if not path.is_file():
            sys.exit("third_party_scenes.py: %s: no such file (give --external the folder of the external meshes)" % path)
        scene = out / "scenes" / ("%s-seed%d.yaml" % (name_of(mesh), seed))
        text = subprocess.run([args.binary, "scene", "--object-mesh", str(path.resolve()), "--preshape", preshape,
                               "--seed", str(seed), "--relative-to", str((out / "scenes").resolve())],
                              capture_output=True, text=True)
        if text.returncode != 0:
            sys.exit("third_party_scenes.py: graspsynth scene failed for %s:\n%s" % (mesh, text.stderr))
        scene.write_text(text.stdout)
        made.append(scene)
    return made


def jobs_for(args, out, scenes):
    jobs = []
    for scene in scenes:
        for k in range(1, args.random_runs + 1):
            jobs.append((scene, "random", k))
        for k in range(1, args.runs + 1):
            jobs.append((scene, "ga", k))
    return jobs


def run_job(args, out, job):
    scene, method, seed = job
    stem = "%s-%s-%d" % (scene.stem, method, seed)
    result = out / "runs" / (stem + ".json")
    if result.exists():
        return stem, 0
    partial = out / "runs" / (stem + ".partial.json")
    cmd = [args.binary, "run", str(scene), "--method", method, "--seed", str(seed), "--params", args.params,
           "--out", str(partial)]
    code = run(cmd, out / "runs" / (stem + ".log"))
    if code == 0:
        os.replace(partial, result)
    return stem, code


def report(out):
    rows = {}
    for f in sorted((out / "runs").glob("*.json")):
        if f.name.endswith(".partial.json"):
            continue
        stem = f.stem
        scene, method, _ = stem.rsplit("-", 2)
        grasps = json.loads(f.read_text())["grasps"]
        validated = sum(1 for g in grasps if g.get("validated", True))
        valid = sum(1 for g in grasps if g.get("valid"))
        rows.setdefault(scene, {}).setdefault(method, []).append((valid, validated))
    def estimate(runs):
        rates = [100.0 * v / n for v, n in runs if n]
        mean, se = raw_rows.mean_se(rates)
        return mean, se, len(rates)

    lines = ["scene,ga_runs,ga_percent,ga_se,random_runs,random_percent,random_se,z,verdict"]
    for scene, methods in sorted(rows.items()):
        ga, ga_se, ga_n = estimate(methods.get("ga", []))
        rnd, rnd_se, rnd_n = estimate(methods.get("random", []))
        se = math.hypot(ga_se, rnd_se)
        z = (ga - rnd) / se if se > 0 else float("nan")
        if not math.isfinite(z):
            verdict = "ahead" if ga > rnd else ("behind" if ga < rnd else "level")  # both without spread
            verdict = verdict if ga_n > 1 and rnd_n > 1 else "unknown (too few runs)"
        else:
            verdict = "ahead" if z >= 2 else ("behind" if z <= -2 else "level")
        lines.append("%s,%d,%.1f,%.1f,%d,%.1f,%.1f,%.2f,%s" % (scene, ga_n, ga, ga_se, rnd_n, rnd, rnd_se, z, verdict))
    note = ("`third_party.csv` (scripts/third_party_scenes.py): the GA against random sampling (percent valid, mean\n"
            "over runs, between-run SE; z of the GA's lead; ahead/behind at |z| >= 2, else level) in 4X-generator\n"
            "scenes around third-party meshes; nothing was chosen on these scenes.\n")
    text = "\n".join(lines) + "\n"
    (out / "third_party.csv").write_text(text)  # plain CSV; what it holds is in third_party.md
    (out / "third_party.md").write_text(note)
    print(note + text, end="")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--external", help="the folder of the third-party meshes (ycb/, stanford_bunny/)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--runs", type=int, default=10, help="GA runs per scene (default 10)")
    ap.add_argument("--random-runs", type=int, default=3, help="random-sampling runs per scene (default 3)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--binary", default=str(ROOT / "build" / "apps" / "graspsynth"))
    ap.add_argument("--params", default=str(ROOT / "configs" / "glpk.yaml"))
    ap.add_argument("--report", action="store_true", help="only print the table from what has run")
    args = ap.parse_args()
    out = Path(args.out)
    if not args.report:
        if not args.external:
            sys.exit("third_party_scenes.py: --external DIR is required (or --report)")
        scenes = build_scenes(args, out)
        (out / "runs").mkdir(parents=True, exist_ok=True)
        failed = []
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for stem, code in pool.map(lambda j: run_job(args, out, j), jobs_for(args, out, scenes)):
                print("%s %s" % (stem, "ok" if code == 0 else "FAILED (exit %d, see runs/%s.log)" % (code, stem)), flush=True)
                if code != 0:
                    failed.append(stem)
    report(out)
    if not args.report and failed:
        sys.exit("third_party_scenes.py: %d runs failed" % len(failed))


if __name__ == "__main__":
    main()
