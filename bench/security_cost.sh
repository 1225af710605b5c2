#!/usr/bin/env bash
# The cost of DDS Security, secure against plain, measured in one run:
#  1. bench/scale.py --security both: N agents (4) and a monitor, plain and
#     secure at once on two domains, time scale 1, for SECONDS (60): CPU and
#     memory per agent and of the monitor, the share of crumbs that reach the
#     monitor, and the time until the monitor heard every agent;
#  2. wire_peer (test/system/), one trail process to another at 10 Hz for COUNT
#     (300) trails, plain then secure: latency from write to take.
# Run from the source tree after `make build`.
#   bench/security_cost.sh [N] [SECONDS] [COUNT] [DOMAIN]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-4} seconds=${2:-60} count=${3:-300} domain=${4:-44}
peer=$here/build/bin/wire_peer   # a test tool (test/system/wire_peer.cpp), built with the tests
[ -x "$peer" ] || { echo "security_cost: no $peer (make build)" >&2; exit 2; }
work=$(mktemp -d)
trap 'pkill -f "$work/" 2> /dev/null || true; rm -rf "$work"' EXIT

echo "security_cost: $n agents, plain and secure side by side, ${seconds} s ..." >&2
python3 "$here/bench/scale.py" --sizes "$n" --seconds "$seconds" --discovery simple --security both --domain "$domain"

"$here/deploy/lost-keys" init "$work/keys" --team probe --domains $((domain + 2)) > /dev/null
for robot in tanis bug; do "$here/deploy/lost-keys" add "$work/keys" $robot --role robot > /dev/null; done
echo >&2 "security_cost: latency of $count trails, plain then secure ..."
echo
echo "| security | trails | latency ms p50 | p95 | max |"
echo "|---|---:|---:|---:|---:|"
for kind in plain secure; do
  args=(--domain $((domain + 2)) --team probe --profiles "$here/deploy/dds/profiles.xml" --seconds $((count / 10 + 30)))
  [ $kind = secure ] && args+=(--keystore "$work/keys")
  "$peer" --as tanis "${args[@]}" > /dev/null 2>&1 &
  tanis=$!
  "$peer" --as bug --count "$count" "${args[@]}" > "$work/$kind.txt" 2>&1 || true
  kill $tanis 2> /dev/null || true
  wait $tanis 2> /dev/null || true
  took=$(sed -n 's/^wire_peer: bug took \([0-9]*\).*/\1/p' "$work/$kind.txt")
  read -r p50 p95 max < <(sed -n 's/^latency_ms p50 \([0-9.]*\) p95 \([0-9.]*\) max \([0-9.]*\)/\1 \2 \3/p' "$work/$kind.txt")
  echo "| $kind | $took | ${p50:--} | ${p95:--} | ${max:--} |"
done
