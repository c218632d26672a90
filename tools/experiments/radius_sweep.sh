#!/usr/bin/env bash
# Experiment 3: two agents exchanging start and goal among obstacles, radius 1 to 10,
# 10 seeds each: sum of costs vs radius (the paper: strictly increasing).
source "$(dirname "$0")/common.sh"
ensure_tools
out=$(out_dir radius)
template="$scenes/swap2_among_obstacles.yaml"
args=()
for r in 1 2 3 4 5 6 7 8 9 10; do
  scene="$out/swap2_r$r.yaml"
  sed "s/^defaults: {radius: 5, speed: 1}$/defaults: {radius: $r, speed: 1}/" "$template" > "$scene"
  grep -q "radius: $r," "$scene" || { echo "radius_sweep: could not set the radius in $scene" >&2; exit 1; }
  batch "$out/r_$r.csv" "$scene"
  args+=("$r=$out/r_$r.csv")
done
python3 "$here/summarize.py" --columns "x,runs,solved,SoC median,SoC std,SoC min,SoC max,expanded median,lower bound,ratio median" "$out/radius" "${args[@]}" | tee "$out/summary.md"
plot_points "$out/radius_cost.svg" "Two agents swapping: sum of costs vs radius" "radius" "sum of costs" "$out/radius" 2
"$cecbs" solve "$out/swap2_r10.yaml" --waiting never --polish false --seed 1 -q -o "$out/plan_r10.yaml" --svg "$out/plan_r10.svg"
echo "results in $out"
