#!/usr/bin/env bash
# lost-agent tells systemd it is ready once its participant is up, and pets
# the watchdog from its control loop: a datagram socket stands in for
# systemd's NOTIFY_SOCKET and records what arrives.
# Usage: agent_notify.sh LOST_AGENT DEPLOY_DIR DOMAIN
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
agent=$1 deploy=$(cd "$2" && pwd) domain=$3
work=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done; rm -rf "$work"' EXIT
python3 - "$work/notify.sock" "$work/notes" <<'PY' &
import socket, sys, time
s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
s.bind(sys.argv[1])
s.settimeout(1.0)
end = time.time() + 60
with open(sys.argv[2], "w") as out:
    while time.time() < end:
        try:
            out.write(s.recv(4096).decode() + "\n")
            out.flush()
        except socket.timeout:
            pass
PY
pids+=($!)
disown
for _ in $(seq 1 50); do [ -S "$work/notify.sock" ] && break; sleep 0.1; done
printf 'name: ant\nteam: notify-%s\ndomain: %s\ndriver: {kind: sim, scenario: %s/scenarios/office.yaml, time_scale: 5}\ndds: {profiles: %s/dds/profiles.xml, participant_profile: %s}\n' \
  "$domain" "$domain" "$deploy" "$deploy" "$LOCAL_PROFILE" > "$work/ant.yaml"
NOTIFY_SOCKET="$work/notify.sock" JOURNAL_STREAM=1:1 "$agent" --config "$work/ant.yaml" 2> "$work/agent.log" &
apid=$!
pids+=($apid)
# Wait (at most 20 s) for three watchdog pets: the loop is alive, not just started.
for _ in $(seq 1 200); do [ "$(grep -c '^WATCHDOG=1' "$work/notes" 2>/dev/null || true)" -ge 3 ] && break; sleep 0.1; done
check "READY=1 sent" "grep -q '^READY=1' '$work/notes'"
check "WATCHDOG=1 sent from the loop" "[ \$(grep -c '^WATCHDOG=1' '$work/notes') -ge 3 ]"
check "READY=1 before the first WATCHDOG=1" "[ \$(grep -n -m1 READY '$work/notes' | cut -d: -f1) -lt \$(grep -n -m1 WATCHDOG '$work/notes' | cut -d: -f1) ]"
kill -TERM "$apid"
rc=0
wait "$apid" || rc=$?
check "SIGTERM: exit 0 (got $rc)" "[ $rc -eq 0 ]"
check "under journald, lines carry a syslog priority" "grep -q '^<6>\[lost-agent/ant\] \[info\]' '$work/agent.log'"
echo "agent_notify: $fails failed"
[ "$fails" -eq 0 ]
