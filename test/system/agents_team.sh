#!/usr/bin/env bash
# System test: four lost-agent processes on office.yaml at time scale 20, on
# this test's own DDS domain, share trails and make trips, seen by a test
# subscriber on lost/trip. kill -9 one agent: the other three keep making
# trips. Restart it: it makes trips again. Every wait is bounded; every
# process started is stopped, whatever happens.
# When a check fails, the agents' logs and lost-ctl's view of their statuses
# (state, goal, trails received and merged) are printed.
# Usage: agents_team.sh LOST_AGENT TRIP_LISTENER LOST_CTL DEPLOY_DIR DOMAIN
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
agent=$1 listener=$2 ctl=$3 deploy=$(cd "$4" && pwd) domain=$5
work=$(mktemp -d)
pids=()
cleanup() {
  [ "$fails" -eq 0 ] || "$ctl" --domain "$domain" --team "system-test-$domain" --profiles "$deploy/dds/profiles.xml" \
    --participant-profile "$LOCAL_PROFILE" --wait 3s status > "$work/status.log" 2>&1 || true
  show_logs "$work"
  stop_pids "${pids[@]}"
  rm -rf "$work"
}
trap cleanup EXIT
epoch=$(date +%s)
for r in tanis bug fly ant; do
  cat > "$work/$r.yaml" <<YAML
name: $r
team: system-test-$domain
domain: $domain
driver: {kind: sim, scenario: $deploy/scenarios/office.yaml, time_scale: 20, epoch: $epoch}
dds: {profiles: $deploy/dds/profiles.xml, participant_profile: $LOCAL_PROFILE}
log: {level: warn}
YAML
done
"$listener" --domain "$domain" --team "system-test-$domain" --profiles "$deploy/dds/profiles.xml" --seconds 600 > "$work/trips" &
pids+=($!)
declare -A agent_pid
for r in tanis bug fly ant; do
  "$agent" --config "$work/$r.yaml" 2> "$work/$r.log" &
  agent_pid[$r]=$!
  pids+=($!)
done

trips() { wc -l < "$work/trips"; }
trips_of() { grep -c "^$1 " "$work/trips" || true; }

check "the team makes trips (3 within 420 s)" "wait_for ${FIRST_WAIT:-420} '[ \$(trips) -ge 3 ]'"
[ "$fails" -eq 0 ] || exit 1
echo "trips so far: $(trips)"

kill -KILL "${agent_pid[ant]}"
before=$(trips)
ant_before=$(trips_of ant)
check "after kill -9 of ant the other three keep making trips" "wait_for 420 '[ \$(trips) -ge \$((before + 3)) ]'"
check "a killed agent makes no trips" "[ \$(trips_of ant) -eq $ant_before ]"

sed 's/level: warn/level: info/' "$work/ant.yaml" > "$work/ant2.yaml"   # its start and trips in the log
"$agent" --config "$work/ant2.yaml" 2> "$work/ant2.log" &
agent_pid[ant]=$!
pids+=($!)
check "restarted, ant makes trips again" "wait_for 420 '[ \$(trips_of ant) -gt $ant_before ]'"
# Once per team-mate, the first trail it heard: how long discovery took.
check "restarted, ant logs the first trail of each of its three team-mates" \
      "[ \$(grep -cE 'first trail from (tanis|bug|fly): [123] team-mates heard' '$work/ant2.log') -eq 3 ]"

# SIGTERM stops an agent cleanly: exit 0.
for r in tanis bug fly; do kill -TERM "${agent_pid[$r]}"; done
for r in tanis bug fly; do
  rc=0
  wait "${agent_pid[$r]}" || rc=$?
  check "$r stops on SIGTERM with exit 0 (got $rc)" "[ $rc -eq 0 ]"
done
echo "trips: $(trips) ($(cut -d' ' -f1 "$work/trips" | sort | uniq -c | tr '\n' ' '))"
echo "agents_team: $fails failed"
[ "$fails" -eq 0 ]
