#!/usr/bin/env bash
# Fuzzes each libFuzzer target of a CECBS_FUZZ build for a bounded time (CI: 45 s each):
#   bash test/fuzz/run.sh BUILD_DIR [SECONDS] [TARGET...]
# Each target starts from its seeds (gathered by test/fuzz/CMakeLists.txt), the curated
# seeds/<name>/ and the regressions/<name>/, into a fresh corpus under BUILD_DIR/fuzz-run/.
# A crash, an uncaught exception, a leak, an input slower than 10 s or a process over
# 1 GiB is a finding: the reproducer is written to BUILD_DIR/fuzz-run/<name>/ and the run
# fails. To keep one as a regression test, copy it into regressions/<name>/.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:?usage: run.sh BUILD_DIR [SECONDS] [TARGET...]}" && pwd)
seconds=${2:-45}
shift $(( $# < 2 ? $# : 2 ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario solution movingai planner instances)
status=0
for name in "${targets[@]}"; do
  out=$build/fuzz-run/$name
  rm -rf "$out"
  mkdir -p "$out/corpus"
  dirs=()
  for d in "$build/test/fuzz/seeds/$name" "$here/seeds/$name" "$here/regressions/$name"; do
    [ -d "$d" ] && dirs+=("$d")
  done
  dict=()
  [ "$name" = movingai ] || dict=(-dict="$here/yaml.dict")
  echo "== fuzz $name (${seconds} s)"
  # timeout: libFuzzer's own report of a hang can itself deadlock (seen in a local run, its
  # alarm handler never returned), so the whole run is bounded from outside too.
  if ! timeout -k 10 $((seconds + 120)) "$build/bin/fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 \
        -print_final_stats=1 -artifact_prefix="$out/" "${dict[@]}" "$out/corpus" "${dirs[@]}" \
        >"$out/log" 2>&1; then
    tail -n 60 "$out/log"
    echo "fuzz $name: finding, reproducer in $out/" >&2
    status=1
  fi
  grep -E '^#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units' "$out/log" || true
done
exit $status
