#!/usr/bin/env bash
# The README's first command: set up, build, and run the main job on the bundled scene.
# The main job: the scene's summary, then `graspsynth run` (planning and validation) on scene 4A (the
# T among nine obstacles).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh" >/dev/null
"$root/build/apps/graspsynth" check -v "$root/scenes/4A-seed7.yaml"
"$root/build/apps/graspsynth" run "$root/scenes/4A-seed7.yaml" --out "$root/build/grasps-4A-seed7.json"
