#!/usr/bin/env bash
# `cmake --install` into a fresh prefix gives a graspsynth that finds its own data there, from any
# folder, without the source tree: --version names the installed data folder, and a bundled scene
# of the installed copy checks, plans and exports (the viewer page needs the installed viewer/).
#   install_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
rm -rf "$work" && mkdir -p "$work/elsewhere"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
bin="$work/prefix/bin/graspsynth" data="$work/prefix/share/graspsynth"
cd "$work/elsewhere"
version=$(env -u GRASPSYNTH_DATA "$bin" --version)
echo "$version"
grep -qx "data $data" <<<"$version" || { echo "FAIL: the installed binary does not use $data"; exit 1; }
env -u GRASPSYNTH_DATA "$bin" check "$data/scenes/4B-seed7.yaml" >/dev/null
env -u GRASPSYNTH_DATA "$bin" run "$data/scenes/mug_small_alone.yaml" --validate 2 --out g.json | tail -1
env -u GRASPSYNTH_DATA "$bin" export "$data/scenes/mug_small_alone.yaml" g.json --all --html g.html | tail -1
grep -q 'graspsynth viewer' g.html || { echo "FAIL: the page has no viewer script"; exit 1; }
env -u GRASPSYNTH_DATA "$bin" scene --object B --seed 3 --out mine/scene.yaml
env -u GRASPSYNTH_DATA "$bin" check mine/scene.yaml
echo "install_test: ok"
