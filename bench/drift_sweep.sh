#!/usr/bin/env bash
# The drift experiment: trips in hour 1 and hour 3 for heading-drift
# magnitudes 0, 1, 2, 5 and 10 deg/min, LOST (optimistic) against the
# earlier system's copy-as-is (none), 4 robots on office.yaml, 3 h, summed
# over SEEDS seeds (default 2).
#   bench/drift_sweep.sh [SEEDS]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sim=${LOST_SIM:-$here/build/bin/lost-sim}
seeds=${1:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
jobs=()
for drift in 0 1 2 5 10; do
  for policy in optimistic none; do
    for seed in $(seq 1 "$seeds"); do jobs+=("$drift $policy $seed"); done
  done
done
printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 sh -c \
  "'$sim' --scenario '$here/deploy/scenarios/office.yaml' --duration 3h --drift \$0 --policy \$1 --seed \$2 \
     --out '$out/'\$0-\$1-\$2 --no-progress --threads 1 --no-html > /dev/null"
printf "%-10s %-11s %8s %8s %8s %11s\n" drift policy hour1 hour3 total efficiency
for drift in 0 1 2 5 10; do
  for policy in optimistic none; do
    python3 - "$out" "$drift" "$policy" "$seeds" <<'PY'
import json, sys
out, drift, policy, seeds = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
h1 = h3 = total = 0
eff = []
for s in range(1, seeds + 1):
    d = json.load(open("%s/%s-%s-%d/summary.json" % (out, drift, policy, s)))
    h1 += d["trips_per_hour"][0]; h3 += d["trips_per_hour"][2]; total += d["total_trips"]
    if d["efficiency"] is not None: eff.append(d["efficiency"])
print("%-10s %-11s %8.1f %8.1f %8.1f %11s" % (drift, policy, h1 / seeds, h3 / seeds, total / seeds,
      "%.1f%%" % (100 * sum(eff) / len(eff)) if eff else "n/a"))
PY
  done
done
