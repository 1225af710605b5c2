#!/usr/bin/env bash
# System test of the world suite (deploy/worlds): make_worlds.py generates
# every world of suite.txt, the same bytes twice; every leg of every world is
# 30 to 120 m; lost-sim loads every scenario and its map and runs the team
# for 2 minutes; a bad suite line or world name is refused naming it.
# Usage: world_suite.sh SOURCE_DIR LOST_SIM
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
src=$(cd "$1" && pwd) sim=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gen="$src/deploy/worlds/make_worlds.py"

python3 "$gen" --out "$work/a" > "$work/a.txt"
python3 "$gen" --out "$work/b" > /dev/null
expected=$(grep -cvE '^\s*(#|$)' "$src/deploy/worlds/suite.txt")
check "it generates every world of the suite ($expected)" "[ \$(ls '$work/a/scenarios' | wc -l) -eq $expected ]"
check "at least 24 worlds in at least 6 families" \
      "[ $expected -ge 24 ] && [ \$(ls '$work/a/scenarios' | sed 's/-[0-9]*\.yaml//' | sort -u | wc -l) -ge 6 ]"
check "the same suite gives the same bytes" "diff -r '$work/a' '$work/b' > /dev/null"
check "every leg is 30 to 120 m" \
      "awk '{for (i = 3; i < NF; i++) if (\$i < 30 || \$i > 120) bad = 1} END {exit bad}' '$work/a.txt'"
apart() {   # every strangers world: start_event "", four robots at four spots
  local f n=0
  for f in "$work"/a/scenarios/strangers-*.yaml; do
    grep -q '^start_event: ""' "$f" || return 1
    [ "$(grep '{name:' "$f" | grep -o 'x: [0-9.]*, y: [0-9.]*' | sort -u | wc -l)" -eq 4 ] || return 1
    n=$((n + 1))
  done
  [ "$n" -ge 4 ]
}
check "strangers' robots are switched on apart, knowing no Event" apart
loaded=0
for s in "$work"/a/scenarios/*.yaml; do
  if "$sim" --scenario "$s" --duration 2min --seed 1 --out "$work/run" --no-progress --threads 1 --no-html > /dev/null 2> "$work/sim.err"; then
    loaded=$((loaded + 1))
  else
    echo "lost-sim refused $s: $(cat "$work/sim.err")"
  fi
done
check "lost-sim loads and runs every world ($loaded of $expected)" "[ $loaded -eq $expected ]"
printf 'corridors 1\nmaze two\n' > "$work/bad.txt"
rc=0; python3 "$gen" --out "$work/c" --suite "$work/bad.txt" 2> "$work/bad.err" || rc=$?
check "a bad suite line is refused naming the file and line (exit $rc)" "[ $rc -ne 0 ] && grep -q 'bad.txt:2' '$work/bad.err'"
rc=0; python3 "$gen" --out "$work/c" castle-1 2> "$work/bad.err" || rc=$?
check "an unknown family is refused naming it (exit $rc)" "[ $rc -eq 2 ] && grep -q \"'castle-1'\" '$work/bad.err'"
echo "world_suite: $fails failed"
[ "$fails" -eq 0 ]
