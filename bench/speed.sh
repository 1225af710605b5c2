#!/usr/bin/env bash
# lost-sim speed: simulated seconds per wall second against team size, full
# 361-beam lasers on every robot, one core. 4 and 16 robots run the paper's
# office; 100 and 1000 run the campus floor (deploy/scenarios/campus.yaml),
# where every robot starts at once.
#   bench/speed.sh [SIZES...]        default: 4 16 100 1000
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sim=${LOST_SIM:-$here/build/bin/lost-sim}
sizes=${*:-4 16 100 1000}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf "%-7s %-8s %10s %10s %12s %10s\n" robots map sim_s wall_s "sim_s/wall_s" max_rss_mb
for n in $sizes; do
  if [ "$n" -le 16 ]; then scn=office; dur=3h; else scn=campus; dur=$([ "$n" -le 100 ] && echo 10min || echo 5min); fi
  /usr/bin/time -f "%M" -o "$out/rss" "$sim" --scenario "$here/deploy/scenarios/$scn.yaml" --robots "$n" \
      --duration "$dur" --out "$out/$n" --no-progress > /dev/null
  python3 - "$out/$n/summary.json" "$n" "$scn" "$(cat "$out/rss")" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print("%-7s %-8s %10.0f %10.2f %12.1f %10.0f" % (sys.argv[2], sys.argv[3], d["sim_seconds"], d["wall_seconds"],
      d["sim_seconds"] / d["wall_seconds"], int(sys.argv[4]) / 1024))
PY
done
