#!/usr/bin/env bash
# Multi-host system test: three agent hosts and a monitor host, each its own
# network namespace on one bridge, UDP transport only, time scale 20.
#   1. The team makes trips, logged by the monitor on its own host.
#   2. 30% random loss on host 1's link (nftables numgen, both directions):
#      the team still makes trips, and the rule did drop datagrams.
#   3. Host 2 partitioned for 60 s, then healed: its agent rejoins (its
#      statuses reach the monitor again) and makes trips again.
# Cleanup removes every namespace and link, whatever happens.
# Usage: netns_team.sh LOST_AGENT LOST_MONITOR DEPLOY_DIR DOMAIN
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
agent=$1 monitor=$2 deploy=$(cd "$3" && pwd) domain=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/netns_lib.sh"
netns_can
work=$(mktemp -d)
cleanup() {
  show_logs "$work"
  netns_cleanup
  rm -rf "$work"
}
trap cleanup EXIT

team=netns-$domain
ports="$((7400 + 250 * domain))-$((7400 + 250 * domain + 249))"
netns_hosts "lost-$domain-$$" 4
netns_agents "$agent" "$work" "$team" "$domain" "$deploy"
epoch=$NETNS_EPOCH
on 4 "$monitor" --domain "$domain" --team "$team" --profiles "$deploy/dds/profiles.xml" \
  --participant-profile lost_participant --out "$work/out" --no-console 2> "$work/monitor.log" &

trips() { logged_trips "$work/out/trips.csv"; }
trips_of() { grep -c "^$1," "$work/out/trips.csv" || true; }
last_status_recv() { grep "^$1," "$work/out/status.csv" | tail -1 | cut -d, -f2; }

check "the team on three hosts makes trips seen on the monitor host (3 within 420 s)" \
      "wait_for ${FIRST_WAIT:-420} '[ \$(trips) -ge 3 ]'"
[ "$fails" -eq 0 ] || exit 1

nft_table 1
on 1 nft add rule inet lost in udp dport "$ports" numgen random mod 100 \< 30 counter drop
on 1 nft add rule inet lost out udp dport "$ports" numgen random mod 100 \< 30 counter drop
before=$(trips)
check "with 30% loss on host 1's link the team makes 3 more trips (420 s)" \
      "wait_for 420 '[ \$(trips) -ge \$((before + 3)) ]'"
dropped=$(on 1 nft list table inet lost | sed -n 's/.*counter packets \([0-9]*\).*/\1/p' | awk '{s += $1} END {print s + 0}')
echo "host 1 dropped $dropped datagrams"
check "the loss rule dropped datagrams" "[ ${dropped:-0} -gt 0 ]"
on 1 nft delete table inet lost

nft_table 2
on 2 nft add rule inet lost in udp dport "$ports" drop
on 2 nft add rule inet lost out udp dport "$ports" drop
cut_at=$(date +%s.%N)
sleep 60
on 2 nft delete table inet lost
healed=$(date +%s)
healed_robot_s=$((20 * (healed - epoch)))
bug_trips_after() { awk -F, -v t="$healed_robot_s" '$1 == "bug" && $6 > t {n++} END {print n + 0}' "$work/out/trips.csv"; }
check "after the partition healed, bug's statuses reach the monitor again (30 s)" \
      "wait_for 30 'awk \"BEGIN{exit !(\$(last_status_recv bug) > $healed)}\"'"
check "during the partition the monitor heard nothing from bug" \
      "! awk -F, -v a=$cut_at -v b=$((healed - 1)) '\$1==\"bug\" && \$2 > a + 2 && \$2 < b {found=1} END{exit !found}' '$work/out/status.csv'"
check "bug makes a trip that ends after the partition healed (420 s)" "wait_for 420 '[ \$(bug_trips_after) -ge 1 ]'"
echo "trips: $(trips) ($(tail -n +2 "$work/out/trips.csv" | cut -d, -f1 | sort | uniq -c | tr '\n' ' '))"
echo "netns_team: $fails failed"
[ "$fails" -eq 0 ]
