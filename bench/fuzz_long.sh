#!/usr/bin/env bash
# The long fuzz run behind the README's figures: each wire target (TrailMsg;
# TripEvent, AgentStatus and TaskEvent) for WIRE_RUNS inputs and each file
# target for FILE_RUNS, one after the other on one core, through
# test/fuzz/run.sh (corpus and regressions replayed first; any crash, leak or
# hang over 1 s fails). Prints run.sh's table for each group.
#   bench/fuzz_long.sh [WIRE_RUNS] [FILE_RUNS]      defaults: 10000000 1000000
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
wire=${1:-10000000}
file=${2:-1000000}
cmake --preset fuzz > /dev/null && cmake --build --preset fuzz > /dev/null
rc=0
LOST_FUZZ_RUNS=$wire bash "$root/test/fuzz/run.sh" 0 fuzz_trail_msg fuzz_team_msgs fuzz_ros2_msgs || rc=1
LOST_FUZZ_RUNS=$file bash "$root/test/fuzz/run.sh" 0 fuzz_pgm fuzz_map_yaml fuzz_scenario_yaml fuzz_agent_config fuzz_logs || rc=1
exit "$rc"
