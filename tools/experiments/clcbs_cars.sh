#!/usr/bin/env bash
# cecbs and CL-CBS on CL-CBS's own car benchmark, one run at a time, in the
# same run on the same machine.
#
#   clcbs_cars.sh INSTANCE.yaml...     (CL-CBS's benchmark/ files)
#
# Environment (common.sh): OUT (results folder), BUILD_DIR; CLCBS (the CL-CBS
# binary, built from APRIL-ZJU/CL-CBS; unset: cecbs alone); LIMIT (seconds per
# run, default 60); ALGORITHM (cecbs's, default auto). For each instance: `cecbs import` (CL-CBS's car and
# obstacles, README "cecbs import"), `cecbs solve --time-limit LIMIT` under
# /usr/bin/time, `cecbs validate`; then CL-CBS under `timeout LIMIT` with its
# defaults. Writes OUT/clcbs.tsv:
#   instance, agents, program, status, wall_s, peak_kb, flowtime, sum_of_lengths, valid
# cecbs's flowtime is its sum of arrival times at speed 1 (its sum_of_costs with
# waits), sum_of_lengths the sum of its path lengths. CL-CBS's flowtime is the
# statistic it writes (its path lengths plus one step, 2.118, per wait;
# cl_cbs.cpp); it reports no plain sum of lengths. An instance that `cecbs
# import` refuses (a goal on an obstacle) is listed with status "refused".
source "$(dirname "$0")/common.sh"
[ -x "$cecbs" ] || BUILD_DIR="$build_dir" bash "$root/tools/setup.sh" build
out=$(out_dir clcbs_cars)
limit=${LIMIT:-60}
algorithm=${ALGORITHM:-auto}
tsv="$out/clcbs.tsv"
mkdir -p "$out/runs"

field() {  # field FILE KEY: the value of "  KEY: value" in a statistics block
  sed -n "s/^  $2: \(.*\)$/\1/p" "$1" | head -1
}
timed() {  # timed TIMEFILE: wall seconds and peak KB from /usr/bin/time -v
  awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, p, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + p[i]}
              /Maximum resident/ {kb = $2} END {printf "%.3f\t%s", s, kb}' "$1"
}

printf 'instance\tagents\tprogram\tstatus\twall_s\tpeak_kb\tflowtime\tsum_of_lengths\tvalid\n' > "$tsv"
for inst in "$@"; do
  name=$(basename "$inst" .yaml)
  run="$out/runs/$name"
  agents=$(grep -c '^ *- *start:\|^  - start:' "$inst" || true)
  if ! "$cecbs" import "$inst" -o "$run.scenario.yaml" -q 2> "$run.import.log"; then
    printf '%s\t%s\tcecbs %s\trefused\t\t\t\t\t\n' "$name" "$agents" "$algorithm" >> "$tsv"
  else
    agents=$(grep -c '^  - {name:' "$run.scenario.yaml")
    /usr/bin/time -v -o "$run.cecbs.time" "$cecbs" solve "$run.scenario.yaml" --algorithm "$algorithm" --time-limit "$limit" \
      -o "$run.cecbs.yaml" > "$run.cecbs.log" 2>&1 || true
    status=$(sed -n 's/^status: //p' "$run.cecbs.yaml" 2> /dev/null | head -1)
    valid=no
    "$cecbs" validate "$run.scenario.yaml" "$run.cecbs.yaml" > /dev/null 2>&1 && valid=yes
    printf '%s\t%s\tcecbs %s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$agents" "$algorithm" "${status:-error}" \
      "$(timed "$run.cecbs.time")" "$(field "$run.cecbs.yaml" flowtime)" \
      "$(field "$run.cecbs.yaml" sum_of_lengths)" "$valid" >> "$tsv"
  fi
  if [ -n "${CLCBS:-}" ]; then
    rm -f "$run.clcbs.yaml"
    /usr/bin/time -v -o "$run.clcbs.time" timeout "$limit" "$CLCBS" -i "$inst" -o "$run.clcbs.yaml" \
      > "$run.clcbs.log" 2>&1 || true
    status=timeout
    [ -s "$run.clcbs.yaml" ] && status=solved
    printf '%s\t%s\tCL-CBS\t%s\t%s\t%s\t\t\n' "$name" "$agents" "$status" "$(timed "$run.clcbs.time")" \
      "$(field "$run.clcbs.yaml" flowtime 2> /dev/null)" >> "$tsv"
  fi
  tail -n +2 "$tsv" | grep "^$name	" | cut -f3-
done
column -t -s$'\t' "$tsv"
