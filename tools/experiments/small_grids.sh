#!/usr/bin/env bash
# Experiment 5 (the paper's comparison with SMT-CBS on 4 x 4 grids): a 4 x 4 room of
# unit cells, agents of radius sqrt(2)/4 at cell centres swapping opposite corners,
# 2, 3 and 4 agents, with and without a 2 x 1 obstacle in the middle row. CE-CBS (10
# seeds) beside the lower bound, grid CBS (bodies ignored) and grid CBS --inflate.
source "$(dirname "$0")/common.sh"
ensure_tools
out=$(out_dir small_grids)
names=(room4x4_2 room4x4_3 room4x4_4 room4x4_obstacle_2 room4x4_obstacle_3 room4x4_obstacle_4)
ce=() grid=() inflated=()
for name in "${names[@]}"; do
  scene="$root/data/$name.yaml"
  [ -f "$scene" ] || scene="$scenes/$name.yaml"
  batch "$out/${name}_cecbs.csv" "$scene"
  seeds=1 batch "$out/${name}_grid.csv" "$scene" -- --algorithm grid-cbs
  seeds=1 batch "$out/${name}_grid_inflated.csv" "$scene" -- --algorithm grid-cbs --inflate
  ce+=("$name=$out/${name}_cecbs.csv")
  grid+=("$name=$out/${name}_grid.csv")
  inflated+=("$name=$out/${name}_grid_inflated.csv")
done
cols="x,runs,solved,on grid,SoC median,SoC std,lower bound,ratio median,expanded median,runtime median [s]"
{
  echo "CE-CBS"
  python3 "$here/summarize.py" --columns "$cols" "$out/cecbs" "${ce[@]}"
  echo
  echo "grid CBS (bodies ignored)"
  python3 "$here/summarize.py" --columns "$cols" "$out/grid" "${grid[@]}"
  echo
  echo "grid CBS --inflate"
  python3 "$here/summarize.py" --columns "$cols" "$out/grid_inflated" "${inflated[@]}"
} | tee "$out/summary.md"
# The lower bound is column 13 of each summary; plotted as its own line.
awk '!/^#/ {print $1, 0, 0, 0, $13}' "$out/cecbs_summary.dat" > "$out/bound_summary.dat"
plot_groups "$out/small_grids_cost.svg" "4 x 4 rooms: sum of costs" "sum of costs" \
  "CE-CBS median=$out/cecbs_summary.dat" "grid CBS=$out/grid_summary.dat" \
  "grid CBS inflated=$out/grid_inflated_summary.dat" "lower bound=$out/bound_summary.dat"
"$cecbs" solve "$root/data/room4x4_4.yaml" --waiting never --polish false --seed 1 -q -o "$out/plan_room4x4_4.yaml" --svg "$out/plan_room4x4_4.svg"
"$cecbs" solve "$root/data/room4x4_obstacle_3.yaml" --waiting never --polish false --seed 1 -q -o "$out/plan_room4x4_obstacle_3.yaml" \
  --svg "$out/plan_room4x4_obstacle_3.svg"
echo "results in $out"
