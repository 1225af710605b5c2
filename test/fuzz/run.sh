#!/usr/bin/env bash
# Every fuzz target of build-fuzz/bin: first its checked-in corpus and its
# regression inputs, each once (any crash, leak or hang over 1 s fails), then
# SECONDS of fuzzing from that corpus into a scratch copy (the checked-in one
# is not changed; a new finding is printed with the file to keep).
#   test/fuzz/run.sh [SECONDS] [TARGET...]     (make fuzz FUZZ_SECONDS=N)
# With LOST_FUZZ_RUNS=N, each target instead runs N inputs, however long that
# takes: the long run the README's figures come from (bench/fuzz_long.sh).
# Prints a table: target, executions, seconds, coverage (edges), result.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${LOST_FUZZ_BIN:-$root/build-fuzz/bin}
seconds=${1:-20}; shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_trail_msg fuzz_team_msgs fuzz_ros2_msgs fuzz_pgm fuzz_map_yaml fuzz_scenario_yaml fuzz_agent_config fuzz_logs)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
findings=${LOST_FUZZ_FINDINGS:-$root/build-fuzz/findings}   # crash, leak and timeout inputs are kept here
mkdir -p "$findings"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$root/test/lsan.supp
fails=0
rows=()
for t in "${targets[@]}"; do
  exe=$bin/$t
  [ -x "$exe" ] || { echo "run.sh: no $exe (cmake --preset fuzz && cmake --build --preset fuzz)" >&2; exit 2; }
  corpus=$here/corpus/${t#fuzz_}
  regressions=$here/regressions/${t#fuzz_}
  dirs=("$corpus")
  [ -d "$regressions" ] && dirs+=("$regressions")
  echo "== $t: replay ${dirs[*]}" >&2
  if ! (cd "$work" && "$exe" -timeout=1 -rss_limit_mb=2048 -runs=0 "${dirs[@]}" > "$work/$t.replay" 2>&1); then
    tail -30 "$work/$t.replay" >&2
    rows+=("| $t | - | - | - | replay FAILED |")
    fails=$((fails + 1))
    continue
  fi
  mkdir -p "$work/$t.corpus"
  cp "$corpus"/* "$work/$t.corpus/"
  budget=(-max_total_time="$seconds") budget_said="$seconds s"
  [ -n "${LOST_FUZZ_RUNS:-}" ] && budget=(-runs="$LOST_FUZZ_RUNS") budget_said="$LOST_FUZZ_RUNS inputs"
  echo "== $t: fuzz $budget_said" >&2
  rc=0
  (cd "$work" && "$exe" -timeout=1 -rss_limit_mb=2048 "${budget[@]}" -print_final_stats=1 \
     -artifact_prefix="$findings/$t-" "$work/$t.corpus" > "$work/$t.log" 2>&1) || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$t.log" | tail -1 || true)
  edges=$( (grep -o 'cov: [0-9]*' "$work/$t.log" || true) | tail -1 | cut -d' ' -f2)
  took=$( (grep -o 'Done [0-9]* runs in [0-9]* second' "$work/$t.log" || true) | awk '{print $5}')
  if [ "$rc" -ne 0 ]; then
    tail -40 "$work/$t.log" >&2
    for a in "$findings/$t-"*; do [ -e "$a" ] && echo "finding: $a (fix its cause; keep it in test/fuzz/regressions/${t#fuzz_}/)" >&2; done
    rows+=("| $t | ${execs:--} | ${took:-$seconds} | ${edges:--} | FAILED |")
    fails=$((fails + 1))
  else
    rows+=("| $t | ${execs:--} | ${took:-$seconds} | ${edges:--} | ok |")
  fi
done
echo "| target | executions | seconds | coverage (edges) | result |"
echo "|---|---:|---:|---:|---|"
printf '%s\n' "${rows[@]}"
[ "$fails" -eq 0 ]
