#!/usr/bin/env bash
# One picture per scene of the paper (scenes 1-3 and one 4X scene per object), for the README:
# each scene planned with `graspsynth run` (its defaults), its best valid grasp (the valid one of
# lowest cost rank) rendered by scripts/render.sh, and a contact sheet of the run's 16 grasps
# coloured by outcome. A run that finds no valid grasp is said so in the captions, and the next
# seed is tried (up to seed 8) for the picture of a valid one; the captions name the seed used.
#   scripts/pictures.sh [OUT_DIR]    (default docs/pictures)
# Writes OUT_DIR/<scene>.png, OUT_DIR/<scene>-sheet.png (seed 1's grasps), OUT_DIR/README.md (the
# captions, with what each run measured) and OUT_DIR/<scene>.html (the viewer page; not committed).
# Needs Chromium (scripts/setup.sh installs it).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
at_most 1 "$@"
out=${1:-"$root/docs/pictures"}
graspsynth=${GRASPSYNTH:-"$root/build/apps/graspsynth"}
export GRASPSYNTH=$graspsynth
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
summary() {  # FILE -> "best_rank valid_count total epsilon reason counts"
  python3 - "$1" <<'PY'
import collections, json, sys
g = json.load(open(sys.argv[1]))["grasps"]
valid = sorted((x for x in g if x.get("valid")), key=lambda x: x["rank"])
reasons = collections.Counter(x["reason"] for x in g)
best = valid[0] if valid else None
print(best["rank"] if best else "-", len(valid), len(g), "%.4f" % best["epsilon"] if best else "-",
      ", ".join("%s %d" % kv for kv in sorted(reasons.items())))
PY
}
{
  echo "# Pictures of planned grasps"
  echo
  echo "Made by \`scripts/pictures.sh\` from the bundled scenes: each planned by \`graspsynth run SCENE\`"
  echo "(the GA, Barrett hand, the scene's preshape), rendered from the viewer page by headless Chromium"
  echo "(\`scripts/render.sh\`). The hand is drawn where the grasping controller stopped, translucent where"
  echo "it started; red dots are contacts. Each run's 16 grasps are near-copies of a few poses (the GA's"
  echo "population converges), so their outcomes are not 16 independent trials."
  echo
} > "$out/README.md.tmp"
for name in 1-dish-rack 2-table-of-mugs 3-shelf 4A-seed7 4B-seed7 4C-seed7 4D-seed7; do
  scene="$root/scenes/$name.yaml"
  caption=
  for seed in 1 2 3 4 5 6 7 8; do
    "$graspsynth" run "$scene" --seed "$seed" --out "$work/$name-$seed.json" >/dev/null
    read -r best nvalid total eps reasons < <(summary "$work/$name-$seed.json")
    caption+="seed $seed: $nvalid of $total valid ($reasons). "
    if [ "$seed" = 1 ]; then
      "$graspsynth" export "$scene" "$work/$name-1.json" --all --html "$out/$name.html" >/dev/null
      "$root/scripts/render.sh" "$out/$name.html" "$out/$name-sheet.png" --sheet --view approach --size 960x720
    fi
    [ "$best" != "-" ] && break
  done
  echo "## $name" >> "$out/README.md.tmp"
  echo >> "$out/README.md.tmp"
  if [ "$best" != "-" ]; then
    "$graspsynth" export "$scene" "$work/$name-$seed.json" --rank "$best" --html "$work/best.html" >/dev/null
    "$root/scripts/render.sh" "$work/best.html" "$out/$name.png" --view iso --size 800x560
    echo "![$name: best valid grasp]($name.png)" >> "$out/README.md.tmp"
    echo >> "$out/README.md.tmp"
    echo "Best valid grasp: seed $seed, rank $best, ε $eps. $caption" >> "$out/README.md.tmp"
  else
    echo "No valid grasp in seeds 1 to 8. $caption" >> "$out/README.md.tmp"
  fi
  echo >> "$out/README.md.tmp"
  echo "Contact sheet of seed 1's grasps (green valid, orange not in force closure, dark yellow too few contacts, red touching clutter, dark red starting in collision):" >> "$out/README.md.tmp"
  echo >> "$out/README.md.tmp"
  echo "![$name: seed 1's grasps]($name-sheet.png)" >> "$out/README.md.tmp"
  echo >> "$out/README.md.tmp"
done
# Fig. 8 and Fig. 3: the samples of scene 4B coloured by the clearance maps, without the clutter.
"$graspsynth" export "$root/scenes/4B-seed7.yaml" "$work/4B-seed7-1.json" --rank 1 --samples --html "$work/samples.html" >/dev/null
for map in concm cylcm; do
  "$root/scripts/render.sh" "$work/samples.html" "$out/4B-seed7-$map.png" --samples "$map" --hide clutter,hand,open,contacts --size 800x560
done
{
  echo "## The clearance maps (paper Figs. 8 and 3)"
  echo
  echo "The object samples of scene 4B (\`graspsynth export --samples\`), the clutter hidden. Left, ConCM"
  echo "safety: red where the cone map is below β (unsafe), yellow to green from β to its cap. Right,"
  echo "CylCM: dark at 0, yellow at its cap."
  echo
  echo "| ConCM safety | CylCM |"
  echo "|---|---|"
  echo "| ![4B ConCM](4B-seed7-concm.png) | ![4B CylCM](4B-seed7-cylcm.png) |"
} >> "$out/README.md.tmp"
mv "$out/README.md.tmp" "$out/README.md"
echo "pictures.sh: wrote $(ls "$out"/*.png | wc -l) PNGs and README.md in $out"
