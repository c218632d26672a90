#!/usr/bin/env bash
# Experiment 6: MovingAI maps (../shared/movingai or MOVINGAI=folder), cells of side 1,
# agents of radius sqrt(2)/4. random-32-32-10 with the shipped scenario file (the first
# N of its entries; CE-CBS seeds 1..5), den520d with random free cells (5 instances per
# N, import seeds 1..5, CE-CBS seed 1). N = 5, 10, 20, 30, ... until the 60 s limit
# stops most runs (fewer than half solved); grid CBS (bodies ignored) on the same
# scenarios. Reports success rate, sum of costs against the lower bound and grid CBS,
# runtime.
source "$(dirname "$0")/common.sh"
ensure_tools
out=$(out_dir real_maps)
movingai=${MOVINGAI:-$root/../shared/movingai}
limit=${TIME_LIMIT:-60}
max_agents=${MAX_AGENTS:-100}

# solved_share CSV: solved runs / runs (the status column found by its header)
solved_share() {
  awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "status") c = i; next}
           {n++; if ($c == "solved") s++} END {printf "%.2f", (n ? s / n : 0)}' "$1"
}

run_map() {
  local map=$1 mode=$2
  local ce=() grid=()
  local n=5
  while [ "$n" -le "$max_agents" ]; do
    local dir="$out/$map/n$n"
    mkdir -p "$dir/scenes"
    if [ "$mode" = scen ]; then
      "$cecbs" import "$movingai/$map.map" "$movingai/$map-random-1.scen" --agents "$n" -q \
        -o "$dir/scenes/${map}_n$n.yaml"
      seeds=1..5 batch "$dir/cecbs.csv" "$dir/scenes" -- --time-limit "$limit"
    else
      for k in 1 2 3 4 5; do
        "$cecbs" import "$movingai/$map.map" --agents "$n" --seed "$k" -q -o "$dir/scenes/${map}_n${n}_i$k.yaml"
      done
      seeds=1 batch "$dir/cecbs.csv" "$dir/scenes" -- --time-limit "$limit"
    fi
    seeds=1 batch "$dir/grid.csv" "$dir/scenes" -- --algorithm grid-cbs --time-limit "$limit"
    ce+=("$n=$dir/cecbs.csv")
    grid+=("$n=$dir/grid.csv")
    local share
    share=$(solved_share "$dir/cecbs.csv")
    echo "$map: $n agents, CE-CBS solved share $share"
    awk -v s="$share" 'BEGIN {exit !(s < 0.5)}' && break
    if [ "$n" -lt 10 ]; then n=10; else n=$((n + 10)); fi
  done
  local cols="x,runs,solved,on grid,SoC median,lower bound,ratio median,expanded median,runtime median [s]"
  {
    echo "$map: CE-CBS"
    python3 "$here/summarize.py" --columns "$cols" "$out/${map}_cecbs" "${ce[@]}"
    echo
    echo "$map: grid CBS (bodies ignored)"
    python3 "$here/summarize.py" --columns "$cols" "$out/${map}_grid" "${grid[@]}"
    echo
  } | tee -a "$out/summary.md"
  gnuplot <<GP
set terminal svg size 640,420 dynamic font "sans,12" background rgb "white"
set termoption noenhanced
set output "$out/${map}_success.svg"
set title "$map: share of runs solved within ${limit} s"
set xlabel "agents"
set ylabel "solved share"
set yrange [0:1.05]
set grid
plot "$out/${map}_cecbs_summary.dat" using 1:(\$3/\$2) with linespoints lw 2 pt 5 title "CE-CBS", \
     "$out/${map}_grid_summary.dat" using 1:((\$3+\$4)/\$2) with linespoints lw 2 pt 7 title "grid CBS (plan on its grid)"
GP
}

: > "$out/summary.md"
run_map random-32-32-10 scen
run_map den520d random
first=$(ls "$out/random-32-32-10/n10/scenes/"*.yaml | head -1)
"$cecbs" solve "$first" --waiting never --polish false --seed 1 --time-limit "$limit" -q -o "$out/plan_random-32-32-10_n10.yaml" \
  --svg "$out/plan_random-32-32-10_n10.svg" || true
echo "results in $out"
