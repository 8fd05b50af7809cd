#!/usr/bin/env python3
"""Writes the dev scenes of the two-handed experiment: variants of scenes 5 and 6 on which the
pair's preshapes are chosen, so that scenes 5 and 6 themselves report numbers no choice saw.

    scripts/dev_two_handed_scenes.py [--out DIR]     # default: scenes/dev-two-handed

Each variant keeps its scene's written criterion (the same object, the same kind of clutter at
the same kind of distance) and moves the clutter by seeded random draws: the carton's tall box,
lamp and can anywhere on their sides of it; the jug's wall 0.5-2 cm behind it and its side box
10-14 cm off its left side or its handle on the right, with a can on the other. Deterministic (random.Random(seed)).
"""
import argparse
import math
import os
import random

HEADER = "# Dev variant {k} of scene {n} for the two-handed preshape choice (scripts/dev_two_handed_scenes.py, seed {seed}).\n"


def fmt(x):
    return f"{x:.4f}".rstrip("0").rstrip(".") if abs(x) > 1e-12 else "0"


def yaw(angle):
    return f"[{math.cos(angle / 2):.12f}, 0, 0, {math.sin(angle / 2):.12f}]"


def carton(k, rng):
    side = rng.choice([-1, 1])  # which side the tall box stands on
    gap = rng.uniform(0.12, 0.18)
    box_x = side * (0.13 + gap + 0.06)
    box_y = rng.uniform(-0.10, 0.12)
    lamp = (rng.uniform(-0.20, 0.20), rng.uniform(0.25, 0.30))
    can = (rng.uniform(-0.25, 0.25), rng.uniform(-0.36, -0.29))
    return (HEADER.format(k=k, n=5, seed=k) +
            "object:\n  primitive: {type: box, size: [0.26, 0.36, 0.24]}\n"
            f"  pose: {{position: [0, 0, 0.122], orientation: {yaw(rng.uniform(-0.3, 0.3))}}}\n"
            "obstacles:\n"
            "  - name: tall_box\n    primitive: {type: box, size: [0.12, 0.20, 0.30]}\n"
            f"    pose: {{position: [{fmt(box_x)}, {fmt(box_y)}, 0.152], orientation: [1, 0, 0, 0]}}\n"
            "  - name: lamp\n    primitive: {type: cylinder, radius: 0.015, length: 0.45}\n"
            f"    pose: {{position: [{fmt(lamp[0])}, {fmt(lamp[1])}, 0.227], orientation: [1, 0, 0, 0]}}\n"
            "  - name: can\n    primitive: {type: cylinder, radius: 0.04, length: 0.12}\n"
            f"    pose: {{position: [{fmt(can[0])}, {fmt(can[1])}, 0.062], orientation: [1, 0, 0, 0]}}\n"
            "support_plane: {point: [0, 0, 0], normal: [0, 0, 1]}\n"
            "hand: ../../hands/hrp3/hrp3_pair.yaml\npreshape: carton\n")


def jug(k, rng):
    behind = rng.uniform(0.005, 0.02)
    side = rng.choice([-1, 1])
    gap = rng.uniform(0.10, 0.14)
    # the jug reaches x = -0.177 on the left, x = +0.348 (its handle) on the right
    box_x = -(0.177 + gap + 0.075) if side < 0 else 0.348 + gap + 0.075
    can_x = -side * rng.uniform(0.42, 0.48)
    return (HEADER.format(k=k, n=6, seed=100 + k) +
            "object:\n  mesh: ../objects/pitcher.obj\n  collision: ../objects/pitcher_pieces.obj\n"
            "  decomposition: ../objects/pitcher_primitives.yaml\n  scale: 3.0\n"
            "  pose: {position: [0, 0, 0.2285], orientation: [1, 0, 0, 0]}\n"
            "obstacles:\n"
            "  - name: wall\n    primitive: {type: box, size: [1.2, 0.02, 0.9]}\n"
            f"    pose: {{position: [0, {fmt(0.177 + behind + 0.01)}, 0.455], orientation: [1, 0, 0, 0]}}\n"
            "  - name: side_box\n    primitive: {type: box, size: [0.15, 0.30, 0.35]}\n"
            f"    pose: {{position: [{fmt(box_x)}, 0.03, 0.177], orientation: [1, 0, 0, 0]}}\n"
            "  - name: can\n    primitive: {type: cylinder, radius: 0.04, length: 0.12}\n"
            f"    pose: {{position: [{fmt(can_x)}, -0.05, 0.062], orientation: [1, 0, 0, 0]}}\n"
            "support_plane: {point: [0, 0, 0], normal: [0, 0, 1]}\n"
            "hand: ../../hands/hrp3/hrp3_pair.yaml\npreshape: jug\n")


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument("--out", default=os.path.join(root, "scenes", "dev-two-handed"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for k in (1, 2, 3):
        for name, make, seed in (("5-carton", carton, k), ("6-jug-at-wall", jug, 100 + k)):
            with open(os.path.join(args.out, f"{name}-dev{k}.yaml"), "w") as f:
                f.write(make(k, random.Random(seed)))
    print(f"dev_two_handed_scenes: wrote 6 scenes to {args.out}")


if __name__ == "__main__":
    main()
