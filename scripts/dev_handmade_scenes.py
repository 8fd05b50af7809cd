#!/usr/bin/env python3
"""Dev versions of the hand-made scenes 1-3: the same three kinds of clutter around the T, with
their free dimensions drawn at random, for choosing the T's preshape without the reported scenes.

    scripts/dev_handmade_scenes.py --out scenes/dev [--seed 1] [--count 4]

Scenes 1-3 (scenes/1-dish-rack.yaml, 2-table-of-mugs.yaml, 3-shelf.yaml) are reported scenes:
nothing may be chosen on them (SPEC section 10). They were built by hand to a design (a dish
rack whose rods wall in the T's faces, a table whose boxes of crockery and mugs wall in its faces
and stem, a shelf whose ceiling, walls and front board leave one way in), and that design has
free dimensions: how far the rods stand from the faces and from each other, how far the boxes
are and where the mugs stand, how low the ceiling is. This script draws those dimensions from
ranges around the hand-made values, with a seeded generator (the dev split's seed), and writes
COUNT scenes of each kind: OUT/1-rack-dNN.yaml, 2-table-dNN.yaml, 3-shelf-dNN.yaml. Bodies must
not touch (mugs are placed by rejection against the T's and the boxes' boxes, with a margin);
tests/scene/paper_scenes_test.cc checks that exactly and measures each scene's difficulty.
"""

import argparse
import math
import random
from pathlib import Path

T_HALF = (0.15, 0.025, 0.15)   # the T's bounding half-extents (x, y, z); cross-bar z 0.10..0.15, stem |x| <= 0.025
SUPPORT_Z = -0.152
BOX_HALF = (0.10, 0.05, 0.10)  # objects/box_big_1
MUGS = {  # mesh: (radius of the body, reach of the handle along local +x, half height)
    "mug_small": (0.053, 0.084, 0.0545),
    "mug_large": (0.051, 0.105, 0.068),
}

HEADER = """# Dev scene (scripts/dev_handmade_scenes.py --seed {seed}): {what}
# Not a reported scene: used only to choose the T's preshape (docs/fidelity.md).
object:
  mesh: ../objects/t_shape.obj
  collision: ../objects/t_shape_pieces.obj
  decomposition: ../objects/t_shape_primitives.yaml
  pose: {{position: [0, 0, 0], orientation: [1, 0, 0, 0]}}
obstacles:
"""
FOOTER = """support_plane: {{point: [0, 0, {support}], normal: [0, 0, 1]}}
hand: ../../hands/barrett/barrett.yaml
preshape: t_shape
"""


def f(x):
    return "%.4f" % x


def box(name, size, pos):
    return ("  - name: %s\n    primitive: {type: box, size: [%s]}\n    pose: {position: [%s], orientation: [1, 0, 0, 0]}\n"
            % (name, ", ".join(map(f, size)), ", ".join(map(f, pos))))


def rod(name, radius, length, pos):
    return ("  - name: %s\n    primitive: {type: cylinder, radius: %s, length: %s}\n    pose: {position: [%s], orientation: [1, 0, 0, 0]}\n"
            % (name, f(radius), f(length), ", ".join(map(f, pos))))


def mesh(name, stem, pos, yaw):
    return ("  - name: %s\n    mesh: ../objects/%s.obj\n    collision: ../objects/%s_pieces.obj\n"
            "    decomposition: ../objects/%s_primitives.yaml\n"
            "    pose: {position: [%s], orientation: [%.9f, 0, 0, %.9f]}\n"
            % (name, stem, stem, stem, ", ".join(map(f, pos)), math.cos(yaw / 2), math.sin(yaw / 2)))


def rack(rng):
    gap = rng.uniform(0.035, 0.05)      # face to rod axis (hand-made: 0.04)
    pitch = rng.uniform(0.035, 0.05)    # along x (0.04)
    phase = rng.uniform(0, pitch)
    radius = rng.uniform(0.0025, 0.004)  # (0.003)
    top = rng.uniform(0.08, 0.095)      # rod tops, under the cross-bar (0.09)
    length = top - (SUPPORT_Z + 0.002)
    text, k = "", 0
    for side in (-1, 1):
        x = -0.17 + phase
        while x <= 0.17:
            text += rod("rod_%d" % k, radius, length, (x, side * (T_HALF[1] + gap), top - length / 2))
            k += 1
            x += pitch
    what = ("a dish rack: rods r %.1f mm every %.1f cm, %.1f cm from the T's faces, tops at z = %.3f"
            % (1000 * radius, 100 * pitch, 100 * gap, top))
    return what, text


def box_rect(centre_xy):
    """A box of crockery's outline in plan: (x0, x1, y0, y1)."""
    return (centre_xy[0] - BOX_HALF[0], centre_xy[0] + BOX_HALF[0], centre_xy[1] - BOX_HALF[1], centre_xy[1] + BOX_HALF[1])


def mug_discs(x, y, yaw, stem):
    """Discs (x, y, r) covering a mug in plan: its body, and its handle along local +x."""
    body, reach, _ = MUGS[stem]
    discs = [(x, y, body)]
    for k in range(5):
        d = body + (reach - body - 0.012) * k / 4
        discs.append((x + d * math.cos(yaw), y + d * math.sin(yaw), 0.012))
    return discs


def discs_clear(discs, rects, margin=0.008):
    """Each disc clear of each rectangle (x0, x1, y0, y1) by margin."""
    for (x, y, r) in discs:
        for (x0, x1, y0, y1) in rects:
            if math.hypot(max(x0 - x, 0, x - x1), max(y0 - y, 0, y - y1)) < r + margin:
                return False
    return True


def table(rng):
    gaps = [rng.uniform(0.008, 0.02), rng.uniform(0.008, 0.02)]  # box to face (0.011)
    shifts = [rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08)]  # along x (-0.06, 0.06)
    box_z = SUPPORT_Z + 0.002 + BOX_HALF[2]
    centres = [(shifts[0], -(T_HALF[1] + gaps[0] + BOX_HALF[1])), (shifts[1], T_HALF[1] + gaps[1] + BOX_HALF[1])]
    text = "".join(mesh(name, "box_big_1", (c[0], c[1], box_z), 0.0) for name, c in zip(("box_front", "box_back"), centres))
    t_cross = (-T_HALF[0], T_HALF[0], -T_HALF[1], T_HALF[1])   # in plan, the T is one rectangle
    # A mug on each box, level with the cross-bar: its body on the box top, clear of the T.
    for k, c in enumerate(centres):
        stem = rng.choice(sorted(MUGS))
        body, reach, half = MUGS[stem]
        for _ in range(10000):
            x = rng.uniform(c[0] - BOX_HALF[0] + body, c[0] + BOX_HALF[0] - body)
            y = rng.uniform(c[1] - BOX_HALF[1], c[1] + BOX_HALF[1])
            yaw = rng.uniform(-math.pi, math.pi)
            if discs_clear(mug_discs(x, y, yaw, stem), [t_cross]):
                break
        else:
            raise RuntimeError("no place for a mug on a box")
        top = box_z + BOX_HALF[2]
        text += mesh("%s_on_%s" % (stem, ("front_box", "back_box")[k]), stem, (x, y, top + half + 0.0005), yaw)
    # Four mugs on the table around the stem (under the cross-bar, which is higher than any
    # mug), clear of the stem, the boxes and each other.
    rects = [(-0.025, 0.025, -T_HALF[1], T_HALF[1])] + [box_rect(c) for c in centres]
    placed = []
    for k in range(4):
        stem = rng.choice(sorted(MUGS))
        body, reach, half = MUGS[stem]
        for _ in range(10000):
            x = rng.uniform(-0.28, 0.28)
            y = rng.uniform(-0.14, 0.14)
            yaw = rng.uniform(-math.pi, math.pi)
            discs = mug_discs(x, y, yaw, stem)
            others = [(dx - dr, dx + dr, dy - dr, dy + dr) for (dx, dy, dr) in placed]
            if discs_clear(discs, rects) and discs_clear(discs, others, 0.005):
                break
        else:
            raise RuntimeError("no place for a mug on the table")
        placed.extend(mug_discs(x, y, yaw, stem))
        text += mesh("%s_%d" % (stem, k + 1), stem, (x, y, SUPPORT_Z + 0.002 + half), yaw)
    what = ("a table of mugs: boxes %.1f and %.1f cm from the T's faces, shifted %+.1f and %+.1f cm along x"
            % (100 * gaps[0], 100 * gaps[1], 100 * shifts[0], 100 * shifts[1]))
    return what, text


def shelf(rng):
    ceiling = rng.uniform(0.05, 0.065)  # above the T's top (0.06)
    back = rng.uniform(0.06, 0.08)      # behind the back face (0.08)
    side = rng.uniform(0.03, 0.045)     # beyond the cross-bar's ends (0.04)
    board_top = rng.uniform(0.02, 0.05)  # the front board's top (0.03)
    board_gap = rng.uniform(0.03, 0.05)  # in front of the front face, to the board's inside (0.03)
    t = 0.02
    bottom = SUPPORT_Z
    ceil_z = T_HALF[2] + ceiling + t / 2
    back_y = T_HALF[1] + back + t / 2
    side_x = T_HALF[0] + side + t / 2
    front_y = -(T_HALF[1] + board_gap + t / 2)
    height = ceil_z - t / 2 - bottom
    width = 2 * side_x - t
    front_edge = front_y - 0.05     # the ceiling and the side walls reach 5 cm in front of the board
    span_y = back_y + t / 2 - front_edge
    mid_y = (back_y + t / 2 + front_edge) / 2
    text = box("ceiling", (2 * side_x + t, span_y, t), (0, mid_y, ceil_z))
    text += box("back_wall", (width - 0.004, t, height - 0.004), (0, back_y, bottom + height / 2))
    text += box("left_wall", (t, span_y - t - 0.004, height - 0.004), (-side_x, mid_y - t / 2 - 0.002, bottom + height / 2))
    text += box("right_wall", (t, span_y - t - 0.004, height - 0.004), (side_x, mid_y - t / 2 - 0.002, bottom + height / 2))
    board_h = board_top - (bottom + 0.002)
    text += box("front_board", (width - 0.004, t, board_h), (0, front_y, bottom + 0.002 + board_h / 2))
    what = ("a shelf: ceiling %.1f cm above the T, back wall %.1f cm behind it, side walls %.1f cm beyond its ends, "
            "front board to z = %.3f, %.1f cm in front" % (100 * ceiling, 100 * back, 100 * side, board_top, 100 * board_gap))
    return what, text


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--seed", type=int, default=1, help="the generator's seed (default 1, the dev split's)")
    ap.add_argument("--count", type=int, default=8, help="scenes of each kind (default 8)")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rng = random.Random(args.seed)
    for kind, make in (("1-rack", rack), ("2-table", table), ("3-shelf", shelf)):
        for k in range(args.count):
            what, text = make(rng)
            path = out / ("%s-d%02d.yaml" % (kind, k))
            path.write_text(HEADER.format(seed=args.seed, what=what) + text + FOOTER.format(support=SUPPORT_Z))
            print(path, ":", what)


if __name__ == "__main__":
    main()
