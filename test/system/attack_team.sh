#!/usr/bin/env bash
# System test of hostile input against a live team: lost-team runs four
# agents and the monitor at time scale 20 for PHASE of wall time with
# lost_attack flooding every lost topic at RATE samples a second from the
# team's domain. Checks:
#   - no process died, and the attack really was a flood: it delivered at
#     least MIN_RATE samples a second (see ATTACK_MIN_RATE);
#   - the team still makes trips; with ATTACK_MIN_SHARE > 0, an undisturbed
#     run comes first and the attacked trips must reach that share of its
#     trips (the measurement: ATTACK_NICE=10 ATTACK_PHASE_S=600
#     ATTACK_MIN_SHARE=0.9, three pairs at 97.5% to 103.9%; a 60-s run is
#     too noisy for a share: the first trip's time decides it, and three
#     attacked 60-s runs in a row made 8, 9 and 28 trips);
#   - no agent's or the monitor's memory grew by more than 10 MB from 20 s
#     into the attack to its end;
#   - the trip log holds the team's robots only: every forged trip, for a
#     robot not in the team or in a member's name, was rejected and counted;
#   - the agents counted the forged trails and the Events of a non-operator;
#   - the warnings are a digest (a line per reason per interval), not a line
#     per sample.
# Usage: attack_team.sh SOURCE_DIR BIN_DIR DOMAIN [--sanitized]
#   ATTACK_KEEP=DIR copies the run's files (configs, logs, the monitor's) there.
#   ATTACK_NICE=N (default 19) is the attacker's nice: at 19 on 2 cores it
#   delivered 4326 samples a second of 5000 beside the team; at 10, 5000.
#   ATTACK_MIN_RATE=N (default 1000) is the delivered rate below which the
#   run did not test a flood. Not a share of RATE: at nice 19 the attacker
#   sends only with what the team and the tests beside it leave, and CI's
#   host, with ASan, left it 2262 a second. 1000 is still 500 times what an
#   agent takes from one sender (max_trails_per_s 2).
#   --sanitized (the asan preset): memory is shown, not checked. ASan keeps
#   freed memory in quarantine (up to 256 MB), so a flood of samples, each
#   allocated and freed, grows every process by tens of MB that no leak holds.
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
src=$(cd "$1" && pwd) bin=$(cd "$2" && pwd) domain=$3
sanitized=${4:-}
PHASE=${ATTACK_PHASE_S:-60}        # wall seconds per run
RATE=${ATTACK_RATE:-5000}
NICE=${ATTACK_NICE:-19}            # the attacker's autogroup nice (see below)
MIN_SHARE=${ATTACK_MIN_SHARE:-0}
MIN_RATE=${ATTACK_MIN_RATE:-1000}
work=$(mktemp -d)
cleanup() {
  pkill -KILL -f "$work/" 2>/dev/null || true
  [ -n "${attacker:-}" ] && kill -KILL "$attacker" 2>/dev/null || true
  [ -n "${ATTACK_KEEP:-}" ] && cp -r "$work" "$ATTACK_KEEP"; rm -rf "$work"
}
trap cleanup EXIT
robots=tanis,bug,fly,ant
robot_minutes=$((PHASE * 20 / 60))

# run_team OUT: the team for PHASE of wall time; prints lost-team's exit code.
run_team() {
  local rc=0
  timeout $((PHASE + 60)) "$src/deploy/lost-team" --scenario "$src/deploy/scenarios/office.yaml" --robots 4 \
    --time-scale 20 --duration "${robot_minutes}min" --domain "$domain" --bin-dir "$bin" --out "$work/$1" \
    --no-console > "$work/$1.txt" 2>&1 || rc=$?
  echo "$rc"
}
# rss_mb NAME: resident memory (MB) of the run's agent NAME, or of the monitor.
rss_kb() {
  local pid
  if [ "$2" = monitor ]; then pid=$(pgrep -f "lost-monitor .*$work/$1/monitor" | head -1)
  else pid=$(pgrep -f "lost-agent --config $work/$1/agents/$2.yaml" | head -1); fi
  [ -n "$pid" ] && awk '/^VmRSS/ {print $2}' "/proc/$pid/status" || echo 0
}

compare=$(python3 -c "print(1 if $MIN_SHARE > 0 else 0)")
if [ "$compare" = 1 ]; then
  rc=$(run_team calm)
  check "the undisturbed team ends by itself (exit $rc)" "[ $rc -eq 0 ]"
  calm=$(logged_trips "$work/calm/monitor/trips.csv")
  echo "undisturbed: $calm trips in $robot_minutes min of robot time"
fi

run_team attacked > "$work/attacked.rc" &
team=$!
for _ in $(seq 1 30); do [ -n "$(pgrep -f "lost-monitor .*$work/attacked/monitor")" ] && break; sleep 0.5; done
# At a low priority: the attack is what arrives from the network, and on
# this one host its own generating must not take the team's CPU. With the
# kernel's autogroups (Debian's default), nice acts only within a session, and
# lost-team starts each agent in a session of its own: so the attacker gets a
# session too, whose autogroup is then set to NICE. Measured without it:
# agents' steps waited up to 96 ms for a CPU (perf sched) while the attacker's
# sending thread ran for 52 ms straight.
setsid nice -n "$NICE" "$bin/lost_attack" --domain "$domain" --profiles "$src/deploy/dds/profiles.xml" --participant-profile "$LOCAL_PROFILE" \
  --robots "$robots" --rate "$RATE" --seconds $((PHASE - 5)) > "$work/attack.txt" 2>&1 &
attacker=$!
sleep 0.2
echo "$NICE" 2> /dev/null > "/proc/$attacker/autogroup" || true   # no autogroups: nice alone
sleep 20
declare -A before
for who in tanis bug fly ant monitor; do before[$who]=$(rss_kb attacked "$who"); done
sleep $((PHASE - 32))
grown=""
for who in tanis bug fly ant monitor; do
  after=$(rss_kb attacked "$who")
  echo "memory of $who: ${before[$who]} kB 20 s into the attack, $after kB near its end"
  [ "${before[$who]}" -gt 0 ] && [ "$after" -gt 0 ] || grown="$grown $who(gone)"
  [ $((after - before[$who])) -le 10240 ] || grown="$grown $who"
done
wait "$attacker" || true
attacker=
wait "$team" || true
rc=$(cat "$work/attacked.rc")
cat "$work/attack.txt"
attacked=$(logged_trips "$work/attacked/monitor/trips.csv")
reported=$(reported_trips "$work/attacked/monitor/status.csv")
echo "attacked: $attacked trips logged in $robot_minutes min of robot time ($reported by the robots' statuses)"
mlog=$work/attacked/logs/monitor.log

check "the attacked team ends by itself: no agent or monitor died (exit $rc)" "[ $rc -eq 0 ]"
sent=$(sed -n 's/^lost_attack: sent \([0-9]*\) samples in.*/\1/p' "$work/attack.txt")
check "the attack delivered at least $MIN_RATE samples a second for its time (${sent:-0} samples in $((PHASE - 5)) s)" \
      "[ ${sent:-0} -ge $((MIN_RATE * (PHASE - 5))) ]"
check "the attacked team still makes trips ($reported by the robots' statuses)" "[ $reported -ge 1 ]"
check "the monitor logged the trips the robots report ($attacked of $reported, at most one short per robot)" "[ $attacked -ge 1 ] && [ $attacked -ge $((reported - 4)) ]"
if [ "$compare" = 1 ]; then
  check "the attacked team made at least $MIN_SHARE of the undisturbed trips ($attacked against $calm)" \
        "python3 -c 'import sys; sys.exit(0 if $attacked >= $MIN_SHARE * $calm else 1)'"
fi
if [ "$sanitized" != "--sanitized" ]; then
  check "no process grew by more than 10 MB under attack:${grown:- none did}" "[ -z '$grown' ]"
fi
strangers=$(tail -n +2 "$work/attacked/monitor/trips.csv" | cut -d, -f1 | sort -u | grep -vxE 'tanis|bug|fly|ant' || true)
check "the trip log holds the team's robots only (others: ${strangers:-none})" "[ -z '$strangers' ]"
stop_line=$(grep 'monitor stopped' "$mlog" || true)
echo "$stop_line"
check "the monitor counted forged trips (trip/forged_sender) and trips of robots not in the team (trip/not_in_team)" \
      "echo '$stop_line' | grep -q 'trip/forged_sender [1-9]' && echo '$stop_line' | grep -q 'trip/not_in_team [1-9]'"
check "the monitor counted the hostile trails and statuses" \
      "echo '$stop_line' | grep -q 'trail/forged_sender [1-9]' && echo '$stop_line' | grep -q 'status/'"
digest=$(grep -c 'rejected [0-9]* samples as' "$mlog" || true)
reasons=$(echo "$stop_line" | grep -o '[a-z_]*/[a-z_]* [0-9]*' | wc -l)
check "the monitor's warnings are a digest: $digest lines for $reasons reasons over $PHASE s" \
      "[ $digest -ge 1 ] && [ $digest -le $(((PHASE / 10 + 2) * (reasons + 2))) ] && [ \$(wc -l < '$mlog') -lt 2000 ]"
for who in tanis bug; do
  check "$who counted forged trails and the Events of a non-operator in its digest" \
        "grep -q 'samples as forged_sender' '$work/attacked/logs/$who.log' && grep -q 'samples as not_an_operator' '$work/attacked/logs/$who.log'"
done
show_logs "$work/attacked/logs"
show_statuses "$work/attacked/monitor/status.csv"
echo "attack_team: $fails failed"
[ "$fails" -eq 0 ]
