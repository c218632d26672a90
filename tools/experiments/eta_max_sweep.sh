#!/usr/bin/env bash
# Experiment 1 (the paper's eta_max experiment): three agents in a star on 540 x 540
# (data/experiments/scenes/star3_meet.yaml), eta_max = 1000, 2000, ..., 8000, 10 seeds
# each, in two configurations: as cecbs runs by default (RRT* + shortcutting), and RRT*
# only (shortcutting off, as in the paper). Plots sum of costs and high-level
# expansions against eta_max; renders seed 1 at eta_max 1000 and 8000 (SVG, RRT* only)
# and at 5000 (HTML animation, default).
source "$(dirname "$0")/common.sh"
ensure_tools
out=$(out_dir eta_max)
scene="$scenes/star3_meet.yaml"
rrt_only="$out/star3_meet_rrt_only.yaml"
rrt_only_copy "$scene" "$rrt_only"
: > "$out/summary.md"
for variant in default rrt_only; do
  input=$scene
  [ "$variant" = rrt_only ] && input=$rrt_only
  args=()
  for eta in 1000 2000 3000 4000 5000 6000 7000 8000; do
    batch "$out/${variant}_eta_$eta.csv" "$input" -- --eta-max "$eta" --eta-min 500
    args+=("$eta=$out/${variant}_eta_$eta.csv")
  done
  echo "## $variant" | tee -a "$out/summary.md"
  python3 "$here/summarize.py" --columns "x,runs,solved,SoC median,SoC std,SoC min,SoC max,expanded median,expanded mean,runtime median [s],ratio median" "$out/$variant" "${args[@]}" | tee -a "$out/summary.md"
  plot_points "$out/${variant}_cost.svg" "Star, 3 agents ($variant): sum of costs vs eta_max" "eta_max" \
    "sum of costs" "$out/$variant" 2
  plot_points "$out/${variant}_expanded.svg" "Star, 3 agents ($variant): high-level expansions vs eta_max" \
    "eta_max" "expanded nodes" "$out/$variant" 3
done
for eta in 1000 8000; do
  "$cecbs" solve "$rrt_only" --waiting never --polish false --seed 1 --eta-max "$eta" --eta-min 500 -q -o "$out/plan_rrt_only_eta$eta.yaml" \
    --svg "$out/plan_rrt_only_eta$eta.svg"
done
"$cecbs" solve "$scene" --waiting never --polish false --seed 1 --eta-max 5000 -q -o "$out/plan_eta5000.yaml" --html "$out/plan_eta5000.html"
echo "results in $out"
