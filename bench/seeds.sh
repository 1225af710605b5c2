#!/usr/bin/env bash
# Runs lost-sim over several seeds, two at a time, and prints trips and
# efficiency for each and their mean: one run of a team is one draw of a
# chaotic system, so compare settings over seeds.
#   bench/seeds.sh [--seeds N] [lost-sim options...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sim=${LOST_SIM:-$here/build/bin/lost-sim}
seeds=4
if [ "${1:-}" = "--seeds" ]; then seeds=$2; shift 2; fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
seq 1 "$seeds" | xargs -P 2 -I{} sh -c "'$sim' --seed {} --out '$out/{}' --no-progress --threads 1 --no-html $* > /dev/null"
printf "%-6s %8s %10s %12s\n" seed trips mean_s efficiency
for s in $(seq 1 "$seeds"); do
  j="$out/$s/summary.json"
  python3 - "$j" "$s" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print("%-6s %8d %10s %12s" % (sys.argv[2], d["total_trips"], d["mean_trip_s"], d["efficiency"]))
PY
done | tee "$out/rows"
awk '{t+=$2; n++} END {printf "mean   %8.1f\n", t/n}' "$out/rows"
