# Hosts as network namespaces for the multi-host system tests (sourced).
#
#   netns_hosts PREFIX N     makes PREFIX-sw with a bridge, and hosts PREFIX-h1..hN,
#                            each with eth0 = 10.77.0.i/24 on a veth pair to the bridge
#   on HOST CMD...           runs CMD in host HOST (1..N)
#   host_ip HOST             10.77.0.HOST
#   netns_cleanup            removes every namespace made (their veths go with them)
#
# The hosts use the UDP transport only (profile lost_participant): shared
# memory would cross namespaces on one machine. Exits 77 (ctest: skipped)
# with a message when this machine cannot make namespaces.
NETNS_MADE=()

netns_can() {
  local probe="lost-probe-$$"
  if ! ip netns add "$probe" 2>/dev/null; then
    echo "SKIP: this machine cannot create network namespaces (needs root with CAP_NET_ADMIN)"
    exit 77
  fi
  ip netns del "$probe"
}

netns_cleanup() {
  for ns in "${NETNS_MADE[@]}"; do ip netns pids "$ns" 2>/dev/null | xargs -r kill -KILL 2>/dev/null || true; done
  for ns in "${NETNS_MADE[@]}"; do ip netns del "$ns" 2>/dev/null || true; done
  NETNS_MADE=()
}

netns_hosts() {
  local prefix=$1 n=$2 i
  NETNS_PREFIX=$prefix
  ip netns add "$prefix-sw"
  NETNS_MADE+=("$prefix-sw")
  ip -n "$prefix-sw" link add br0 type bridge
  ip -n "$prefix-sw" link set br0 type bridge mcast_snooping 0
  ip -n "$prefix-sw" link set br0 up
  for i in $(seq 1 "$n"); do
    local ns="$prefix-h$i"
    ip netns add "$ns"
    NETNS_MADE+=("$ns")
    ip -n "$prefix-sw" link add "p$i" type veth peer name eth0 netns "$ns"
    ip -n "$prefix-sw" link set "p$i" master br0 up
    ip -n "$ns" addr add "10.77.0.$i/24" dev eth0
    ip -n "$ns" link set eth0 up
    ip -n "$ns" link set lo up
    ip -n "$ns" route add 224.0.0.0/4 dev eth0   # DDS discovery multicast goes out of eth0
  done
}

host_ip() { echo "10.77.0.$1"; }
on() { local h=$1; shift; ip netns exec "$NETNS_PREFIX-h$h" "$@"; }

# nftables on one host: a table `lost` whose chains see the host's DDS traffic.
nft_table() {
  on "$1" nft -f - <<NFT
table inet lost {
  chain in { type filter hook input priority 0; }
  chain out { type filter hook output priority 0; }
}
NFT
}

# netns_agents AGENT WORK TEAM DOMAIN DEPLOY [DDS_EXTRA]: tanis, bug and fly on
# hosts 1 to 3 at time scale 20, UDP only; DDS_EXTRA adds keys to the dds map.
netns_agents() {
  local agent=$1 work=$2 team=$3 domain=$4 deploy=$5 extra=${6:-} robots=(tanis bug fly) epoch i r
  epoch=$(date +%s)
  for i in 1 2 3; do
    r=${robots[$((i - 1))]}
    cat > "$work/$r.yaml" <<YAML
name: $r
team: $team
domain: $domain
driver: {kind: sim, scenario: $deploy/scenarios/office.yaml, time_scale: 20, epoch: $epoch}
dds: {profiles: $deploy/dds/profiles.xml, participant_profile: lost_participant$extra}
log: {level: warn}
YAML
    on "$i" "$agent" --config "$work/$r.yaml" 2> "$work/$r.log" &
  done
  NETNS_EPOCH=$epoch
}
