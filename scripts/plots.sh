#!/usr/bin/env bash
# PNG plots of the tables in DIR (default results/) with gnuplot (Debian: apt-get install gnuplot-nox):
# Table II as bars with 95 % intervals, Tables I and III as grouped bars, Fig. 9's cost-vs-success curves.
set -euo pipefail
dir=${1:-"$(cd "$(dirname "$0")/.." && pwd)/results"}
if ! command -v gnuplot >/dev/null; then
  echo "plots.sh: gnuplot is not installed (sudo apt-get install gnuplot-nox)" >&2
  exit 1
fi
cd "$dir"
strip() { grep -v '^#' "$1" | tail -n +2; }
strip table2_scenes.csv | awk -F, '{print $2, $6, $7}' > .t2.dat
strip table1_ga_vs_random.csv | awk -F, '{print $2"-"$3, $6}' > .t1.dat
strip table3_baselines.csv | awk -F, '{print $2"-"$3, $6}' > .t3.dat
strip fig9_cost_vs_success.csv | awk -F, '$3 != "inf" {print $2, $3, $7}' > .f9.dat
gnuplot <<'GP'
set terminal pngcairo size 900,500
set datafile separator " "
set style fill solid 0.6 border -1
set yrange [0:100]
set boxwidth 0.8
set offsets 0.6, 0.6, 0, 0
set ylabel "valid (%)"
set output "table2_scenes.png"; set title "Table II: valid GA grasps per scene (95 % CI over scenes)"
plot ".t2.dat" using 0:2:3:xtic(1) with boxerrorbars notitle
set output "table1_ga_vs_random.png"; set title "Table I: GA vs random sampling"
plot ".t1.dat" using 0:2:xtic(1) with boxes notitle
set xtics rotate by -45
set output "table3_baselines.png"; set title "Table III: GA, grasp tables, shape primitives"
plot ".t3.dat" using 0:2:xtic(1) with boxes notitle
unset xtics; set xtics; set xlabel "cost decile"
set output "fig9_cost_vs_success.png"; set title "Fig. 9: valid seeds per cost decile"
plot for [o in "A B C D"] ".f9.dat" using (strcol(1) eq o ? $2 : 1/0):3 with linespoints title o
GP
rm -f .t1.dat .t2.dat .t3.dat .f9.dat
echo "plots.sh: wrote $(ls ./*.png | wc -l) PNGs in $dir"
