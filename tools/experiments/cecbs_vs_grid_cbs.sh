#!/usr/bin/env bash
# Experiment 4 (the paper's comparison with discrete CBS): three agents on 540 x 540
# with obstacles (data/star3.yaml), 10 seeds of CE-CBS against grid CBS on the
# 540 x 540 grid of unit cells, bodies ignored as in the paper, and with --inflate.
# (The paper: 1866 for grid CBS against 1522.5 on average for CE-CBS.)
source "$(dirname "$0")/common.sh"
ensure_tools
out=$(out_dir cecbs_vs_grid_cbs)
scene="$root/data/star3.yaml"
batch "$out/cecbs.csv" "$scene"
seeds=1 batch "$out/grid_cbs.csv" "$scene" -- --algorithm grid-cbs --cell 1
seeds=1 batch "$out/grid_cbs_inflated.csv" "$scene" -- --algorithm grid-cbs --cell 1 --inflate
python3 "$here/summarize.py" --columns "x,runs,solved,on grid,SoC median,SoC mean,SoC std,lower bound,ratio median,runtime median [s]" "$out/compare" "CE-CBS=$out/cecbs.csv" "grid-CBS=$out/grid_cbs.csv" \
  "grid-CBS-inflated=$out/grid_cbs_inflated.csv" | tee "$out/summary.md"
plot_groups "$out/compare_cost.svg" "star3: sum of costs, CE-CBS (median of 10 seeds) vs grid CBS" "sum of costs" \
  "median=$out/compare_summary.dat"
"$cecbs" solve "$scene" --waiting never --polish false --seed 1 -q -o "$out/plan_cecbs.yaml" --svg "$out/plan_cecbs.svg"
"$cecbs" solve "$scene" --algorithm grid-cbs -q -o "$out/plan_grid_cbs.yaml" --svg "$out/plan_grid_cbs.svg" || true
echo "results in $out"
