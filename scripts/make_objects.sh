#!/usr/bin/env bash
# Regenerates the object library in scenes/objects/ (deterministic; the output is committed and
# a test checks that the committed files equal the generator's output).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
no_arguments "$@"
"$root/scripts/build.sh" >/dev/null
"$root/build/apps/graspsynth_make_objects" "$root/scenes/objects"
