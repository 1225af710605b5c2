#!/usr/bin/env bash
# A new user's first run: lost-agent, lost-monitor and lost-ctl started with
# no --profiles, no dds.profiles key and no FASTRTPS_DEFAULT_PROFILES_FILE
# find the source tree's deploy/dds/profiles.xml beside their build tree,
# name it in their log at start, and work together: the monitor logs the
# agent's status and lost-ctl prints it. (Only the participant profile is
# given: the loopback-only one, as in every test.)
# Usage: profiles_lookup.sh SOURCE_DIR BIN_DIR DOMAIN
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
src=$(cd "$1" && pwd) bin=$(cd "$2" && pwd) domain=$3
team=profiles-test-$domain
expected=$(realpath "$src/deploy/dds/profiles.xml")
work=$(mktemp -d)
stop_on_exit "$work"
unset FASTRTPS_DEFAULT_PROFILES_FILE

cat > "$work/ant.yaml" <<YAML
name: ant
team: $team
domain: $domain
driver: {kind: sim, scenario: $src/deploy/scenarios/office.yaml, time_scale: 5}
dds: {participant_profile: $LOCAL_PROFILE}
YAML
"$bin/lost-agent" --config "$work/ant.yaml" 2> "$work/agent.log" &
pids+=($!)
"$bin/lost-monitor" --domain "$domain" --team "$team" --participant-profile "$LOCAL_PROFILE" --out "$work/monitor" \
                    --duration 60s 2> "$work/monitor.log" &
pids+=($!)
wait_for 30 "[ -f '$work/monitor/status.csv' ] && grep -q '^ant,' '$work/monitor/status.csv'" || true
"$bin/lost-ctl" --domain "$domain" --team "$team" --participant-profile "$LOCAL_PROFILE" --wait 15s status \
                > "$work/ctl.txt" 2> "$work/ctl.log" || true

for who in agent monitor ctl; do
  check "$who names the profiles it found: $expected (the source tree)" \
        "grep -qF 'DDS profiles: $expected (the source tree)' '$work/$who.log'"
done
check "the monitor logged the agent's status" "grep -q '^ant,' '$work/monitor/status.csv'"
check "lost-ctl printed the agent's status" "grep -q '^ant ' '$work/ctl.txt'"
[ "$fails" -eq 0 ] || cat "$work/ctl.txt"
echo "profiles_lookup: $fails failed"
[ "$fails" -eq 0 ]
