#!/usr/bin/env bash
# System test of DDS Security on the wire (domain 88): test/system/wire_peer
# sends a known trail from robot tanis's process to robot bug's while tcpdump
# captures the domain's UDP ports on lo. The plain team's capture holds the
# robot's name, the Event names and the crumb's coordinates (the control that
# the search works); the secure team's holds none of them: the data is
# encrypted, and the certificates and grants that cross in the clear carry
# pseudonyms (dds::member_tag), not names. Needs tcpdump and CAP_NET_RAW
# (exit 77 without).
# Usage: wire_secrecy.sh SOURCE_DIR WIRE_PEER
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
src=$(cd "$1" && pwd) peer=$2
domain=88
ports="$((7400 + 250 * domain))-$((7400 + 250 * domain + 249))"   # the RTPS ports of the domain
command -v tcpdump > /dev/null || { echo "no tcpdump: skipped"; exit 77; }
work=$(mktemp -d)
cleanup() {
  pkill -KILL -f "$work/" 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
timeout 5 tcpdump -i lo -c 1 -w /dev/null udp port 1 2> "$work/probe.txt" || true
grep -qi "permission\|not permitted" "$work/probe.txt" && { echo "tcpdump cannot capture here: skipped"; exit 77; }

"$src/deploy/lost-keys" init "$work/keys" --team wire --domains $domain > /dev/null
for robot in tanis bug; do "$src/deploy/lost-keys" add "$work/keys" $robot --role robot > /dev/null; done

# capture NAME [wire_peer options...]: the datagrams of one delivery, tanis's process to bug's, in NAME.pcap.
capture() {
  local name=$1; shift
  tcpdump -i lo -U -w "$work/$name.pcap" udp portrange "$ports" 2> "$work/$name.tcpdump" &
  local dump=$!
  wait_for 10 "grep -q 'listening on' '$work/$name.tcpdump'" || true
  local peer_args=(--domain $domain --team wire --profiles "$src/deploy/dds/profiles.xml" --seconds 40 "$@")
  "$peer" --as tanis "${peer_args[@]}" > /dev/null 2>&1 &
  local tanis=$!
  local rc=0
  timeout 60 "$peer" --as bug "${peer_args[@]}" > "$work/$name.out" 2>&1 || rc=$?
  kill $tanis 2> /dev/null || true
  wait $tanis 2> /dev/null || true
  sleep 1
  kill -INT $dump; wait $dump || true
  cat "$work/$name.out"
  return $rc
}
# found FILE: which of the trail's contents the capture holds in plaintext, one per line.
found() {
  python3 - "$1" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
needles = {"robot name tanis": b"tanis", "Event name home": b"home", "Event name source": b"source",
           "crumb x 123.456789": struct.pack("<d", 123.456789), "crumb y 98.7654321": struct.pack("<d", 98.7654321),
           "Place x 40.125": struct.pack("<d", 40.125)}
for what, needle in needles.items():
    if needle in data:
        print(what)
PY
}

check "the plain team delivers the trail" "capture plain"
check "the secure team delivers the trail" "capture secure --keystore '$work/keys'"
echo "plain capture: $(stat -c %s "$work/plain.pcap") bytes; secure capture: $(stat -c %s "$work/secure.pcap") bytes"
found "$work/plain.pcap" > "$work/plain.found"
found "$work/secure.pcap" > "$work/secure.found"
echo "in the plain capture: $(paste -sd, "$work/plain.found")"
echo "in the secure capture: $(paste -sd, "$work/secure.found")"
check "the plain capture holds the name, both Events and the coordinates (6 of 6)" "[ \$(wc -l < '$work/plain.found') -eq 6 ]"
check "the secure capture holds none of them" "[ ! -s '$work/secure.found' ]"
check "the secure capture is not empty (the control)" "[ \$(stat -c %s '$work/secure.pcap') -gt 10000 ]"
echo "wire_secrecy: $fails failed"
[ "$fails" -eq 0 ]
