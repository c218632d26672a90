#!/usr/bin/env bash
# SI-RRT*'s CircleEnv benchmark (circle obstacles, disks of radius 0.5 at speed
# 0.5): each instance imported exactly (`cecbs import`), and the same instance
# with every circle covered by 8 horizontal strips (boxes that contain it: the
# conservative cover a box-only planner needs). Runs `cecbs solve --algorithm pp`
# on both, and, when SIRRT names a built SI-RRT-Star checkout, its SI-CPP
# (`-a pp`) and SI-CCBS (`-a cbs`, up to CCBS_MAX agents) under `timeout LIMIT`;
# one run at a time. Every cecbs plan is validated against the exact circles.
#
#   SIRRT=/path/to/SI-RRT-Star circle_env.sh
#
# Environment (common.sh): OUT, BUILD_DIR; SIRRT (a checkout with its build/SI-RRTStar
# and benchmark/, required: the instances are its files); ENVS (default "10 20"), SIZES
# (default "10 20 40 100 200"), TESTS (instance numbers, default "0"), LIMIT (seconds,
# default 60), CCBS_MAX (default 40), PP_FLAGS (more flags for cecbs, default none).
# Writes OUT/circle_env.tsv (instance, planner, status, flowtime, makespan, the
# planner's own time, wall s, peak KB, valid) and prints it as a Markdown table.
source "$(dirname "$0")/common.sh"
ensure_tools
out=$(out_dir circle_env)
: "${SIRRT:?set SIRRT to a built SI-RRT-Star checkout (its benchmark/ holds the instances)}"
limit=${LIMIT:-60}
tsv=$out/circle_env.tsv
printf "instance\tplanner\tstatus\tflowtime\tmakespan\ttime_s\twall_s\tpeak_kb\tvalid\n" > "$tsv"
mkdir -p "$out/scen" "$out/plans" "$out/logs"

# cover IN OUT: each `{type: circle, center: [x, y], radius: r}` line replaced by 8 boxes.
cover() {
  python3 - "$1" "$2" <<'PY'
import math, re, sys
pat = re.compile(r"^(\s*)- \{type: circle, center: \[([^,]+), ([^\]]+)\], radius: ([^}]+)\}$")
out = []
for line in open(sys.argv[1]):
    m = pat.match(line.rstrip("\n"))
    if not m:
        out.append(line)
        continue
    ind, cx, cy, r = m.group(1), float(m.group(2)), float(m.group(3)), float(m.group(4))
    for k in range(8):
        y0, y1 = cy - r + 2 * r * k / 8, cy - r + 2 * r * (k + 1) / 8
        dy = 0.0 if y0 <= cy <= y1 else min(abs(y0 - cy), abs(y1 - cy))
        hw = math.sqrt(max(0.0, r * r - dy * dy)) * (1 + 1e-12)
        out.append("%s- {min: [%r, %r], max: [%r, %r]}\n" % (ind, cx - hw, y0, cx + hw, y1))
open(sys.argv[2], "w").writelines(out)
PY
}

# peer INSTANCE ENV N T ALGO NAME: one SI-RRT* run, its own report parsed.
peer() {
  local inst=$1 e=$2 n=$3 t=$4 algo=$5 name=$6 log=$out/logs/$1_$6.log
  mkdir -p "$SIRRT/solution/CircleEnv_$e/agents$n" "$SIRRT/data/CircleEnv_$e/agents$n"
  local rc=0
  (cd "$SIRRT" && /usr/bin/time -o "$log.time" -f "%e %M" timeout "$limit" ./build/SI-RRTStar \
    -m CircleEnv -o "$e" -r "$n" -t "$t" -a "$algo" > "$log" 2>&1) || rc=$?
  read -r w m < <(tail -1 "$log.time")
  local st="timeout(rc=$rc)" soc=- mk=- ct=-
  if grep -q '^computation time' "$log"; then
    st=solved
    grep -q 'Conflict exists' "$log" && st=solved_with_conflicts
    soc=$(sed -n 's/^sum of cost: //p' "$log"); mk=$(sed -n 's/^makespan: //p' "$log")
    ct=$(sed -n 's/^computation time: //p' "$log")
  fi
  printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t-\n" "$inst" "$name" "$st" "$soc" "$mk" "$ct" "$w" "$m" >> "$tsv"
}

# ours INSTANCE SCENARIO NAME: one cecbs run, validated against the exact scenario.
ours() {
  local inst=$1 scenario=$2 name=$3 plan=$out/plans/$1_$3.yaml log=$out/logs/$1_$3.log
  rm -f "$plan"
  /usr/bin/time -o "$log.time" -f "%e %M" "$cecbs" solve "$scenario" --algorithm pp ${PP_FLAGS:-} \
    --time-limit "$limit" -o "$plan" > "$log" 2>&1 || true
  read -r w m < <(tail -1 "$log.time")
  local field st soc mk rt ok=no
  field() { [ -f "$plan" ] && sed -n "s/^$1: \(.*\)$/\1/p" "$plan" | head -1; }
  st=$(field status); soc=$(field "  sum_of_costs"); mk=$(field "  makespan"); rt=$(field "  runtime_s")
  [ -z "$st" ] && st=$(sed -n 's/^error: .*: \(agents\[[0-9]*\]\.[a-z]*\): .*/invalid_input(\1)/p' "$log" | head -1)
  [ "$st" = solved ] && "$cecbs" validate -q "$out/scen/$inst.yaml" "$plan" > /dev/null 2>&1 && ok=yes
  printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$inst" "$name" "${st:-none}" "${soc:--}" "${mk:--}" "${rt:--}" \
    "$w" "$m" "$ok" >> "$tsv"
}

for e in ${ENVS:-10 20}; do
  for n in ${SIZES:-10 20 40 100 200}; do
    for t in ${TESTS:-0}; do
      inst=CircleEnv_${e}_${n}_${t}
      "$cecbs" import "$SIRRT/benchmark/CircleEnv_$e/agents$n/$inst.yaml" -q -o "$out/scen/$inst.yaml"
      cover "$out/scen/$inst.yaml" "$out/scen/${inst}_cover8.yaml"
      peer "$inst" "$e" "$n" "$t" pp SI-CPP
      [ "$n" -le "${CCBS_MAX:-40}" ] && peer "$inst" "$e" "$n" "$t" cbs SI-CCBS
      ours "$inst" "$out/scen/$inst.yaml" cecbs_pp_exact
      ours "$inst" "$out/scen/${inst}_cover8.yaml" cecbs_pp_cover8
    done
  done
done
echo "| $(head -1 "$tsv" | sed 's/\t/ | /g') |"
echo "|$(head -1 "$tsv" | sed 's/[^\t]*/---/g; s/\t/|/g')|"
tail -n +2 "$tsv" | sed 's/\t/ | /g; s/^/| /; s/$/ |/'
