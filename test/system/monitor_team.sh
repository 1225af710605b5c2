#!/usr/bin/env bash
# System test: three lost-agent processes (time scale 20) and lost-monitor on
# this test's own DDS domain. Trips appear in the monitor's trips.csv. kill -9
# the monitor and start it again: no trip is lost or doubled (the agents'
# reliable, transient-local lost/trip history fills the gap). An agent killed
# and restarted with a state_dir numbers on, and no shared-memory port is left
# behind. `lost-monitor report` rebuilds
# Table I and valid SVG (xmllint). lost-ctl prints every agent's status and
# delivers an Event; bad arguments exit 2. Every wait is bounded; every
# process started is stopped, whatever happens.
# Usage: monitor_team.sh LOST_AGENT LOST_MONITOR LOST_CTL TRIP_LISTENER DEPLOY_DIR DOMAIN
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
agent=$1 monitor=$2 ctl=$3 listener=$4 deploy=$(cd "$5" && pwd) domain=$6
team=monitor-test-$domain
profiles=$deploy/dds/profiles.xml
work=$(mktemp -d)
here=$(cd "$(dirname "$0")" && pwd)
out=$work/out
pids=()
cleanup() {
  show_logs "$work"
  stop_pids "${pids[@]}"
  rm -rf "$work"
}
trap cleanup EXIT
logged() { logged_trips "$out/trips.csv"; }
keys() { tail -n +2 "$out/trips.csv" | cut -d, -f1,2 | sort; }
heard() { cut -d' ' -f1,2 "$work/heard" | tr ' ' , | sort -u; }

epoch=$(date +%s)
for r in tanis bug fly; do
  cat > "$work/$r.yaml" <<YAML
name: $r
team: $team
domain: $domain
state_dir: state
driver: {kind: sim, scenario: $deploy/scenarios/office.yaml, time_scale: 20, epoch: $epoch}
dds: {profiles: $profiles, participant_profile: $LOCAL_PROFILE}
log: {level: warn}
YAML
done
run_monitor() {
  "$monitor" --domain "$domain" --team "$team" --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" --scenario "$deploy/scenarios/office.yaml" \
             --out "$out" --console >> "$work/console.txt" 2>> "$work/monitor.log" &
  monitor_pid=$!
  pids+=($!)
}
"$listener" --domain "$domain" --team "$team" --profiles "$profiles" --seconds 900 > "$work/heard" &
pids+=($!)
declare -A agent_pid
for r in tanis bug fly; do
  "$agent" --config "$work/$r.yaml" 2> "$work/$r.log" &
  agent_pid[$r]=$!
  pids+=($!)
done
run_monitor

check "trips appear in trips.csv (3 within 420 s)" "wait_for ${FIRST_WAIT:-420} '[ \$(logged) -ge 3 ]'"
[ "$fails" -eq 0 ] || exit 1
{ kill -KILL "$monitor_pid" && wait "$monitor_pid"; } 2>/dev/null || true
at_kill=$(logged)
check "while the monitor is down the team makes 2 more trips" \
      "wait_for 420 '[ \$(wc -l < \"$work/heard\") -ge \$((at_kill + 2)) ]'"
run_monitor
check "the restarted monitor logs every trip the team made (within 60 s)" \
      "wait_for 60 '[ -z \"\$(comm -23 <(heard) <(keys))\" ]'"
check "no trip is doubled" "[ -z \"\$(keys | uniq -d)\" ]"
check "the monitor said it reloaded its log" "grep -q 'trips already logged' '$work/monitor.log'"

# An agent restarted with a state_dir numbers its trips on: no conflicting key.
fly_max=$(grep '^fly ' "$work/heard" | cut -d' ' -f2 | sort -n | tail -1 || true)
{ kill -KILL "${agent_pid[fly]}" && wait "${agent_pid[fly]}"; } 2>/dev/null || true
"$agent" --config "$work/fly.yaml" 2> "$work/fly2.log" &
agent_pid[fly]=$!
pids+=($!)
# The default profile keeps off shared memory, which a kill -9 like the one
# above leaves behind: no Fast DDS port of this domain (7400 + 250 domain +
# 0..249) is in /dev/shm.
shm_ports() { for p in $(seq $((7400 + 250 * domain)) $((7649 + 250 * domain))); do
                [ -e "/dev/shm/fastrtps_port$p" ] && echo "$p"; done; true; }
check "the team opened no shared-memory port (domain $domain)" "[ -z \"\$(shm_ports)\" ]"
check "the state file holds fly's next trip index" "[ \$(cat '$work/state/fly.trip' 2>/dev/null || echo 0) -eq \$(( ${fly_max:--1} + 1 )) ]"

# Each lost-ctl is a new participant that must discover all three within its
# --wait; under asan, with other tests running, 2 s saw one agent (CI).
ctl_status() { "$ctl" --domain "$domain" --team "$team" --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" --wait 6s status > "$work/status.txt" 2>&1; }
check "lost-ctl status lists the three agents (the restarted fly within 10 tries of 6 s)" \
      "wait_for 10 'ctl_status && [ \$(grep -cE \"^(tanis|bug|fly) \" \"$work/status.txt\") -eq 3 ]'"
cat "$work/status.txt"
# An agent takes only its goal's Event: give tanis its goal, as a dock sensor would.
# Its goal changes with each trip (every few seconds at this time scale), so a
# goal read by one lost-ctl may be stale for the next. Each try offers both
# Events: lost-ctl event reads tanis's status itself and refuses (exit 2) the
# one that is not its goal, and sends the other. Then wait up to 10 s for the
# monitor to log that tanis took it. What lost-ctl said goes to ctl-event.log.
took_outside() {
  grep -qE "tanis: (its Place $1 (moved [0-9.]+ m|was set) by|took $1 as) an outside Event" "$work/monitor.log"
}
give_goal() {
  local ev
  for ev in source home; do
    if "$ctl" --domain "$domain" --team "$team" --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" \
         event tanis "$ev" >> "$work/ctl-event.log" 2>&1; then
      wait_for 10 "took_outside $ev"
      return
    fi
  done
  return 1
}
check "lost-ctl event reaches tanis, and the monitor logs that tanis took its goal as an outside Event (within 5 tries)" \
      "wait_for 5 give_goal"
refuse_other() {
  ctl_status && goal=$(awk '$1 == "tanis" {print $4}' "$work/status.txt") || return 1
  local other=home rc=0
  [ "$goal" = home ] && other=source
  "$ctl" --domain "$domain" --team "$team" --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" event tanis "$other" \
    2> "$work/ctl.err" > /dev/null || rc=$?
  [ $rc -eq 2 ]
}
check "lost-ctl refuses an Event that is not the robot's goal (exit 2, within 5 tries)" \
      "wait_for 5 refuse_other && grep -q \"an agent takes only its goal's Event\" '$work/ctl.err'"
rc=0; "$ctl" --domain "$domain" event 'bad name' home 2> "$work/ctl.err" || rc=$?
check "lost-ctl rejects a bad robot name with exit 2 and one line" "[ $rc -eq 2 ] && [ \$(wc -l < '$work/ctl.err') -eq 1 ]"
rc=0; "$ctl" --domain 999 status 2> /dev/null || rc=$?
check "lost-ctl rejects a bad domain with exit 2" "[ $rc -eq 2 ]"
rc=0; "$ctl" --domain "$domain" --interfaces 'lo,eth 0' status 2> "$work/ctl.err" || rc=$?
check "lost-ctl rejects a malformed interface with exit 2, naming it" "[ $rc -eq 2 ] && grep -q \"'eth 0'\" '$work/ctl.err'"
rc=0; "$monitor" --domain "$domain" --profiles "$profiles" --interfaces nosuchif0 --out "$work/if-out" --no-console 2> "$work/mon-if.err" || rc=$?
check "lost-monitor on an interface this host lacks exits 2 naming it, and makes no file" \
      "[ $rc -eq 2 ] && grep -q \"'nosuchif0'\" '$work/mon-if.err' && [ ! -e '$work/if-out' ]"
ctl_team() { "$ctl" --domain "$domain" --team "$team" --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" "$@"; }
rc=0; ctl_team event nobody home > "$work/ctl.out" 2> "$work/ctl.err" || rc=$?
check "lost-ctl refuses a robot no agent names (exit 2), listing those it heard" \
      "[ $rc -eq 2 ] && grep -q \"no robot 'nobody'\" '$work/ctl.err' && grep -q 'tanis' '$work/ctl.err' && [ ! -s '$work/ctl.out' ]"
rc=0; ctl_team event bug nowhere > "$work/ctl.out" 2> "$work/ctl.err" || rc=$?
check "lost-ctl refuses an Event outside the robot's task (exit 2), listing the task" \
      "[ $rc -eq 2 ] && grep -q \"'nowhere' is not in bug's task (source, home)\" '$work/ctl.err'"
check "lost-ctl --force sends it all the same" "ctl_team event --force bug nowhere | grep -q 'sent nowhere to bug'"
rc=0; "$ctl" --profiles /nope.xml status 2> "$work/ctl.err" || rc=$?
check "lost-ctl with a missing profiles file exits 2 with one line naming it" \
      "[ $rc -eq 2 ] && [ \$(wc -l < '$work/ctl.err') -eq 1 ] && grep -q '/nope.xml' '$work/ctl.err'"
rc=0; "$ctl" --profiles "$profiles" --participant-profile lost_participant_locl status 2> "$work/ctl.err" || rc=$?
check "a misspelt profile exits 2 and lists the profiles" \
      "[ $rc -eq 2 ] && grep -q \"no participant profile 'lost_participant_locl'\" '$work/ctl.err' && grep -q 'lost_participant_local' '$work/ctl.err'"
rc=0; "$ctl" --domain "$domain" --team nobody-here --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" --wait 2s \
        event tanis home 2> "$work/ctl.err" || rc=$?
check "lost-ctl on a team nobody is in says no agent matched within the wait (exit 1)" \
      "[ $rc -eq 1 ] && grep -q 'no agent matched within 2.0 s' '$work/ctl.err'"
rc=0; "$monitor" --domain "$domain" --team "$team" --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" \
        --out "$out" --no-console --duration 5s 2> "$work/mon2.err" || rc=$?
check "a second monitor on the same folder refuses (exit 2), naming the holder" \
      "[ $rc -eq 2 ] && grep -q \"pid $monitor_pid\" '$work/mon2.err'"
printf 'name: ghost\ndriver: {kind: sim, scenario: %s}\ndds: {profiles: %s, participant_profile: %s}\n' "$deploy/scenarios/office.yaml" "$profiles" "$LOCAL_PROFILE" > "$work/ghost.yaml"
rc=0; "$agent" --config "$work/ghost.yaml" 2> "$work/ghost.err" || rc=$?
check "an agent whose robot the scenario lacks exits 2, listing the scenario's robots" \
      "[ $rc -eq 2 ] && grep -q \"no robot 'ghost' (it has tanis, bug, fly, ant)\" '$work/ghost.err'"

kill -TERM "$monitor_pid"
rc=0; wait "$monitor_pid" || rc=$?
check "the monitor stops on SIGTERM with exit 0 (got $rc)" "[ $rc -eq 0 ]"
check "the console drew one line per update" "grep -q 'robots 3/3 online' '$work/console.txt'"

"$monitor" report "$out" --scenario "$deploy/scenarios/office.yaml" > "$work/report.txt" 2> "$work/report.log"
check "the report prints Table I with every trip" \
      "grep -q 'TABLE I' '$work/report.txt' && grep -qE '^total +'\$(logged)' ' '$work/report.txt'"
for f in events trails drift; do
  check "$f.svg is valid SVG" "xmllint --noout '$out/$f.svg' && grep -q '<svg' '$out/$f.svg'"
  check "$f.svg renders to a PNG of its size, not blank" "'$here/svg_renders.py' '$work/png' '$out/$f.svg'"
done
chmod a-w "$out"
(cd "$work" && "$monitor" report "$out" > /dev/null 2> "$work/report-ro.log") || true
chmod u+w "$out"
if [ "$(id -u)" -ne 0 ]; then   # root writes anywhere: the fallback is a non-root user's
  check "report of a folder it cannot write puts the SVGs in the current directory" "[ -s '$work/events.svg' ]"
fi
"$monitor" report "$out" --out "$work/figs" > /dev/null 2> "$work/report-out.log"
check "report --out writes the SVGs there" "xmllint --noout '$work/figs/trails.svg'"
rc=0; "$monitor" report "$work/nowhere" 2> "$work/report.err" || rc=$?
check "report of a missing folder exits 2 with one line" "[ $rc -eq 2 ] && [ \$(wc -l < '$work/report.err') -eq 1 ]"
echo "trips logged: $(logged); heard: $(wc -l < "$work/heard")"
echo "monitor_team: $fails failed"
[ "$fails" -eq 0 ]
