#!/usr/bin/env bash
# Watches every non-loopback interface of this network namespace for RTPS
# (DDS) datagrams, which only the project's processes send here, so that a
# local team, a test or CI that sends anything off the machine is caught.
#
#   offhost_guard.sh start DIR   one tcpdump per up interface (lo too, as the
#                                control that the capture sees the team at all)
#   offhost_guard.sh stop DIR    stops them; prints what each saw; exit 1 when
#                                any non-loopback interface carried RTPS
#
# RTPS datagrams begin with the bytes "RTPS" (0x52545053) after the UDP
# header. Interfaces inside network namespaces that tests make are not in
# this namespace, so they are not watched. Needs tcpdump and CAP_NET_RAW:
# start exits 77 (ctest: skipped) with a message without them.
set -euo pipefail
cmd=${1:?usage: offhost_guard.sh start|stop DIR}
dir=${2:?usage: offhost_guard.sh start|stop DIR}
filter='(ip and udp and udp[8:4] = 0x52545053) or (ip6 and udp and ip6[48:4] = 0x52545053)'

up_interfaces() { ip -o link show up | awk -F': ' '{ sub(/@.*/, "", $2); print $2 }'; }

case $cmd in
start)
  command -v tcpdump > /dev/null || { echo "SKIP: tcpdump is missing (deploy/install-deps.sh installs it)"; exit 77; }
  mkdir -p "$dir"
  : > "$dir/pids"
  for ifc in $(up_interfaces); do
    tcpdump -i "$ifc" -n -U -s 96 -w "$dir/$ifc.pcap" "$filter" 2> "$dir/$ifc.err" &
    echo "$! $ifc" >> "$dir/pids"
  done
  # tcpdump says "listening on" once its filter is installed.
  for _ in $(seq 1 50); do
    ready=1
    while read -r pid ifc; do
      grep -q "listening on" "$dir/$ifc.err" 2> /dev/null || ready=0
      kill -0 "$pid" 2> /dev/null || { echo "SKIP: tcpdump cannot capture on $ifc: $(cat "$dir/$ifc.err")"; exit 77; }
    done < "$dir/pids"
    [ "$ready" -eq 1 ] && break
    sleep 0.1
  done
  echo "offhost_guard: watching $(awk '{print $2}' "$dir/pids" | tr '\n' ' ')"
  ;;
stop)
  [ -f "$dir/pids" ] || { echo "offhost_guard: no capture in $dir"; exit 1; }
  while read -r pid _; do kill -INT "$pid" 2> /dev/null || true; done < "$dir/pids"
  while read -r pid _; do
    for _ in $(seq 1 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
  done < "$dir/pids"
  leaked=0
  while read -r _ ifc; do
    count=$(tcpdump -r "$dir/$ifc.pcap" -n 2> /dev/null | wc -l)
    echo "$count" > "$dir/$ifc.count"
    if [ "$ifc" = lo ]; then
      echo "offhost_guard: lo carried $count RTPS datagrams (the control)"
    elif [ "$count" -gt 0 ]; then
      leaked=1
      echo "offhost_guard: FAIL: $ifc carried $count RTPS datagrams off the machine; the first:"
      tcpdump -r "$dir/$ifc.pcap" -n -c 5 2> /dev/null | sed 's/^/  /'
    else
      echo "offhost_guard: $ifc carried no RTPS datagram"
    fi
  done < "$dir/pids"
  exit "$leaked"
  ;;
*)
  echo "usage: offhost_guard.sh start|stop DIR" >&2
  exit 2
  ;;
esac
