#!/usr/bin/env bash
# System test of the ROS 2 path: two lost-rosbot processes (robots of the
# office scenario as ROS 2 bases, time scale 10, publishing /clock) and two
# lost-agents with `driver.kind: ros2` and use_sim_time driving them over
# the ROS 2 graph (its own domain), sharing trails on the team's domain;
# lost-monitor logs their trips. Then one rosbot is killed with SIGKILL: its
# agent stops commanding (safety stop), says so in its log and its status,
# and moves on again when a rosbot comes back. Every wait is bounded; every
# process started is stopped, whatever happens.
# Usage: ros2_team.sh LOST_AGENT LOST_ROSBOT LOST_MONITOR DEPLOY_DIR TEAM_DOMAIN ROS_DOMAIN
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
agent=$1 rosbot=$2 monitor=$3 deploy=$(cd "$4" && pwd) domain=$5 ros_domain=$6
team=ros2-test-$domain
profiles=$deploy/dds/profiles.xml
scenario=$deploy/scenarios/office.yaml
work=$(mktemp -d)
out=$work/out
pids=()
cleanup() {
  show_logs "$work"
  stop_pids "${pids[@]}"
  rm -rf "$work"
}
trap cleanup EXIT

declare -A bot_pid
start_rosbot() {   # ROBOT LOG
  "$rosbot" --scenario "$scenario" --robot "$1" --ros-domain "$ros_domain" --time-scale 10 --profiles "$profiles" \
            --participant-profile ros2_participant_local --log-level info 2>> "$work/$2" &
  bot_pid[$1]=$!
  pids+=($!)
}
for r in tanis bug; do
  cat > "$work/$r.yaml" <<YAML
name: $r
team: $team
domain: $domain
task: [source, home]
start_event: home
driver:
  kind: ros2
  ros_domain: $ros_domain
  namespace: /$r
  use_sim_time: true
  stale_after_s: 0.5
dds: {profiles: $profiles, participant_profile: $LOCAL_PROFILE, ros2_participant_profile: ros2_participant_local}
log: {level: info}
YAML
  start_rosbot "$r" "rosbot-$r.log"
done
"$monitor" --domain "$domain" --team "$team" --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" \
           --out "$out" 2> "$work/monitor.log" &
pids+=($!)
for r in tanis bug; do
  "$agent" --config "$work/$r.yaml" 2> "$work/$r.log" &
  pids+=($!)
done

logged() { logged_trips "$out/trips.csv"; }
check "both agents start on the ROS 2 driver with sim time" \
      "wait_for 30 'grep -q \"driver ros2.*sim time\" \"$work/tanis.log\" && grep -q \"driver ros2.*sim time\" \"$work/bug.log\"'"
check "the rosbots hear commands and reach Places (an Event within 240 s)" \
      "wait_for 240 'grep -q \"] at \" \"$work/rosbot-tanis.log\" \"$work/rosbot-bug.log\"'"
check "lost-monitor logs trips of the ROS 2 robots (2 within 420 s)" "wait_for 420 '[ \$(logged) -ge 2 ]'"
check "no agent stopped for stale inputs while its rosbot ran" "! grep -q 'safety stop' '$work/tanis.log' '$work/bug.log'"

# The base dies: its agent holds it still and says why.
status_states() { grep "^bug," "$out/status.csv" | cut -d, -f4; }
{ kill -KILL "${bot_pid[bug]}" && wait "${bot_pid[bug]}"; } 2>/dev/null || true
check "bug's agent makes a safety stop within 5 s of its rosbot's death" \
      "wait_for 5 'grep -q \"safety stop: no odometry and scans\" \"$work/bug.log\"'"
check "bug's status says safety_stop (within 10 s)" "wait_for 10 'status_states | tail -1 | grep -qx safety_stop'"
check "tanis drives on" "! grep -q 'safety stop' '$work/tanis.log'"
distance() { grep "^bug," "$out/status.csv" | tail -1 | cut -d, -f9; }
stopped_at=$(distance)

# A rosbot comes back (its clock starts again at 0): the agent moves on.
start_rosbot bug rosbot-bug-2.log
check "bug's agent resumes when its rosbot is back (within 30 s)" "wait_for 30 'grep -q \"inputs fresh again\" \"$work/bug.log\"'"
check "bug's agent took the restarted clock in its stride" "wait_for 10 'grep -q \"rt/clock went back\" \"$work/bug.log\"'"
check "bug's status leaves safety_stop and it travels on (within 60 s)" \
      "wait_for 60 '[ \"\$(status_states | tail -1)\" != safety_stop ] && awk -v a=\$(distance) -v b=$stopped_at \"BEGIN{exit !(a > b + 1)}\"'"
[ "$fails" -eq 0 ]
