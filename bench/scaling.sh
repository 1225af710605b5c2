#!/usr/bin/env bash
# lost-sim cost against team size, 1 to 5000 robots: every robot starts at
# once on a campus generated to hold 5000 (deploy/maps/make_maps.py
# --campus-blocks 18: a 218 m grid of 2 m corridors), full 361-beam lasers,
# one thread, 20 s of robot time (the trails still growing: see the README,
# "How cost grows with team size").
#   bench/scaling.sh [SIZES...]        default: 1 10 100 500 1000 2000 5000
# Columns: wall seconds of stepping (the map's set-up, ~4 s, left out); microseconds of one core per robot per 0.1 s step;
# trails each robot heard per second; crumbs held per robot at the end;
# peak RSS, and what each robot adds to the first size's (the map's).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sim=${LOST_SIM:-$here/build/bin/lost-sim}
sizes=${*:-1 10 100 500 1000 2000 5000}
duration=20
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
python3 "$here/deploy/maps/make_maps.py" --out "$out/maps" --scenario-dir "$out/scenarios" --campus-blocks 18
printf "%7s %8s %12s %13s %12s %9s %12s\n" robots wall_s us/robot-step heard/robot/s crumbs/robot rss_mb kb/robot
base_kb=
for n in $sizes; do
  /usr/bin/time -f "%M" -o "$out/rss" "$sim" --scenario "$out/scenarios/campus.yaml" --robots "$n" --threads 1 \
      --duration "${duration}s" --out "$out/$n" --no-progress --no-html > /dev/null
  base_kb=${base_kb:-$(cat "$out/rss")}
  python3 - "$out/$n/summary.json" "$n" "$(cat "$out/rss")" "$base_kb" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
n, rss_kb, base_kb = int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
steps = d["sim_seconds"] / 0.1
heard = d["trails"]["delivered"] / n / d["sim_seconds"]
# A trail carries one crumb, and none decays in 20 s: a robot holds what it heard and dropped.
held = (d["trails"]["delivered"] + d["trails"]["sent"]) / n
stepping = d["wall_seconds"] - d["setup_seconds"]   # without the map's set-up, the same for any team
print("%7d %8.2f %12.1f %13.1f %12.0f %9.0f %12.0f" % (n, stepping, stepping * 1e6 / (n * steps),
      heard, held, rss_kb / 1024, (rss_kb - base_kb) / n))
PY
done
