#!/usr/bin/env bash
# Sending a task Event from the web console: lost-monitor --http with
# --http-token gives a robot its goal's Event (POST /api/event), and an agent
# whose dds.operators names lost-monitor takes it: its Place moves and its
# trip ends. Without the token, or for an Event that is not the goal, the
# console refuses, and nothing reaches the agent.
# Usage: web_events.sh SOURCE_DIR BIN_DIR DOMAIN
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
src=$(cd "$1" && pwd) bin=$(cd "$2" && pwd) domain=$3
team=web-events-$domain
token=0123456789abcdef-$domain
work=$(mktemp -d)
stop_on_exit "$work"
cat > "$work/ant.yaml" <<YAML
name: ant
team: $team
domain: $domain
driver: {kind: sim, scenario: $src/deploy/scenarios/office.yaml, time_scale: 5}
dds: {participant_profile: $LOCAL_PROFILE, operators: [lost-ctl, lost-monitor]}
YAML
"$bin/lost-agent" --config "$work/ant.yaml" 2> "$work/agent.log" &
pids+=($!)
"$bin/lost-monitor" --domain "$domain" --team "$team" --participant-profile "$LOCAL_PROFILE" --out "$work/mon" \
                    --http 127.0.0.1:0 --http-token "$token" 2> "$work/monitor.log" &
pids+=($!)
url=""
wait_for 20 "url=\$(sed -n 's/.*web console at \(http:[^ ]*\)$/\1/p' '$work/monitor.log'); [ -n \"\$url\" ]" || true
goal() { curl -s "${url}api/robots/ant" | python3 -c "import json, sys; print(json.load(sys.stdin)['goal'])" 2>/dev/null; }
wait_for 20 "[ -n \"\$(goal)\" ]" || true
target=$(goal)
post() {   # post TOKEN EVENT: the HTTP status
  curl -s -o "$work/answer.json" -w '%{http_code}' -X POST -H "Authorization: Bearer $1" -H 'Content-Type: application/json' \
       -d "{\"robot\": \"ant\", \"event\": \"$2\"}" "${url}api/event"
}
check "ant's status reached the console (goal '$target')" "[ -n '$target' ]"
check "a wrong token is refused (401)" "[ \"\$(post wrong-token '$target')\" = 401 ]"
check "an Event that is not ant's goal is refused (409)" "[ \"\$(post '$token' not-the-goal)\" = 409 ]"
check "ant's goal Event with the token is sent (200)" "[ \"\$(post '$token' '$target')\" = 200 ]"
check "ant took it from the monitor: its status names the outside Event" \
      "wait_for 15 \"curl -s '${url}api/robots/ant' | grep -q 'by an outside Event'\""
check "ant rejected no Event as not_an_operator (its status's counts)" \
      "curl -s '${url}api/robots/ant' > '$work/ant.json' && ! grep -q not_an_operator '$work/ant.json'"
echo "web_events: $fails failed"
[ "$fails" -eq 0 ]
