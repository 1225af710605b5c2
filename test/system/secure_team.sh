#!/usr/bin/env bash
# System test of DDS Security with real processes: `lost-team --secure` makes a
# throwaway keystore (deploy/lost-keys) and runs four agents and the monitor
# secure on domain 87. The team makes trips; lost-ctl --run takes its operator
# enclave and hears every agent; a lost-ctl and a lost-monitor without keys,
# on the same domain, team and profile, hear nothing, and lost_attack's flood
# reaches no member; one given the monitor's
# enclave as systemd credentials (--enclave-dir) hears it; a tampered enclave
# stops lost-monitor and lost-agent with exit 2 and one line naming the file.
# Usage: secure_team.sh SOURCE_DIR BIN_DIR
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
src=$(cd "$1" && pwd) bin=$(cd "$2" && pwd)
domain=87
work=$(mktemp -d)
cleanup() {
  pkill -KILL -f "$work/" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
profiles="$src/deploy/dds/profiles.xml"

timeout 150 "$src/deploy/lost-team" --scenario "$src/deploy/scenarios/office.yaml" --robots 4 --time-scale 20 \
  --duration 30min --domain $domain --secure --bin-dir "$bin" --out "$work/run" --no-console \
  > "$work/out.txt" 2> "$work/err.txt" &
team=$!
check "lost-team --secure made an enclave per robot, the monitor and an operator" \
      "wait_for 30 '[ \$(ls -d $work/run/keys/enclaves/*/ 2>/dev/null | wc -l) -eq 6 ]'"
check "the keystore's private keys are their owner's alone" \
      "[ \$(stat -c %a '$work/run/keys/enclaves/ant/key.pem') = 600 ] && [ \$(stat -c %a '$work/run/keys/private/identity_ca.key.pem') = 600 ]"
check "run.yaml names the keystore" "wait_for 10 \"grep -q 'keystore: $work/run/keys' '$work/run/run.yaml'\""

# Late joiners (office: ant at 90 s of robot time) and each one's handshake take a while: ask again until all four answer.
ctl_hears_four() {
  "$bin/lost-ctl" --run "$work/run" --wait 20s status > "$work/status.txt" 2> "$work/status.err" || true
  [ "$(grep -cE '^(tanis|bug|fly|ant) ' "$work/status.txt")" -eq 4 ]
}
check "lost-ctl --run (the operator enclave) hears the four agents (within 5 tries)" "wait_for 5 ctl_hears_four"
cat "$work/status.txt"
rc=0
"$bin/lost-ctl" --domain $domain --team lost --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" --wait 5s status \
  > "$work/intruder.txt" 2>&1 || rc=$?
check "a lost-ctl without keys hears no agent (exit 1)" "[ $rc -eq 1 ] && grep -q 'no agent matched' '$work/intruder.txt'"
timeout 10 "$bin/lost-monitor" --domain $domain --team lost --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" \
  --out "$work/eve" --duration 6s --no-console 2> "$work/eve.log" || true
check "a lost-monitor without keys logs no crumb, status or trip" \
      "[ \$(wc -l < '$work/eve/crumbs.csv') -eq 1 ] && [ \$(wc -l < '$work/eve/status.csv') -eq 1 ] && [ \$(wc -l < '$work/eve/trips.csv') -eq 1 ]"

# A participant without keys publishing everything an attacker would (trails,
# trips, statuses and Events, forged and invented) reaches no member: checked
# at the end, in the counters of the monitor and the agents.
rc=0
"$bin/lost_attack" --domain $domain --team lost --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" \
  --robots tanis,bug,fly,ant --rate 1000 --seconds 8 > "$work/attack.txt" 2>&1 || rc=$?
check "lost_attack without keys ran on the team's domain ($(tail -1 "$work/attack.txt"))" "[ $rc -eq 0 ]"

# The enclave as systemd's LoadCredential= hands it over: its files, read-only, in one folder (--enclave-dir).
mkdir "$work/creds"
for f in identity_ca.cert.pem cert.pem key.pem permissions_ca.cert.pem governance.p7s permissions.p7s identity_crl.pem; do
  install -m 0400 "$work/run/keys/enclaves/monitor/$f" "$work/creds/$f"
done
timeout 20 "$bin/lost-monitor" --domain $domain --team lost --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" \
  --enclave-dir "$work/creds" --out "$work/cred-mon" --duration 8s --no-console 2> "$work/cred-mon.log" || true
check "a lost-monitor with --enclave-dir (the enclave as credentials) hears the team's statuses" \
      "[ \$(wc -l < '$work/cred-mon/status.csv') -gt 1 ]"

cp -r "$work/run/keys" "$work/spoilt"
sed -i 's|<topic>lost/event</topic>|<topic>lost/trail</topic>|' "$work/spoilt/enclaves/monitor/permissions.p7s"
rc=0
"$bin/lost-monitor" --domain $domain --profiles "$profiles" --participant-profile "$LOCAL_PROFILE" --keystore "$work/spoilt" \
  --out "$work/spoilt-out" --duration 3s --no-console 2> "$work/spoilt.err" || rc=$?
check "a tampered grant stops lost-monitor with exit 2, one line naming the file" \
      "[ $rc -eq 2 ] && [ \$(wc -l < '$work/spoilt.err') -eq 1 ] && grep -q 'enclaves/monitor/permissions.p7s: its signature' '$work/spoilt.err' && [ ! -e '$work/spoilt-out' ]"

sed -i 's|<topic>lost/event</topic>|<topic>lost/trip</topic>|' "$work/spoilt/enclaves/tanis/permissions.p7s"
sed "s|$work/run/keys|$work/spoilt|" "$work/run/agents/tanis.yaml" > "$work/spoilt-tanis.yaml"
rc=0
timeout 10 "$bin/lost-agent" --config "$work/spoilt-tanis.yaml" 2> "$work/spoilt-agent.err" || rc=$?
check "a tampered grant stops lost-agent with exit 2, one line naming the file" \
      "[ $rc -eq 2 ] && [ \$(wc -l < '$work/spoilt-agent.err') -eq 1 ] && grep -q 'enclaves/tanis/permissions.p7s: its signature' '$work/spoilt-agent.err'"

rc=0; wait $team || rc=$?
cat "$work/out.txt"
logged=$(($(wc -l < "$work/run/monitor/trips.csv") - 1))
# Every trip an agent's last status counts is in trips.csv, each robot's indices without a gap.
gaps=$(python3 - "$work/run/monitor" <<'PY'
import csv, sys
trips, counted = {}, {}
for row in csv.DictReader(open(sys.argv[1] + "/trips.csv")):
    trips.setdefault(row["robot"], set()).add(int(row["index"]))
for row in csv.DictReader(open(sys.argv[1] + "/status.csv")):
    counted[row["robot"]] = int(row["trips"])
print(sum(1 for r, n in counted.items() if not set(range(n)) <= trips.get(r, set()))
      + sum(1 for r, got in trips.items() if got != set(range(len(got)))))
PY
)
check "the secure team ran to its end (exit $rc) and the monitor logged all its trips ($logged, at least 1; robots with a gap: $gaps)" \
      "[ $rc -eq 0 ] && [ $logged -ge 1 ] && [ '$gaps' = 0 ]"
strangers=$(tail -n +2 "$work/run/monitor/trips.csv" | cut -d, -f1 | sort -u | grep -vxE 'tanis|bug|fly|ant' || true)
check "the trip log holds the team's robots only (others: ${strangers:-none})" "[ -z '$strangers' ]"
stop_line=$(grep 'monitor stopped' "$work/run/logs/monitor.log" || true)
check "the monitor rejected nothing as forged or outside the team: the attacker's samples never reached it" \
      "[ -n '$stop_line' ] && ! echo '$stop_line' | grep -qE 'forged_sender|not_in_team|undecodable'"
check "no agent counted a forged trail, a stranger's Event or a throttled sender" \
      "! grep -qE 'samples as (forged_sender|not_an_operator|throttled|undecodable)' '$work/run/logs/'{tanis,bug,fly,ant}.log"
[ "$fails" -eq 0 ] || { tail -n 5 "$work/err.txt" "$work/run/logs/"*.log; }
echo "secure_team: $fails failed"
[ "$fails" -eq 0 ]
