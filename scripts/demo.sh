#!/usr/bin/env bash
# The README's first command: set up, build, and run the main job on the bundled scene.
# The main job: the scene's summary, then `graspsynth run` (planning and validation) on scene 4A (the
# T among nine obstacles), then its valid grasps as a viewer page and a picture.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
no_arguments "$@"
"$root/scripts/build.sh" >/dev/null
graspsynth="$root/build/apps/graspsynth"
scene="$root/scenes/4A-seed7.yaml"
"$graspsynth" check -v "$scene"
"$graspsynth" run "$scene" --out "$root/build/grasps-4A-seed7.json"
"$graspsynth" export "$scene" "$root/build/grasps-4A-seed7.json" --valid \
  --out "$root/build/grasps-4A-seed7.glb" --html "$root/build/grasps-4A-seed7.html"
if GRASPSYNTH="$graspsynth" "$root/scripts/render.sh" "$root/build/grasps-4A-seed7.html" "$root/build/grasps-4A-seed7.png" >/dev/null; then
  echo "  picture of the best valid grasp: $root/build/grasps-4A-seed7.png"
fi
echo "  open $root/build/grasps-4A-seed7.html in a browser to turn the scene and switch between grasps"
