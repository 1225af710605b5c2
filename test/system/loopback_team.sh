#!/usr/bin/env bash
# System test: a local team keeps every DDS packet on loopback. deploy/lost-team
# with its default profile (lost_participant_local) runs three agents and a
# monitor (time scale 20, 20 min of robot time, 60 s of wall time) that make
# trips, while test/system/offhost_guard.sh watches every non-loopback
# interface of this host: none carries an RTPS datagram, and lo carries the
# team's (the control that the capture works). Needs tcpdump and CAP_NET_RAW
# (skipped, exit 77, without them).
# Usage: loopback_team.sh SOURCE_DIR BIN_DIR
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
src=$(cd "$1" && pwd) bin=$(cd "$2" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
cleanup() {
  [ -f "$work/guard/pids" ] && bash "$here/offhost_guard.sh" stop "$work/guard" > /dev/null 2>&1 || true
  pkill -KILL -f "$work/" 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

rc=0
bash "$here/offhost_guard.sh" start "$work/guard" || rc=$?
[ "$rc" -eq 0 ] || exit "$rc"
rc=0
timeout 120 "$src/deploy/lost-team" --scenario "$src/deploy/scenarios/office.yaml" --robots 3 --time-scale 20 \
  --duration 20min --bin-dir "$bin" --out "$work/run" --no-console > "$work/out.txt" 2> "$work/err.txt" || rc=$?
check "lost-team runs three agents and a monitor and ends with exit 0 (got $rc)" "[ $rc -eq 0 ]"
check "they used the local profile" "grep -q 'participant_profile: lost_participant_local' '$work/run/agents/tanis.yaml'"
trips=$(logged_trips "$work/run/monitor/trips.csv")
reported=$(reported_trips "$work/run/monitor/status.csv")
check "the team made trips ($reported by the robots' statuses, at least 1)" "[ $reported -ge 1 ]"
check "the monitor logged them ($trips of $reported, at most one short per robot)" "[ $trips -ge 1 ] && [ $trips -ge $((reported - 3)) ]"
rc=0
bash "$here/offhost_guard.sh" stop "$work/guard" > "$work/guard.txt" || rc=$?
rm -f "$work/guard/pids"
cat "$work/guard.txt"
check "no non-loopback interface carried a datagram of theirs" "[ $rc -eq 0 ]"
check "the capture saw their traffic on lo" "[ \$(cat '$work/guard/lo.count') -gt 0 ]"
[ "$fails" -eq 0 ] || { tail -20 "$work/err.txt" "$work"/run/logs/*.log; }
echo "loopback_team: $fails failed"
[ "$fails" -eq 0 ]
