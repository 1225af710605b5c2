#!/usr/bin/env bash
# The web console in a real browser: lost-team runs four agents at time
# scale 20, a second lost-monitor attaches with --http on an ephemeral
# loopback port, and headless Chromium (test/system/browser.py, over the
# DevTools protocol) loads the page:
#   - live: the page's trip counter and its map follow the team (trips
#     counted, crumbs of two robots or more on the map);
#   - after the run: the counter equals the trips in the monitor's trips.csv,
#     the map holds the crumbs of exactly the robots with a trip there, and a
#     screenshot is saved as the test's artefact;
#   - lost-monitor report --html: the file, opened, shows the same trips and
#     robots;
#   - kill -9 the monitor, start it again on the same folder: the reloaded
#     page shows the same trips;
#   - any error in the browser's console fails the test.
# Usage: web_console.sh SOURCE_DIR BIN_DIR DOMAIN ARTEFACT_DIR
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
src=$(cd "$1" && pwd) bin=$(cd "$2" && pwd) domain=$3 artefacts=$4
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$artefacts"
work=$(mktemp -d)
pids=()
cleanup() {
  show_logs "$work"
  show_statuses "$work/team/monitor/status.csv"
  stop_pids "${pids[@]}"
  pkill -KILL -f "$work/" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

# 40 min of robot time: the map draws a robot's crumbs once its frame is
# known (its first trip). Which robots that is comes from trips.csv: in 40 min
# one robot of four sometimes makes none (lost-sim, office, 40 min: fly, the
# 2 deg/min robot, in 3 seeds of 30).
"$src/deploy/lost-team" --scenario "$src/deploy/scenarios/office.yaml" --robots 4 --time-scale 20 --duration 40min \
  --domain "$domain" --team "web-$domain" --bin-dir "$bin" --out "$work/team" --no-console > "$work/team.log" 2>&1 &
team=$!
pids+=($team)
wait_for 20 "[ -f '$work/team/run.yaml' ]"
# start_monitor N: starts the web console's Nth monitor and sets url to its address.
start_monitor() {
  "$bin/lost-monitor" --run "$work/team" --out "$work/mon" --scenario "$src/deploy/scenarios/office.yaml" \
                      --http 127.0.0.1:0 >> "$work/monitor.log" 2>&1 &
  monitor=$!
  pids+=($monitor)
  # The Nth monitor's address, from one read of the log: a second read (to
  # count the lines) could see a line the first did not, and pair the count
  # of N with the address of monitor N-1.
  url=""
  for _ in $(seq 1 100); do
    url=$(sed -n 's/.*web console at \(http:[^ ]*\)$/\1/p' "$work/monitor.log" | sed -n "${1}p")
    [ -n "$url" ] && break
    sleep 0.1
  done
}
start_monitor 1
check "the monitor serves the console ($url)" "[ -n '$url' ]"
counter='Number(document.getElementById("trip-count").textContent)'
robots='document.getElementById("map").dataset.robots'
show="[$counter, $robots, document.getElementById(\"events\").dataset.marks]"

# Live: within the run, trips and robots' crumbs appear on the page.
check "live: the page counts trips and maps crumbs of two robots or more" \
      "python3 '$here/browser.py' '$url' --seconds 120 --until '$counter >= 2 && $robots.split(\",\").length >= 2' --show '$show'"

wait "$team" || true
trips=$(logged_trips "$work/mon/trips.csv")
# The robots with a trip, sorted and comma-separated as the map lists them.
placed=$(tail -n +2 "$work/mon/trips.csv" | cut -d, -f1 | sort -u | paste -sd, -)
echo "trips.csv: $trips trips, by $placed"
check "after the run: the page's counter equals trips.csv ($trips), its map the robots with a trip ($placed)" \
      "python3 '$here/browser.py' '$url' --seconds 20 --until '$counter === $trips && $trips > 0 && $robots === \"$placed\"' --show '$show' --screenshot '$artefacts/web_console.png'"
check "the screenshot is a PNG" "[ \"\$(head -c 4 '$artefacts/web_console.png' | od -An -c | tr -d ' ')\" = '211PNG' ]"

# The HTML report of the same logs: one file, replayed at its last frame.
"$bin/lost-monitor" report "$work/mon" --scenario "$src/deploy/scenarios/office.yaml" --out "$work/figures" \
                    --html "$work/report.html" > "$work/report.txt" 2>&1
check "the HTML report shows all $trips trips and the crumbs of $placed" \
      "python3 '$here/browser.py' 'file://$work/report.html' --seconds 20 --until '$counter === $trips && $robots === \"$placed\"' --show '$show' --screenshot '$artefacts/web_report.png'"
kill -KILL "$monitor"
wait "$monitor" 2>/dev/null || true
start_monitor 2
check "after kill -9 and a restart, the reloaded page shows the same $trips trips" \
      "python3 '$here/browser.py' '$url' --seconds 20 --until '$counter === $trips' --show '$show'"
check "the API answers a robot, and 404 for another path" \
      "curl -sf '${url}api/robots/ant' > /dev/null && [ \"\$(curl -s -o /dev/null -w '%{http_code}' '${url}etc/passwd')\" = 404 ]"
echo "web_console: $fails failed"
[ "$fails" -eq 0 ]
