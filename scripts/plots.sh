#!/usr/bin/env bash
# PNG plots of the tables in DIR (default results/full) with gnuplot (Debian gnuplot-nox, installed by
# scripts/setup.sh): Table II as bars with 95 % intervals, Tables I and III as grouped bars, Fig. 9's
# cost-vs-success curves. With --pictures, also one picture per scene of the paper into DIR/pictures
# (scripts/pictures.sh).
#   scripts/plots.sh [DIR] [--pictures]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/usage.sh"
help_if_asked "$@"
dir="$root/results/full" pictures=
for a in "$@"; do
  case "$a" in
    --pictures) pictures=1 ;;
    -*) usage_error "unknown option '$a'" ;;
    *) dir=$a ;;
  esac
done
[ -f "$dir/table2_scenes.csv" ] || { echo "plots.sh: $dir/table2_scenes.csv: no such file (give the folder graspsynth tables wrote)" >&2; exit 2; }
if ! command -v gnuplot >/dev/null; then
  echo "plots.sh: gnuplot is not installed (scripts/setup.sh installs gnuplot-nox)" >&2
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out=$(cd "$dir" && pwd)  # before leaving the caller's folder: DIR may be relative
cd "$dir"
strip() { grep -v '^#' "$1" | tail -n +2; }
strip table2_scenes.csv | awk -F, '{print $2, $6, $7}' > "$work/t2.dat"
strip table1_ga_vs_random.csv | awk -F, '{print $2"-"$3, $6}' > "$work/t1.dat"
strip table3_baselines.csv | awk -F, '{print $2"-"$3, $6}' > "$work/t3.dat"
strip fig9_cost_vs_success.csv | awk -F, '$3 != "inf" {print $2, $3, $7}' > "$work/f9.dat"
cd "$work"
gnuplot -e "out='$out'" - <<'GP'
set terminal pngcairo size 900,500
set datafile separator " "
set style fill solid 0.6 border -1
set yrange [0:100]
set boxwidth 0.8
set offsets 0.6, 0.6, 0, 0
set ylabel "valid (%)"
set output sprintf("%s/table2_scenes.png", out); set title "Table II: valid GA grasps per scene (95 % CI over runs for 1-3, over scenes for 4X)"
plot "t2.dat" using 0:2:3:xtic(1) with boxerrorbars notitle
set output sprintf("%s/table1_ga_vs_random.png", out); set title "Table I: GA vs random sampling"
plot "t1.dat" using 0:2:xtic(1) with boxes notitle
set xtics rotate by -45
set output sprintf("%s/table3_baselines.png", out); set title "Table III: GA, grasp tables, shape primitives"
plot "t3.dat" using 0:2:xtic(1) with boxes notitle
unset xtics; set xtics; set xlabel "cost decile"
set output sprintf("%s/fig9_cost_vs_success.png", out); set title "Fig. 9: valid seeds per cost decile"
plot for [o in "A B C D"] "f9.dat" using (strcol(1) eq o ? $2 : 1/0):3 with linespoints title o
GP
echo "plots.sh: wrote 4 plots in $out"
if [ -n "$pictures" ]; then "$root/scripts/pictures.sh" "$out/pictures"; fi
