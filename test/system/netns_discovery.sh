#!/usr/bin/env bash
# Discovery server without multicast: three agent hosts and a host with the
# monitor and a Fast DDS discovery server (`fastdds discovery`), network
# namespaces on one bridge, UDP only, and every host drops all multicast
# (nftables). The agents and the monitor are clients of two servers, ids 0
# and 1 (dds.discovery_server "S0;S1"), of which only server 1 runs: a client
# discovers through either. lost-ctl without a server finds no agent
# (multicast discovery is really gone); through server 1 alone (";S1") it
# finds all three, and the team makes trips that the monitor logs.
# Cleanup removes every namespace and link, whatever happens.
# Usage: netns_discovery.sh LOST_AGENT LOST_MONITOR LOST_CTL DEPLOY_DIR DOMAIN
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
agent=$1 monitor=$2 ctl=$3 deploy=$(cd "$4" && pwd) domain=$5
here=$(cd "$(dirname "$0")" && pwd)
source "$here/netns_lib.sh"
netns_can
command -v fastdds > /dev/null || { echo "FAIL - fastdds (fastdds-tools) is not installed"; exit 1; }
work=$(mktemp -d)
cleanup() {
  show_logs "$work"
  netns_cleanup
  rm -rf "$work"
}
trap cleanup EXIT

team=ds-$domain
profiles=$deploy/dds/profiles.xml
netns_hosts "lost-$domain-$$" 4
for h in 1 2 3 4; do
  nft_table "$h"
  on "$h" nft add rule inet lost out ip daddr 224.0.0.0/4 counter drop
  on "$h" nft add rule inet lost in ip daddr 224.0.0.0/4 counter drop
done
servers="$(host_ip 4):11811;$(host_ip 4):11812"   # server 0 never starts
server1=";$(host_ip 4):11812"
on 4 fastdds discovery -i 1 -l "$(host_ip 4)" -p 11812 > "$work/server.log" 2>&1 &
wait_for 10 "grep -q 'Server is running' '$work/server.log'" || { echo "FAIL - the discovery server did not start"; exit 1; }

netns_agents "$agent" "$work" "$team" "$domain" "$deploy" ", discovery_server: \"$servers\""
on 4 "$monitor" --domain "$domain" --team "$team" --profiles "$profiles" --participant-profile lost_participant \
  --discovery-server "$servers" --out "$work/out" --no-console 2> "$work/monitor.log" &

ctl() { on 4 "$ctl" --domain "$domain" --team "$team" --profiles "$profiles" --participant-profile lost_participant "$@"; }
rc=0; ctl --wait 10s status > "$work/simple.txt" 2>&1 || rc=$?
check "without the server (multicast dropped) lost-ctl finds no agent (exit $rc)" "[ $rc -eq 1 ]"
check "through server 1 alone lost-ctl finds all three agents (within 60 s)" \
      "wait_for 60 'ctl --discovery-server \"$server1\" --wait 3s status > \"$work/ds.txt\" 2>&1 && [ \$(grep -cE \"^(tanis|bug|fly) \" \"$work/ds.txt\") -eq 3 ]'"
trips() { logged_trips "$work/out/trips.csv"; }
check "the team makes trips through the server, logged by the monitor (3 within 420 s)" \
      "wait_for ${FIRST_WAIT:-420} '[ \$(trips) -ge 3 ]'"
dropped=$(on 1 nft list table inet lost | sed -n 's/.*counter packets \([0-9]*\).*/\1/p' | awk '{s += $1} END {print s + 0}')
echo "host 1 dropped $dropped multicast datagrams"
check "the hosts did try multicast and it was dropped" "[ $dropped -gt 0 ]"
echo "trips: $(trips)"
echo "netns_discovery: $fails failed"
[ "$fails" -eq 0 ]
