#!/usr/bin/env bash
# CPU and memory of lost-agent processes: N agents on office.yaml at a time
# scale, for SECONDS of wall time, on a domain of their own. Prints each
# agent's share of one core (user + system) and its resident memory, and
# the trips the team made (from the agents' logs).
#   bench/agent_cost.sh [N] [TIME_SCALE] [SECONDS] [DOMAIN]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
agent=${LOST_AGENT:-$here/build/bin/lost-agent}
n=${1:-4} scale=${2:-1} seconds=${3:-30} domain=${4:-80}
work=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done; sleep 1; [ -n "${KEEP:-}" ] && echo "logs kept in $work" || rm -rf "$work"' EXIT
epoch=$(date +%s)
names=(tanis bug fly ant)
for i in $(seq 0 $((n - 1))); do
  name=${names[$((i % 4))]}$([ "$i" -ge 4 ] && echo "$i" || true)
  printf 'name: %s\nteam: cost-%s\ndomain: %s\ndriver: {kind: sim, scenario: %s, robot: %s, time_scale: %s, epoch: %s}\ndds: {profiles: %s, participant_profile: lost_participant_local}\nlog: {level: info}\n' \
    "$name" "$domain" "$domain" "$here/deploy/scenarios/office.yaml" "${names[$((i % 4))]}" "$scale" "$epoch" \
    "$here/deploy/dds/profiles.xml" > "$work/$name.yaml"
  "$agent" --config "$work/$name.yaml" 2> "$work/$name.log" &
  pids+=($!)
done
sleep "$seconds"
hz=$(getconf CLK_TCK)
printf "%-8s %10s %10s\n" agent cpu_% rss_mb
total=0
for p in "${pids[@]}"; do
  read -r -a stat < "/proc/$p/stat"
  ticks=$((stat[13] + stat[14]))
  rss=$(awk '/VmRSS/ {print $2}' "/proc/$p/status")
  name=$(tr '\0' ' ' < "/proc/$p/cmdline" | sed 's/.*\/\([a-z0-9]*\)\.yaml.*/\1/')
  printf "%-8s %10.2f %10.1f\n" "$name" "$(echo "$ticks $hz $seconds" | awk '{print 100 * $1 / $2 / $3}')" "$(echo "$rss" | awk '{print $1 / 1024}')"
done
echo "trips: $(cat "$work"/*.log | grep -c 'trip [0-9]*:' || true) in $seconds s wall at time scale $scale"
