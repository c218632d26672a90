# Shared by the experiment scripts (sourced, not run). Each script runs
# `cecbs batch`, summarises its CSVs (summarize.py), draws SVG plots with gnuplot
# and renders one plan. Environment:
#   BUILD_DIR  build folder of cecbs (default build; built here if the program is missing)
#   OUT        results folder (default out/experiments/<experiment>)
#   SEEDS      seed list for `cecbs batch` (default 1..10)
#   JOBS       parallel runs (default: number of cores)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
build_dir=${BUILD_DIR:-build}
cecbs="$root/$build_dir/bin/cecbs"
seeds=${SEEDS:-1..10}
jobs=${JOBS:-$(nproc)}
scenes="$root/data/experiments/scenes"
here="$root/tools/experiments"

# gnuplot (SVG plots) and python3 (summaries) from Debian's archive, and the program.
ensure_tools() {
  local missing=()
  command -v gnuplot >/dev/null || missing+=(gnuplot-nox)
  command -v python3 >/dev/null || missing+=(python3)
  if [ ${#missing[@]} -gt 0 ]; then
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get update
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
  fi
  [ -x "$cecbs" ] || BUILD_DIR="$build_dir" bash "$root/tools/setup.sh" build
}

# out_dir NAME: the experiment's results folder, created.
out_dir() {
  local dir=${OUT:-$root/out/experiments/$1}
  mkdir -p "$dir"
  echo "$dir"
}

# batch CSV SCENARIO... -- FLAGS...: one `cecbs batch` into CSV's folder (resumable).
# CE-CBS runs use the paper's model and algorithm: agents never wait (--waiting never) and the
# tree's plan is returned as found (--polish false).
batch() {
  local csv=$1
  shift
  local inputs=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do inputs+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  local model=(--waiting never --polish false)
  [[ " $* " == *" grid-cbs "* ]] && model=()
  "$cecbs" batch "${inputs[@]}" --seeds "$seeds" --jobs "$jobs" -o "$(dirname "$csv")/$(basename "$csv" .csv)" \
    --csv "$csv" "${model[@]}" "$@"
}

# plot_points SVG TITLE XLABEL YLABEL PREFIX COLUMN [logx]: every run as a point
# (column COLUMN of PREFIX_points.dat) and the median per x as a line (from
# PREFIX_summary.dat: SoC median for column 2, expanded median for column 3).
plot_points() {
  local svg=$1 title=$2 xlabel=$3 ylabel=$4 prefix=$5 col=$6
  local median_col=5
  [ "$col" = 3 ] && median_col=10
  [ "$col" = 5 ] && median_col=16
  gnuplot <<GP
set terminal svg size 640,420 dynamic font "sans,12" background rgb "white"
set termoption noenhanced
set output "$svg"
set title "$title"
set xlabel "$xlabel"
set ylabel "$ylabel"
set grid
set key top left
plot "${prefix}_points.dat" using 1:$col with points pt 7 ps 0.6 lc rgb "#7a9cc6" title "runs", \
     "${prefix}_summary.dat" using 1:$median_col with linespoints lw 2 pt 5 lc rgb "#c0392b" title "median"
GP
}

# plot_groups SVG TITLE YLABEL NAME=SUMMARY_DAT...: the median sum of costs of
# each summary file per category (its first column), for comparing algorithms on
# the same scenes: bars for one file, one line of points per file for several.
plot_groups() {
  local svg=$1 title=$2 ylabel=$3
  shift 3
  local plots=() style=5 how="linespoints lw 2 pt"
  [ $# -eq 1 ] && how="boxes fill solid 0.5 lc"
  for arg in "$@"; do
    plots+=("\"${arg#*=}\" using 0:5:xtic(1) with $how $style title \"${arg%%=*}\"")
    style=$((style + 2))
  done
  svg_plot "$svg" 720 "$title" "" "$ylabel" $'set xtics rotate by -20\nset boxwidth 0.5\nset yrange [*:*]' "${plots[@]}"
}

# svg_plot SVG WIDTH TITLE XLABEL YLABEL SETTINGS PLOT...: one gnuplot figure
# (420 high) of the plot clauses, with extra `set` lines SETTINGS.
svg_plot() {
  local svg=$1 width=$2 title=$3 xlabel=$4 ylabel=$5 settings=$6
  shift 6
  local joined
  joined=$(printf '%s, ' "$@")
  gnuplot <<GP
set terminal svg size $width,420 dynamic font "sans,12" background rgb "white"
set termoption noenhanced
set output "$svg"
set title "$title"
set xlabel "$xlabel"
set ylabel "$ylabel"
set grid
set key top left
$settings
plot ${joined%, }
GP
}

# plot_lines SVG TITLE XLABEL YLABEL SCALE NAME=DAT...: one line of points per
# data file (columns x y), named NAME; SCALE is gnuplot's axis scaling, e.g.
# "logscale xy", or "" for linear axes.
plot_lines() {
  local svg=$1 title=$2 xlabel=$3 ylabel=$4 scale=$5
  shift 5
  local plots=() style=5
  for arg in "$@"; do
    plots+=("\"${arg#*=}\" using 1:2 with linespoints lw 2 pt $style title \"${arg%%=*}\"")
    style=$((style + 2))
  done
  svg_plot "$svg" 640 "$title" "$xlabel" "$ylabel" "${scale:+set $scale}" "${plots[@]}"
}

# rrt_only_copy SCENE OUT_FILE: a copy of SCENE whose planner block turns off the
# post-search shortcutting (shortcut_tries 0, corner_cut_passes 0), so the raw path
# is RRT*'s own, as in the paper; SCENE must not have a planner block of its own.
rrt_only_copy() {
  if grep -q '^planner:' "$1"; then
    echo "rrt_only_copy: $1 already has a planner block" >&2
    exit 1
  fi
  { cat "$1"; echo "planner: {shortcut_tries: 0, corner_cut_passes: 0}"; } > "$2"
}
