#!/usr/bin/env bash
# Experiment 2: the minimum angle alpha between raw path segments, 0 to 150 degrees,
# eta_max 5000, 10 seeds each, on the star scene of experiment 1 and on a scene whose
# shortest paths turn sharply round the ends of two thin walls
# (data/experiments/scenes/hairpins3.yaml): sum of costs, expansions, RRT* replans, and
# the share of runs that meet alpha without replanning.
source "$(dirname "$0")/common.sh"
ensure_tools
out=$(out_dir min_angle)
: > "$out/summary.md"
for scene in star3_meet hairpins3; do
  args=()
  for alpha in 0 30 60 90 120 150; do
    batch "$out/${scene}_alpha_$alpha.csv" "$scenes/$scene.yaml" -- --min-angle "$alpha"
    args+=("$alpha=$out/${scene}_alpha_$alpha.csv")
  done
  echo "## $scene" | tee -a "$out/summary.md"
  python3 "$here/summarize.py" --columns "x,runs,solved,SoC median,SoC std,expanded median,replans mean,no replan,runtime median [s],ratio median" "$out/$scene" "${args[@]}" | tee -a "$out/summary.md"
  plot_points "$out/${scene}_cost.svg" "$scene: sum of costs vs minimum angle" "alpha [deg]" "sum of costs" \
    "$out/$scene" 2
  plot_points "$out/${scene}_replans.svg" "$scene: RRT* replans vs minimum angle" "alpha [deg]" "replans" \
    "$out/$scene" 5
done
for alpha in 0 150; do
  "$cecbs" solve "$scenes/hairpins3.yaml" --waiting never --polish false --seed 1 --min-angle "$alpha" -q -o "$out/plan_hairpins3_alpha$alpha.yaml" \
    --svg "$out/plan_hairpins3_alpha$alpha.svg" --raw
done
echo "results in $out"
