#!/usr/bin/env bash
# System test of deploy/lost-team: the README's command (4 agents, time scale
# 20), for 20 min of robot time (60 s of wall time: the README's 10 min leaves
# too little room for a first trip under asan), runs a team and the monitor on
# a free domain, ends by itself and prints Table I with the trips the monitor
# logged; SIGINT (Ctrl-C) stops every process it started; bad arguments exit
# 2 with one line. No process it started outlives it.
# Usage: lost_team.sh SOURCE_DIR BIN_DIR
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
src=$(cd "$1" && pwd) bin=$(cd "$2" && pwd)
work=$(mktemp -d)
cleanup() {
  pkill -KILL -f "$work/" 2>/dev/null || true
  show_logs "$work/run/logs"
  show_statuses "$work/run/monitor/status.csv"
  rm -rf "$work"
}
trap cleanup EXIT
left() { pgrep -f "$work/$1/" | wc -l; }

rc=0
timeout 120 "$src/deploy/lost-team" --scenario "$src/deploy/scenarios/office.yaml" --robots 4 --time-scale 20 \
  --duration 20min --bin-dir "$bin" --out "$work/run" --no-console > "$work/out.txt" 2> "$work/err.txt" || rc=$?
cat "$work/out.txt"
check "lost-team ends by itself with exit 0 (got $rc)" "[ $rc -eq 0 ]"
check "it ran on a domain it chose and says so" "grep -qE 'on domain [0-9]+' '$work/err.txt'"
check "it wrote each agent's config" "[ \$(ls '$work/run/agents' | wc -l) -eq 4 ]"
logged=$(logged_trips "$work/run/monitor/trips.csv")
reported=$(reported_trips "$work/run/monitor/status.csv")
check "the team makes trips ($reported by the robots' statuses)" "[ $reported -ge 1 ]"
check "the monitor logged the trips the robots report ($logged of $reported, at most one short per robot)" \
      "[ $logged -ge 1 ] && [ $logged -ge $((reported - 4)) ]"
check "Table I counts the $logged trips the monitor logged" "grep -qE '^total +$logged ' '$work/out.txt'"
check "no process outlives it" "[ \$(left run) -eq 0 ]"
check "it says each body is alone in its world, and which binaries it ran" \
      "grep -q 'robots do not see each other' '$work/err.txt' && grep -q \"binaries $bin/lost-agent\" '$work/err.txt'"
check "late joiners start when robot time reaches their start (office: ant at 90 s)" \
      "grep -q 'robots that join late, in robot time: bug at 30 s, fly at 60 s, ant at 90 s' '$work/err.txt' && grep -qE 'ant joins at (9[0-9]|1[0-9][0-9]) s' '$work/err.txt'"
check "it writes run.yaml and prints how to attach" \
      "grep -qE '^domain: [0-9]+$' '$work/run/run.yaml' && grep -qx 'team: lost' '$work/run/run.yaml' && grep -q -- '--run $work/run' '$work/err.txt'"

timeout 120 "$src/deploy/lost-team" --scenario "$src/deploy/scenarios/office.yaml" --robots 2 --time-scale 20 \
  --bin-dir "$bin" --out "$work/int" --no-console > "$work/int.txt" 2>&1 &
team=$!
for _ in $(seq 1 30); do [ "$(left int)" -ge 3 ] && break; sleep 0.5; done
sleep 3
check "lost-ctl --run attaches to the run by its folder" \
      "wait_for 20 '\"$bin/lost-ctl\" --run \"$work/int\" --wait 5s status 2>/dev/null | grep -qE \"^(tanis|bug) \"'"
kill -INT "$team"
rc=0; wait "$team" || rc=$?
check "Ctrl-C stops the team (exit $rc) and prints Table I" "[ $rc -eq 0 ] && grep -q 'TABLE I' '$work/int.txt'"
check "no process outlives Ctrl-C" "[ \$(left int) -eq 0 ]"

rc=0; "$src/deploy/lost-team" --scenario "$work/none.yaml" --bin-dir "$bin" 2> "$work/bad.txt" || rc=$?
check "a missing scenario exits 2 with one line naming it" \
      "[ $rc -eq 2 ] && [ \$(wc -l < '$work/bad.txt') -eq 1 ] && grep -q none.yaml '$work/bad.txt'"
rc=0; "$src/deploy/lost-team" --scenario "$src/deploy/scenarios/office.yaml" --time-scale 0 2> "$work/bad.txt" || rc=$?
check "a bad time scale exits 2 with one line" "[ $rc -eq 2 ] && [ \$(wc -l < '$work/bad.txt') -eq 1 ]"
rc=0; "$src/deploy/lost-team" --scenario "$src/deploy/scenarios/office.yaml" --bin-dir "$work" 2> "$work/bad.txt" || rc=$?
check "a --bin-dir without the tools exits 2 naming what it lacks" \
      "[ $rc -eq 2 ] && grep -q 'has no executable lost-agent' '$work/bad.txt'"
echo "lost_team: $fails failed"
[ "$fails" -eq 0 ]
