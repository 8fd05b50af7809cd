#!/usr/bin/env bash
# A PNG picture of planned grasps, without a display: the viewer page rendered by headless Chromium.
#   scripts/render.sh PAGE.html OUT.png [options]             a page from `graspsynth export --html`
#   scripts/render.sh SCENE.yaml GRASPS.json OUT.png [options] exports the page first (the valid grasps;
#                                                             every grasp with --grasp or --sheet)
# Options:
#   --view iso|front|top|approach   fixed camera (default iso; approach: along the grasp's approach)
#   --grasp R                       the grasp of rank R (default: the first in the page)
#   --sheet                         a contact sheet of the first 16 grasps, coloured by valid / reason
#   --hide LIST                     comma-separated: clutter, contacts, open, hand (the panel is always hidden)
#   --samples concm|cylcm           the object samples coloured by a clearance map (a page from export --samples)
#   --size WxH                      pixels (default 1000x700)
# Environment: GRASPSYNTH (default build/apps/graspsynth), CHROMIUM (default chromium).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
usage() { usage_error "usage: scripts/render.sh PAGE.html OUT.png [options], or SCENE.yaml GRASPS.json OUT.png [options]"; }
value() { [ "$1" -ge 2 ] || usage_error "$2 needs a value"; }
[ $# -ge 2 ] || usage
page= out= view=iso grasp= sheet= hide=panel size=1000x700 samples=
if [[ "$1" == *.html ]]; then
  page=$1 out=$2; shift 2
else
  [ $# -ge 3 ] || usage
  scene=$1 grasps=$2 out=$3; shift 3
fi
while [ $# -gt 0 ]; do
  case "$1" in
    --view) value $# "$1"; view=$2; shift 2 ;;
    --grasp) value $# "$1"; grasp=$2; shift 2 ;;
    --sheet) sheet=1; shift ;;
    --hide) value $# "$1"; hide="panel,$2"; shift 2 ;;
    --size) value $# "$1"; size=$2; shift 2 ;;
    --samples) value $# "$1"; samples=$2; shift 2 ;;
    *) usage_error "unknown option '$1'" ;;
  esac
done
case "$view" in iso|front|top|approach) ;; *) echo "render.sh: --view '$view' is not one of iso, front, top, approach" >&2; exit 2 ;; esac
case "$samples" in ''|concm|cylcm) ;; *) echo "render.sh: --samples '$samples' is not concm or cylcm" >&2; exit 2 ;; esac
[[ "$size" =~ ^[0-9]+x[0-9]+$ ]] || { echo "render.sh: --size '$size' is not WxH" >&2; exit 2; }
[[ "$out" == *.png ]] || { echo "render.sh: '$out' must end in .png" >&2; exit 2; }
browser=${CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
[ -n "$browser" ] || { echo "render.sh: Chromium is not installed (Debian package chromium; scripts/setup.sh installs it)" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ -z "$page" ]; then
  selection=(--valid)
  [ -n "$sheet$grasp" ] && selection=(--all)
  [ -n "$samples" ] && selection+=(--samples)
  "${GRASPSYNTH:-$root/build/apps/graspsynth}" export "$scene" "$grasps" "${selection[@]}" --html "$work/page.html" >/dev/null
  page=$work/page.html
fi
[ -f "$page" ] || { echo "render.sh: $page: no such file" >&2; exit 2; }
fragment="view=$view&hide=$hide"
[ -n "$grasp" ] && fragment+="&grasp=$grasp"
[ -n "$sheet" ] && fragment+="&sheet=1"
[ -n "$samples" ] && fragment+="&samples=$samples"
flags=(--headless=new --user-data-dir="$work/profile" --no-first-run --hide-scrollbars --window-size="${size/x/,}"
       --virtual-time-budget=30000 --screenshot="$work/shot.png")
[ "$(id -u)" -eq 0 ] && flags+=(--no-sandbox)   # Chromium will not start its sandbox as root
"$browser" "${flags[@]}" "file://$(cd "$(dirname "$page")" && pwd)/$(basename "$page")#$fragment" >"$work/log" 2>&1 || true
[ -s "$work/shot.png" ] || { echo "render.sh: Chromium wrote no picture; it said:" >&2; tail -5 "$work/log" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
mv "$work/shot.png" "$out"
echo "render.sh: wrote $out ($size, #$fragment)"
