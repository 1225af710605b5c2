# Shared by the system test scripts (sourced): counted checks, bounded waits,
# and stopping what a test started.
fails=0
# Every process a test starts on this host uses the loopback-only profile
# (deploy/dds/profiles.xml), so that no test sends anything off the machine.
LOCAL_PROFILE=lost_participant_local
# check DESCRIPTION CONDITION: prints ok/FAIL and counts the failures.
check() { if eval "$2"; then echo "ok   - $1"; else echo "FAIL - $1"; fails=$((fails + 1)); fi; }
# wait_for SECONDS CONDITION...: true as soon as CONDITION holds, false after SECONDS.
wait_for() {
  local limit=$1; shift
  for _ in $(seq 1 "$limit"); do eval "$*" && return 0; sleep 1; done
  return 1
}
# show_logs DIR: the tail of every log in DIR, when a check failed.
show_logs() {
  [ "$fails" -eq 0 ] && return 0
  for f in "$1"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done
  return 0
}
# show_statuses STATUS_CSV: each robot's last status a monitor logged (state,
# goal, Places...), when a check failed: what the robots were doing.
show_statuses() {
  [ "$fails" -eq 0 ] || [ ! -f "$1" ] && return 0
  echo "--- last status per robot, $1"
  head -1 "$1"
  tail -n +2 "$1" | awk -F, '{last[$1] = $0} END {for (r in last) print last[r]}' | sort
  return 0
}
# stop_pids PID...: SIGTERM, a second's grace, then SIGKILL.
stop_pids() {
  for p in "$@"; do kill -TERM "$p" 2>/dev/null || true; done
  sleep 1
  for p in "$@"; do kill -KILL "$p" 2>/dev/null || true; done
}
# logged_trips FILE: the trips in a monitor's trips.csv (0 before it exists).
logged_trips() { [ -f "$1" ] && echo $(($(wc -l < "$1") - 1)) || echo 0; }
# reported_trips FILE: the trips the robots themselves count, the sum of each
# robot's last `trips` in a monitor's status.csv (0 before it exists). Set
# beside logged_trips, it tells a team that made no trip from trips that
# never reached the monitor's log.
reported_trips() {
  [ -f "$1" ] || { echo 0; return; }
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "trips") col = i; next }
           col { last[$1] = $col } END { n = 0; for (r in last) n += last[r]; print n }' "$1"
}
# stop_on_exit WORK: when the test ends, whatever happens, the logs of WORK
# (when a check failed), every process in the array pids stopped, WORK removed.
pids=()
stop_on_exit() {
  work_dir=$1
  trap 'show_logs "$work_dir"; stop_pids "${pids[@]}"; rm -rf "$work_dir"' EXIT
}
