#!/usr/bin/env python3
"""Scale of a LOST team on this host at real time (time scale 1).

    bench/scale.py [--sizes 10 50 100] [--seconds 60] [--discovery simple server both] [--domain 90]
                   [--security plain secure both]

For each size and discovery mode it starts a lost-monitor, then N lost-agent
processes on office.yaml (robots beyond the scenario's four use the last
robot's body), lets them run for --seconds of wall time, and prints a table:

  agents, discovery   simple (multicast SPDP) or server (`fastdds discovery`, every
                      participant a client)
  agent CPU %, RSS    mean per agent over the run (of one core; VmRSS at the end)
  monitor CPU %, RSS  the same for the monitor
  crumbs              the share of the crumbs the agents sent (their last status'
                      trails_sent) that reached the monitor's crumbs.csv
  discovery s         from the first agent's start until the monitor has heard a
                      status from every agent

With --security secure (or both), each run first makes a keystore with
deploy/lost-keys (an enclave per agent and the monitor) and runs the team
with DDS Security on; `both` runs plain and secure side by side, each size
and mode the two at once on two domains, so that they share the machine alike.

Run from the source tree after `make build`.
"""
import argparse
import csv
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), ".."))
BIN = os.path.join(ROOT, "build", "bin")
PROFILES = os.path.join(ROOT, "deploy", "dds", "profiles.xml")
PROFILE = "lost_participant_local"   # loopback only: nothing leaves this host
SCENARIO = os.path.join(ROOT, "deploy", "scenarios", "office.yaml")
BODIES = ["tanis", "bug", "fly", "ant"]
TICK = os.sysconf("SC_CLK_TCK")


def cpu_seconds(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / TICK
    except OSError:
        return None


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


def robot_names(n):
    """The scenario's four robots, then r5, r6 ...: robots beyond four use the last one's body."""
    return [BODIES[i] if i < len(BODIES) else f"r{i + 1}" for i in range(n)]


def write_agent_config(path, name, index, team, domain, time_scale, epoch, dds_extra=""):
    with open(path, "w") as f:
        f.write(f"name: {name}\nteam: {team}\ndomain: {domain}\n"
                f"driver: {{kind: sim, scenario: {SCENARIO}, robot: {BODIES[min(index, 3)]}, time_scale: {time_scale}, "
                f"epoch: {epoch:.3f}}}\n"
                f"dds: {{profiles: {PROFILES}, participant_profile: {PROFILE}{dds_extra}}}\nlog: {{level: warn}}\n")


def stop_all(procs):
    """SIGTERM to each, then up to 20 s for each to end, else SIGKILL."""
    for p in procs:
        p.send_signal(signal.SIGTERM)
    for p in procs:
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            p.kill()


def make_keystore(out, team, domain, names):
    keys = os.path.join(out, "keys")
    tool = os.path.join(ROOT, "deploy", "lost-keys")
    subprocess.run([tool, "init", keys, "--team", team, "--domains", str(domain)], check=True, stdout=subprocess.DEVNULL)
    for name in names:
        subprocess.run([tool, "add", keys, name, "--role", "robot"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([tool, "add", keys, "monitor", "--role", "monitor"], check=True, stdout=subprocess.DEVNULL)
    return keys


def start(n, mode, domain, work, secure):
    """Starts a monitor and n agents; returns what finish() needs."""
    security = "secure" if secure else "plain"
    out = os.path.join(work, f"{mode}-{security}-{n}")
    os.makedirs(out)
    server = []
    ds_args, ds_key = [], ""
    if mode == "server":
        port = 11811 + domain
        server = [subprocess.Popen(["fastdds", "discovery", "-i", "0", "-l", "127.0.0.1", "-p", str(port)],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)]
        time.sleep(1.0)
        ds_args = ["--discovery-server", f"127.0.0.1:{port}"]
        ds_key = f", discovery_server: '127.0.0.1:{port}'"
    team = f"scale-{mode}-{security}-{n}"
    names = robot_names(n)
    keys = make_keystore(out, team, domain, names) if secure else None
    sec_args = ["--keystore", keys] if keys else []
    sec_key = f", security: {{keystore: {keys}}}" if keys else ""
    monitor = subprocess.Popen([os.path.join(BIN, "lost-monitor"), "--domain", str(domain), "--team", team,
                                "--profiles", PROFILES, "--participant-profile", PROFILE, "--out", os.path.join(out, "monitor"), "--no-console",
                                "--log-level", "warn"] + ds_args + sec_args, stderr=subprocess.DEVNULL)
    time.sleep(0.5)
    epoch = time.time()
    agents = []
    started = time.time()
    for i, name in enumerate(names):
        cfg = os.path.join(out, f"{name}.yaml")
        write_agent_config(cfg, name, i, team, domain, 1, epoch, ds_key + sec_key)
        with open(os.path.join(out, f"{name}.log"), "w") as log:
            agents.append(subprocess.Popen([os.path.join(BIN, "lost-agent"), "--config", cfg], stderr=log))
    cpu0 = {p.pid: cpu_seconds(p.pid) or 0.0 for p in agents + [monitor]}
    return dict(n=n, mode=mode, security=security, out=out, server=server, monitor=monitor, agents=agents, started=started,
                cpu0=cpu0, t0=time.time())


def finish(r):
    """Measures, stops and reads the logs of a run start() began."""
    n, mode, out, server, monitor, agents, started, cpu0 = (r[k] for k in ("n", "mode", "out", "server", "monitor",
                                                                         "agents", "started", "cpu0"))
    wall = time.time() - r["t0"]
    cpu = {p.pid: ((cpu_seconds(p.pid) or 0.0) - cpu0[p.pid]) / wall * 100.0 for p in agents + [monitor]}
    rss = {p.pid: rss_mb(p.pid) or 0.0 for p in agents + [monitor]}
    early = [p for p in agents if p.poll() is not None]
    if early:
        print(f"scale: {len(early)} agents exited early (logs in {out})", file=sys.stderr)
    stop_all(agents)
    time.sleep(1.0)
    monitor.send_signal(signal.SIGTERM)
    monitor.wait(timeout=20)
    for s in server:
        os.killpg(s.pid, signal.SIGTERM)
        s.wait(timeout=10)

    last, first_heard = {}, {}
    with open(os.path.join(out, "monitor", "status.csv")) as f:
        for row in csv.DictReader(f):
            last[row["robot"]] = (float(row["stamp_s"]), int(row["trails_sent"]))
            first_heard.setdefault(row["robot"], float(row["recv_s"]))
    # A crumb counts when it left before the sender's last logged status.
    received = 0
    with open(os.path.join(out, "monitor", "crumbs.csv")) as f:
        for row in csv.DictReader(f):
            if row["robot"] in last and float(row["stamp_s"]) <= last[row["robot"]][0]:
                received += 1
    sent = sum(v[1] for v in last.values())
    heard_all = max(first_heard.values()) - started if len(first_heard) == n else None
    if len(first_heard) < n:
        names = {os.path.basename(c)[:-5] for c in os.listdir(out) if c.endswith(".yaml")}
        print(f"scale: the monitor never heard {sorted(names - set(first_heard))}", file=sys.stderr)
    agent_cpu = sum(cpu[p.pid] for p in agents) / n
    agent_rss = sum(rss[p.pid] for p in agents) / n
    return {
        "agents": n, "mode": mode, "security": r["security"], "agent_cpu": agent_cpu, "agent_rss": agent_rss,
        "monitor_cpu": cpu[monitor.pid], "monitor_rss": rss[monitor.pid],
        "share": received / sent if sent else None, "heard": len(first_heard), "discovery": heard_all,
    }


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--sizes", type=int, nargs="+", default=[10, 50, 100])
    p.add_argument("--seconds", type=float, default=60.0)
    p.add_argument("--discovery", choices=["simple", "server", "both"], default="both")
    p.add_argument("--domain", type=int, default=90)
    p.add_argument("--security", choices=["plain", "secure", "both"], default="plain")
    p.add_argument("--keep", action="store_true", help="keep the run folders")
    args = p.parse_args()
    modes = ["simple", "server"] if args.discovery == "both" else [args.discovery]
    securities = [False, True] if args.security == "both" else [args.security == "secure"]
    work = tempfile.mkdtemp(prefix="lost-scale-")
    rows = []
    try:
        for mode in modes:
            for n in args.sizes:
                kinds = " and ".join("secure" if s else "plain" for s in securities)
                print(f"scale: {n} agents, {mode} discovery, {kinds}, {args.seconds:g} s ...", file=sys.stderr, flush=True)
                runs = [start(n, mode, args.domain + k, work, secure) for k, secure in enumerate(securities)]
                time.sleep(args.seconds)
                rows += [finish(r) for r in runs]
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    print("| agents | discovery | security | agent CPU % | agent RSS MB | monitor CPU % | monitor RSS MB | crumbs to monitor "
          "| discovery s |")
    print("|---:|---|---|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        share = f"{100 * r['share']:.1f}%" if r["share"] is not None else "-"
        disc = f"{r['discovery']:.1f}" if r["discovery"] is not None else f"{r['heard']}/{r['agents']} heard"
        print(f"| {r['agents']} | {r['mode']} | {r['security']} | {r['agent_cpu']:.2f} | {r['agent_rss']:.1f} | "
              f"{r['monitor_cpu']:.2f} | {r['monitor_rss']:.1f} | {share} | {disc} |")


if __name__ == "__main__":
    main()
