#!/usr/bin/env bash
# System test of the lost-sim process: its command-line contract, its outputs,
# and reproducibility. Usage: lost_sim_cli.sh LOST_SIM DEPLOY_DIR
set -euo pipefail
sim=$1
deploy=$2
work=$(mktemp -d)
here=$(cd "$(dirname "$0")" && pwd)
trap 'rm -rf "$work"' EXIT
fails=0
check() { if eval "$2"; then echo "ok   - $1"; else echo "FAIL - $1"; fails=$((fails + 1)); fi; }

# Bad arguments and scenarios: non-zero exit and one clear line.
for args in "" "--scenario /nonexistent.yaml" "--scenario $deploy/scenarios/office.yaml --duration 3parsecs" \
            "--scenario $deploy/scenarios/office.yaml --policy greedy" "--scenario $deploy/scenarios/office.yaml --loss 2" \
            "--scenario $deploy/scenarios/office.yaml --robots 0" "--scenario $deploy/scenarios/office.yaml --bogus" \
            "--scenario $deploy/scenarios"; do
  set +e
  "$sim" $args > "$work/out" 2> "$work/err"
  rc=$?
  set -e
  check "rejects '$args' (exit $rc)" "[ $rc -ne 0 ] && [ \$(wc -l < '$work/err') -eq 1 ] && grep -q 'lost-sim: error' '$work/err'"
done
printf 'map: nowhere.yaml\n' > "$work/bad.yaml"
set +e; "$sim" --scenario "$work/bad.yaml" > /dev/null 2> "$work/err"; rc=$?; set -e
check "a bad scenario names its key" "[ $rc -ne 0 ] && grep -q \"field 'places'\" '$work/err'"

# A short run: 4 robots, 20 simulated minutes, every output written, trips made.
"$sim" --scenario "$deploy/scenarios/office.yaml" --robots 4 --duration 20min --seed 1 --out "$work/a" > "$work/a.stdout"
for f in summary.json trips.csv crumbs.csv events.svg trails.svg map.svg report.html; do
  check "writes $f" "[ -s '$work/a/$f' ]"
done
check "stdout ends with Table I and the efficiency" "grep -q 'TABLE I' '$work/a.stdout' && tail -1 '$work/a.stdout' | grep -q '^efficiency: '"
trips=$(grep -o '"total_trips": [0-9]*' "$work/a/summary.json" | grep -o '[0-9]*$')
check "completes trips ($trips)" "[ '$trips' -gt 0 ]"
check "trips.csv has one line per trip" "[ \$((\$(wc -l < '$work/a/trips.csv') - 1)) -eq $trips ]"
for key in scenario policy robots seed sim_seconds wall_seconds setup_seconds total_trips first_trip_s mean_trip_s optimal_trip_s \
           efficiency trips_per_hour per_robot rejected; do
  check "summary.json has $key" "grep -q '\"$key\":' '$work/a/summary.json'"
done
for f in events.svg trails.svg map.svg; do
  check "$f is valid XML/SVG" "xmllint --noout '$work/a/$f'"
  check "$f renders to a PNG of its size, not blank" "'$here/svg_renders.py' '$work/png' '$work/a/$f'"
  check "$f states its run" "grep -q 'office.yaml · policy optimistic · the scenario.s drifts · loss 0% · seed 1 · 20 min' '$work/a/$f'"
done
# report.html: the web console's page with the run inlined, every trip in it.
cat > "$work/report_data.py" <<'PY'
import json, sys
page = open(sys.argv[1], encoding="utf-8").read()
slot = "const LOST_REPORT = "
start = page.index(slot) + len(slot)
data = json.loads(page[start:page.index(";</script>", start)])
rows = open(sys.argv[2]).read().splitlines()[1:]
with_trips = {row.split(",")[0] for row in rows}   # they know two Places, so their frame against the reference
frames = data["frames"]
ok = (len(data["trips"]) == len(rows) == frames[-1]["trips"] and len(frames) == 40 and frames[-1]["robot_time_s"] == 1200
      and with_trips <= set(data["crumbs"]) and with_trips <= set(data["poses"]) and len(with_trips) >= 3
      and "https:" not in page and "<script src" not in page)
print(f"{len(data['trips'])} trips, {len(frames)} frames, crumbs of {sorted(data['crumbs'])}")
sys.exit(0 if ok else 1)
PY
check "report.html holds every trip, a frame every 30 s to the end, and the crumbs and poses of every robot with a trip" \
      "python3 '$work/report_data.py' '$work/a/report.html' '$work/a/trips.csv'"
check "20 min make one bucket of trips_per_hour" "grep -q '\"trips_per_hour\": \[[0-9]*\],' '$work/a/summary.json'"
"$sim" --scenario "$deploy/scenarios/office.yaml" --robots 2 --duration 1h --seed 1 --out "$work/h" > /dev/null
check "--duration 1h makes one bucket, not a last empty one" "grep -q '\"trips_per_hour\": \[[0-9]*\],' '$work/h/summary.json'"

# The same seed gives byte-identical outputs, wall_seconds and setup_seconds apart.
"$sim" --scenario "$deploy/scenarios/office.yaml" --robots 4 --duration 20min --seed 1 --out "$work/b" > /dev/null
for f in trips.csv crumbs.csv events.svg trails.svg map.svg report.html; do
  check "same seed, same $f" "cmp -s '$work/a/$f' '$work/b/$f'"
done
check "same seed, same summary.json but the wall clock" \
  "diff <(grep -v -e wall_seconds -e setup_seconds '$work/a/summary.json') <(grep -v -e wall_seconds -e setup_seconds '$work/b/summary.json') > /dev/null"
"$sim" --scenario "$deploy/scenarios/office.yaml" --robots 4 --duration 20min --seed 2 --out "$work/c" > /dev/null
# --threads: the robots' sensing and thinking on N threads, the same run to the byte.
"$sim" --scenario "$deploy/scenarios/office.yaml" --robots 4 --duration 20min --seed 1 --threads 1 --out "$work/t1" > /dev/null
"$sim" --scenario "$deploy/scenarios/office.yaml" --robots 4 --duration 20min --seed 1 --threads 3 --out "$work/t3" > /dev/null
for f in trips.csv crumbs.csv events.svg trails.svg map.svg report.html; do
  check "--threads 1 and 3 give the same $f" "cmp -s '$work/t1/$f' '$work/t3/$f' && cmp -s '$work/a/$f' '$work/t1/$f'"
done
set +e; "$sim" --scenario "$deploy/scenarios/office.yaml" --threads 0 > /dev/null 2> "$work/err"; rc=$?; set -e
check "--threads 0 exits 2 naming it" "[ $rc -eq 2 ] && grep -q -- '--threads' '$work/err'"
"$sim" --scenario "$deploy/scenarios/office.yaml" --robots 4 --duration 20min --seed 1 --no-html --out "$work/n" > /dev/null
check "--no-html writes no report.html, and the same run" "[ ! -e '$work/n/report.html' ] && cmp -s '$work/a/trips.csv' '$work/n/trips.csv'"
check "another seed, another run" "! cmp -s '$work/a/crumbs.csv' '$work/c/crumbs.csv'"

# Half the trails lost: the team still makes trips.
"$sim" --scenario "$deploy/scenarios/office.yaml" --robots 4 --duration 30min --loss 0.5 --seed 1 --out "$work/l" > /dev/null
lost=$(grep -o '"lost": [0-9]*' "$work/l/summary.json" | grep -o '[0-9]*$')
ltrips=$(grep -o '"total_trips": [0-9]*' "$work/l/summary.json" | grep -o '[0-9]*$')
check "loss 0.5 loses trails ($lost) and still makes trips ($ltrips)" "[ '$lost' -gt 0 ] && [ '$ltrips' -gt 0 ]"

# --set: one parameter over the scenario's, checked as the YAML is.
"$sim" --scenario "$deploy/scenarios/office.yaml" --duration 5min --seed 1 --out "$work/unset" > /dev/null
"$sim" --scenario "$deploy/scenarios/office.yaml" --duration 5min --seed 1 --set lost.decay_s=30 --set reading.search_s=45 \
       --out "$work/set" > /dev/null
check "--set lost.decay_s=30 changes what the robots do (the same seed without it is another run)" \
      "! cmp -s '$work/set/crumbs.csv' '$work/unset/crumbs.csv' && [ -s '$work/set/crumbs.csv' ]"
for bad in lost.decay_s=0 lost.nope=1 robot.x=1 decay_s=3; do
  set +e; "$sim" --scenario "$deploy/scenarios/office.yaml" --duration 10s --set "$bad" --out "$work/bad" > /dev/null 2> "$work/err"; rc=$?; set -e
  check "--set $bad exits 2 naming it" "[ $rc -eq 2 ] && grep -q -- '--set $bad' '$work/err' && [ \$(wc -l < '$work/err') -eq 1 ]"
done
# --trace: one JSON line per traced robot per second, outputs unchanged.
"$sim" --scenario "$deploy/scenarios/office.yaml" --duration 20min --seed 1 --trace bug,fly --out "$work/t" > /dev/null
check "--trace writes trace.jsonl, one parsable line per robot per second of its life (bug 1170 from 31 s, fly 1140 from 61 s, of 1200 s)" \
      "python3 -c \"import json, sys; rows = [json.loads(l) for l in open('$work/t/trace.jsonl')]; n = {r: sum(1 for x in rows if x['robot'] == r) for r in ('bug', 'fly')}; sys.exit(0 if n == {'bug': 1170, 'fly': 1140} and all(k in rows[0] for k in ('true', 'believed', 'state', 'goal', 'hint', 'drift_deg_per_min')) else 1)\""
check "--trace says which robot each hint came from and why the robot read and headed as it did" \
      "python3 -c \"import json, sys; rows = [json.loads(l) for l in open('$work/t/trace.jsonl')]; froms = {r['hint']['from'] for r in rows if r['hint']}; why = {(r['why']['reading'], r['why']['goal_from']) for r in rows}; sys.exit(0 if len(froms) >= 2 and froms <= {'tanis', 'bug', 'fly', 'ant'} and ('hint', 'own_place') in why and any(w[0] == 'nothing_in_reach' for w in why) else 1)\""
check "--trace leaves the run's outputs as they were" "cmp -s '$work/a/trips.csv' '$work/t/trips.csv'"
set +e; "$sim" --scenario "$deploy/scenarios/office.yaml" --trace nobody --out "$work/u" > /dev/null 2> "$work/err"; rc=$?; set -e
check "--trace of a robot the team lacks exits 2 naming it and the robots, writing nothing" \
      "[ $rc -eq 2 ] && grep -q \"no robot 'nobody' in this team (tanis, bug, fly, ant)\" '$work/err' && [ ! -e '$work/u' ]"

echo "lost_sim_cli: $fails failed"
[ "$fails" -eq 0 ]
