#!/usr/bin/env bash
# Installs the Debian 12 packages graspsynth needs, once. Idempotent: when every package is
# already installed it does nothing and returns at once.
# Usage: scripts/setup.sh [EXTRA PACKAGE...]   (scripts/fuzz.sh adds clang and its fuzzer runtime)
set -euo pipefail
. "$(dirname "$0")/usage.sh"
help_if_asked "$@"
for a in "$@"; do [[ $a == -* ]] && usage_error "unknown option '$a' (the arguments are extra Debian packages)"; done

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libbullet-dev libassimp-dev liburdfdom-dev coinor-libipopt-dev
  libyaml-cpp-dev libqhull-dev libnanoflann-dev libglpk-dev libgtest-dev libgmock-dev
  libbenchmark-dev nlohmann-json3-dev libfcl-dev python3 python3-yaml git
  libtinygltf-dev libjs-three chromium gnuplot-nox
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
