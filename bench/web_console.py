#!/usr/bin/env python3
"""What the web console costs the monitor, and how soon a trip reaches a page.

    bench/web_console.py [--agents 20] [--time-scale 3] [--phase 60] [--clients 0 1 10] [--domain 46]

Starts lost-monitor with --http on a free loopback port and N lost-agent
processes on office.yaml (robots beyond its four use the last robot's body),
lets the team warm up for one phase, then runs a phase per client count:
that many clients follow GET /api/stream (each a reader of its own, as a
browser's EventSource), and the monitor's CPU (of one core) and RSS are
measured over the phase. Every client records when each trip's event
arrived; a trip's latency is that arrival minus the trip's end on the wall
clock (the agents' epoch plus its end in robot time over the time scale):
agent to DDS to the monitor's log to the stream. Prints a table.

Run from the source tree after `make build`.
"""
import argparse
import http.client
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(__file__))
from scale import BIN, PROFILE, PROFILES, SCENARIO, cpu_seconds, robot_names, rss_mb, stop_all, write_agent_config  # noqa: E402


class StreamClient(threading.Thread):
    """Follows api/stream; records (arrival wall time, trip) for every trip event."""

    def __init__(self, port):
        super().__init__(daemon=True)
        self.port, self.trips, self.bytes, self.stop = port, [], 0, False

    def run(self):
        try:
            self.follow()
        except (OSError, http.client.HTTPException):
            pass   # the monitor stopped: the stream ends

    def follow(self):
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=10)
        conn.request("GET", "/api/stream")
        response = conn.getresponse()
        event, buffer = None, b""
        while not self.stop:
            chunk = response.read1(65536)
            if not chunk:
                break
            self.bytes += len(chunk)
            buffer += chunk
            while b"\n" in buffer:
                line, buffer = buffer.split(b"\n", 1)
                if line.startswith(b"event: "):
                    event = line[7:].decode()
                elif line.startswith(b"data: ") and event == "trips":
                    now = time.time()
                    for t in json.loads(line[6:])["trips"]:
                        self.trips.append((now, t))
        conn.close()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--agents", type=int, default=20)
    p.add_argument("--time-scale", type=float, default=3.0)
    p.add_argument("--phase", type=float, default=60.0, help="wall seconds per client count (and of warm-up)")
    p.add_argument("--clients", type=int, nargs="+", default=[0, 1, 10])
    p.add_argument("--domain", type=int, default=46)
    args = p.parse_args()
    work = tempfile.mkdtemp(prefix="lost-web-bench-")
    team = f"web-bench-{args.domain}"
    procs = []
    try:
        monitor_log = open(os.path.join(work, "monitor.log"), "w")
        monitor = subprocess.Popen([os.path.join(BIN, "lost-monitor"), "--domain", str(args.domain), "--team", team,
                                    "--profiles", PROFILES, "--participant-profile", PROFILE, "--out",
                                    os.path.join(work, "monitor"), "--no-console", "--scenario", SCENARIO,
                                    "--http", "127.0.0.1:0"], stderr=monitor_log)
        procs.append(monitor)
        port = None
        for _ in range(100):
            with open(os.path.join(work, "monitor.log")) as f:
                m = re.search(r"web console at http://127\.0\.0\.1:(\d+)/", f.read())
            if m:
                port = int(m.group(1))
                break
            time.sleep(0.1)
        if port is None:
            sys.exit("web_console: the monitor named no port (see its log in " + work + ")")
        epoch = time.time() + 1.0
        for i, name in enumerate(robot_names(args.agents)):
            cfg = os.path.join(work, f"{name}.yaml")
            write_agent_config(cfg, name, i, team, args.domain, args.time_scale, epoch)
            procs.append(subprocess.Popen([os.path.join(BIN, "lost-agent"), "--config", cfg], stderr=subprocess.DEVNULL))
        print(f"web_console: {args.agents} agents at time scale {args.time_scale:g}, warming up {args.phase:g} s ...",
              file=sys.stderr, flush=True)
        time.sleep(args.phase)
        rows = []
        for n in args.clients:
            clients = [StreamClient(port) for _ in range(n)]
            for c in clients:
                c.start()
            time.sleep(2.0)   # every snapshot taken: the phase measures the steady stream
            print(f"web_console: {n} clients for {args.phase:g} s ...", file=sys.stderr, flush=True)
            cpu0, t0 = cpu_seconds(monitor.pid), time.time()
            bytes0 = sum(c.bytes for c in clients)
            time.sleep(args.phase)
            wall = time.time() - t0
            cpu = (cpu_seconds(monitor.pid) - cpu0) / wall * 100.0
            sent = (sum(c.bytes for c in clients) - bytes0) / wall / 1000.0
            latencies = [arrival - (epoch + t["end_s"] / args.time_scale) for c in clients for arrival, t in c.trips
                         if arrival >= t0]
            for c in clients:
                c.stop = True
            rows.append((n, cpu, rss_mb(monitor.pid), sent, latencies))
        print(f"| clients | monitor CPU % | monitor RSS MB | streamed kB/s | trips seen | trip to stream: median s | max s |")
        print("|---:|---:|---:|---:|---:|---:|---:|")
        for n, cpu, rss, sent, lat in rows:
            med = f"{statistics.median(lat):.2f}" if lat else "-"
            top = f"{max(lat):.2f}" if lat else "-"
            print(f"| {n} | {cpu:.1f} | {rss:.1f} | {sent:.1f} | {len(lat)} | {med} | {top} |")
    finally:
        stop_all(procs[1:])   # the agents, then the monitor
        stop_all(procs[:1])
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
