#!/usr/bin/env bash
# The README's first command: set up, build, and run the main job on the bundled scene.
# (Until `graspsynth run` exists, the main job is the scene's summary: `graspsynth check -v`.)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh" >/dev/null
"$root/build/apps/graspsynth" check -v "$root/scenes/4B-seed7.yaml"
