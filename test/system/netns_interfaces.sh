#!/usr/bin/env bash
# dds.interfaces on a robot with two networks, and the off-host guard itself,
# on network namespaces that this test makes:
#
#   h2 (10.77.0.2) --- bridge --- h1 eth0 (10.77.0.1)
#                                 h1 eth1 (10.78.0.1) --- veth --- h3 (10.78.0.3)
#
# On h1, agent "wifi" has `dds.interfaces: [eth1]` (a name) and agent "wired"
# `dds.interfaces: [10.77.0.1]` (an address). lost-ctl on h2 sees wired and
# never wifi; lost-ctl on h3 sees wifi and never wired: each agent is
# discovered only through its own interface.
# Then test/system/offhost_guard.sh, run inside h2: an agent on
# lost_participant (every interface) is caught sending RTPS out of eth0, and
# one on lost_participant_local is not, while lo carries its traffic.
# Cleanup removes every namespace and link, whatever happens.
# Usage: netns_interfaces.sh LOST_AGENT LOST_CTL DEPLOY_DIR DOMAIN
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
agent=$1 ctl=$2 deploy=$(cd "$3" && pwd) domain=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/netns_lib.sh"
netns_can
work=$(mktemp -d)
pids=()
cleanup() {
  show_logs "$work"
  stop_pids "${pids[@]}"
  netns_cleanup
  rm -rf "$work"
}
trap cleanup EXIT

team=if-$domain
profiles=$deploy/dds/profiles.xml
netns_hosts "lost-$domain-$$" 2
# h3 reaches h1 only, through h1's second interface.
h3="$NETNS_PREFIX-h3"
ip netns add "$h3"
NETNS_MADE+=("$h3")
ip -n "$NETNS_PREFIX-h1" link add eth1 type veth peer name eth0 netns "$h3"
ip -n "$NETNS_PREFIX-h1" addr add 10.78.0.1/24 dev eth1
ip -n "$NETNS_PREFIX-h1" link set eth1 up
ip -n "$h3" addr add 10.78.0.3/24 dev eth0
ip -n "$h3" link set eth0 up
ip -n "$h3" link set lo up
ip -n "$h3" route add 224.0.0.0/4 dev eth0

# agent_yaml NAME PROFILE [INTERFACES]
agent_yaml() {
  cat > "$work/$1.yaml" <<YAML
name: $1
team: $team
domain: $domain
driver: {kind: sim, scenario: $deploy/scenarios/office.yaml, robot: tanis, time_scale: 5}
dds: {profiles: $profiles, participant_profile: $2${3:+, interfaces: $3}}
log: {level: warn}
YAML
}
agent_yaml wifi lost_participant "[eth1]"
agent_yaml wired lost_participant "[10.77.0.1]"
# ip netns exec runs the agent itself, so that $! is the agent's pid (on, a function, would be a subshell's).
ip netns exec "$NETNS_PREFIX-h1" "$agent" --config "$work/wifi.yaml" 2> "$work/wifi.log" &
pids+=($!)
ip netns exec "$NETNS_PREFIX-h1" "$agent" --config "$work/wired.yaml" 2> "$work/wired.log" &
pids+=($!)

# seen_from NETNS: the agents lost-ctl in NETNS lists (one status round of 4 s).
seen_from() {
  ip netns exec "$1" "$ctl" --domain "$domain" --team "$team" --profiles "$profiles" --participant-profile lost_participant \
    --wait 4s status 2> /dev/null | awk '{print $1}' | grep -E '^(wifi|wired)$' | sort | tr '\n' ' ' || true
}
check "h2 (10.77 only) sees wired, the agent on 10.77.0.1 (within 10 tries)" \
      "wait_for 10 '[[ \"\$(seen_from $NETNS_PREFIX-h2)\" == *wired* ]]'"
check "h3 (10.78 only) sees wifi, the agent on eth1 (within 10 tries)" \
      "wait_for 10 '[[ \"\$(seen_from $h3)\" == *wifi* ]]'"
# Both agents have long been discovered where they can be: look twice more.
for _ in 1 2; do
  from2=$(seen_from "$NETNS_PREFIX-h2")
  from3=$(seen_from "$h3")
  check "h2 never sees wifi (saw: $from2)" "[[ '$from2' != *wifi* ]]"
  check "h3 never sees wired (saw: $from3)" "[[ '$from3' != *wired* ]]"
done
stop_pids "${pids[@]}"
pids=()

# The guard, inside h2: a leak is caught, the local profile is not one.
# guarded PROFILE: runs an agent on PROFILE in h2 for 8 s under the guard; echoes the guard's exit code.
guarded() {
  local g="$work/guard-$1" rc=0
  agent_yaml "leak-$1" "$1"
  on 2 bash "$here/offhost_guard.sh" start "$g" > "$work/guard-$1.txt"
  ip netns exec "$NETNS_PREFIX-h2" "$agent" --config "$work/leak-$1.yaml" > /dev/null 2> "$work/leak-$1.log" &
  local apid=$!
  sleep 8
  stop_pids "$apid"
  on 2 bash "$here/offhost_guard.sh" stop "$g" >> "$work/guard-$1.txt" || rc=$?
  cat "$work/guard-$1.txt" >&2
  echo "$rc"
}
rc=$(guarded lost_participant)
check "the guard fails on an agent whose profile uses every interface (exit $rc)" \
      "[ $rc -eq 1 ] && grep -q 'FAIL: eth0 carried' '$work/guard-lost_participant.txt'"
rc=$(guarded lost_participant_local)
check "the guard passes an agent on lost_participant_local (exit $rc)" "[ $rc -eq 0 ]"
check "and saw that agent's traffic on lo" "[ \$(cat '$work/guard-lost_participant_local/lo.count') -gt 0 ]"

echo "netns_interfaces: $fails failed"
[ "$fails" -eq 0 ]
