#!/usr/bin/env python3
"""Scale of a LOST team on this host at real time (time scale 1).

    bench/scale.py [--sizes 10 50 100] [--seconds 60] [--discovery simple server both] [--domain 90]
                   [--security plain secure both] [--profiles FILE] [--participant-profile P] [--hosts H]
                   [--servers K] [--server-period-ms MS]

For each size and discovery mode it starts a lost-monitor, then N lost-agent
processes on office.yaml (robots beyond the scenario's four use the last
robot's body), lets them run for --seconds of wall time, and prints a table:

  agents, discovery   simple (multicast SPDP) or server (`fastdds discovery`, every
                      participant a client)
  agent CPU %, RSS    mean per agent over the run (of one core; VmRSS at the end)
  monitor CPU %, RSS  the same for the monitor
  crumbs              the share of the crumbs the agents sent that reached the monitor's
                      crumbs.csv, counted per agent between the first and the last
                      status the monitor logged of it (once they had discovered each
                      other: a best-effort, volatile topic gives nothing to a reader
                      not yet matched); "all" counts from each agent's start
  discovery s         from the first agent's start until the monitor has heard a
                      status from every agent
  mates s             from the first agent's start until every agent has heard a trail
                      from every other (each agent logs "first trail from X: K
                      team-mates heard")

With --hosts H the agents are spread over H hosts, network namespaces on one
bridge (10.77.0.1 ... on veth pairs, as the multi-host system tests make
them; needs root), with the monitor and the discovery server on one more,
all on the UDP-only profile lost_participant (or the --participant-profile
given, unless it is a loopback-only *_local* one); the namespaces are removed
however the run ends.

With --servers K (server discovery), K servers share the team: server 0
and each other linked to it, agent i a client of server i mod K alone
(dds.discovery_server ';'*k + 'IP:PORT'), the monitor of server 0.
With --server-period-ms, each server runs its discovery routine (the
processing and sending of what it has learnt, and its pings to the other
servers) at that period instead of Fast DDS's 450 ms: in its profile,
discovery_config's clientAnnouncementPeriod, which a server reads as its own.

With --security secure (or both), each run first makes a keystore with
deploy/lost-keys (an enclave per agent and the monitor) and runs the team
with DDS Security on; `both` runs plain and secure side by side, each size
and mode the two at once on two domains, so that they share the machine alike.

Run from the source tree after `make build`.
"""
import argparse
import csv
import datetime
import os
import re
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


def write_agent_config(path, name, index, team, domain, time_scale, epoch, profile, dds_extra=""):
    with open(path, "w") as f:
        f.write(f"name: {name}\nteam: {team}\ndomain: {domain}\n"
                f"driver: {{kind: sim, scenario: {SCENARIO}, robot: {BODIES[min(index, 3)]}, time_scale: {time_scale}, "
                f"epoch: {epoch:.3f}}}\n"
                f"dds: {{profiles: {PROFILES}, participant_profile: {profile}{dds_extra}}}\nlog: {{level: info}}\n")


def stop_all(procs):
    """SIGTERM to each, then up to 20 s for each to end, else SIGKILL."""
    for p in procs:
        p.send_signal(signal.SIGTERM)
    for p in procs:
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            p.kill()


class Hosts:
    """Hosts 1..count as network namespaces on one bridge, eth0 = 10.77.0.i/24 each."""

    def __init__(self, count):
        self.prefix = f"lost-scale-{os.getpid()}"
        self.made = []
        try:
            self._ns("sw")
            self._ip("sw", "link", "add", "br0", "type", "bridge")
            self._ip("sw", "link", "set", "br0", "type", "bridge", "mcast_snooping", "0")
            self._ip("sw", "link", "set", "br0", "up")
            for h in range(1, count + 1):
                self._ns(f"h{h}")
                self._ip("sw", "link", "add", f"p{h}", "type", "veth", "peer", "name", "eth0", "netns", f"{self.prefix}-h{h}")
                self._ip("sw", "link", "set", f"p{h}", "master", "br0", "up")
                self._ip(f"h{h}", "addr", "add", f"{self.address(h)}/24", "dev", "eth0")
                self._ip(f"h{h}", "link", "set", "eth0", "up")
                self._ip(f"h{h}", "link", "set", "lo", "up")
                self._ip(f"h{h}", "route", "add", "224.0.0.0/4", "dev", "eth0")   # discovery multicast
        except Exception:
            self.close()
            raise

    def _ns(self, name):
        subprocess.run(["ip", "netns", "add", f"{self.prefix}-{name}"], check=True)
        self.made.append(f"{self.prefix}-{name}")

    def _ip(self, ns, *args):
        subprocess.run(["ip", "-n", f"{self.prefix}-{ns}", *args], check=True)

    @staticmethod
    def address(h):
        return f"10.77.0.{h}"

    def on(self, h):
        """The command prefix that runs a program on host h."""
        return ["ip", "netns", "exec", f"{self.prefix}-h{h}"]

    def close(self):
        for ns in self.made:
            pids = subprocess.run(["ip", "netns", "pids", ns], capture_output=True, text=True).stdout.split()
            for pid in pids:
                try:
                    os.kill(int(pid), signal.SIGKILL)
                except OSError:
                    pass
        for ns in self.made:
            subprocess.run(["ip", "netns", "del", ns], stderr=subprocess.DEVNULL)
        self.made = []


def make_keystore(out, team, domain, names):
    keys = os.path.join(out, "keys")
    tool = os.path.join(ROOT, "deploy", "lost-keys")
    subprocess.run([tool, "init", keys, "--team", team, "--domains", str(domain)], check=True, stdout=subprocess.DEVNULL)
    for name in names:
        subprocess.run([tool, "add", keys, name, "--role", "robot"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([tool, "add", keys, "monitor", "--role", "monitor"], check=True, stdout=subprocess.DEVNULL)
    return keys


def server_xml(out, k, address, ports, period_ms=None):
    """The profile of discovery server k of len(ports): servers 1 and on are
    each linked to server 0 (a star). A full mesh, each server linked to every
    one before it, relayed so much among the servers that 12 agents over 4
    servers had not all heard each other after 15 s."""
    def locator(port):
        return (f"<metatrafficUnicastLocatorList><locator><udpv4><address>{address}</address><port>{port}</port>"
                f"</udpv4></locator></metatrafficUnicastLocatorList>")
    hub = (f'<discoveryServersList><RemoteServer prefix="{server_prefix(0)}">{locator(ports[0])}</RemoteServer>'
           "</discoveryServersList>") if k > 0 else ""   # Fast DDS refuses an empty list
    period = (f"<clientAnnouncementPeriod><sec>{int(period_ms // 1000)}</sec>"
              f"<nanosec>{int(period_ms % 1000) * 1000000}</nanosec></clientAnnouncementPeriod>") if period_ms else ""
    path = os.path.join(out, f"server-{k}.xml")
    with open(path, "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8" ?>\n<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">'
                f'<profiles><participant profile_name="server{k}" is_default_profile="true"><rtps>'
                f"<prefix>{server_prefix(k)}</prefix><builtin><discovery_config><discoveryProtocol>SERVER</discoveryProtocol>"
                f"{hub}{period}</discovery_config>{locator(ports[k])}</builtin>"
                "</rtps></participant></profiles></dds>\n")
    return path


def server_prefix(k):
    """The GUID prefix `fastdds discovery -i k` gives its server."""
    return f"44.53.{k:02x}.5f.45.50.52.4f.53.49.4d.41"


def start(n, mode, domain, work, secure, hosts=None, host_count=0, servers=1, server_period_ms=None):
    """Starts a monitor and n agents (over host_count hosts of `hosts`, else on
    this host's loopback), and with mode server `servers` discovery servers;
    returns what finish() needs."""
    security = "secure" if secure else "plain"
    out = os.path.join(work, f"{mode}-{security}-{n}")
    os.makedirs(out)
    # The monitor and the server: on the host after the agents' hosts, or here.
    home = hosts.on(host_count + 1) if hosts else []
    address = Hosts.address(host_count + 1) if hosts else "127.0.0.1"
    profile = "lost_participant" if hosts and "_local" in PROFILE else PROFILE
    server = []
    ds_args = []
    agent_servers = [""] * n
    if mode == "server":
        ports = [11811 + domain + 256 * k for k in range(servers)]
        server = [subprocess.Popen(home + ["fastdds", "discovery", "-i", str(k), "-l", address, "-p", str(port)]
                                   + (["-x", server_xml(out, k, address, ports, server_period_ms)]
                                      if servers > 1 or server_period_ms else []),
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
                  for k, port in enumerate(ports)]
        time.sleep(1.0)
        # Agent i is a client of server i mod K alone, the monitor of server 0.
        ds_args = ["--discovery-server", f"{address}:{ports[0]}"]
        agent_servers = [f", discovery_server: '{';' * (i % servers)}{address}:{ports[i % servers]}'" for i in range(n)]
    team = f"scale-{mode}-{security}-{n}"
    names = robot_names(n)
    keys = make_keystore(out, team, domain, names) if secure else None
    sec_args = ["--keystore", keys] if keys else []
    sec_key = f", security: {{keystore: {keys}}}" if keys else ""
    monitor = subprocess.Popen(home + [os.path.join(BIN, "lost-monitor"), "--domain", str(domain), "--team", team,
                                       "--profiles", PROFILES, "--participant-profile", profile, "--out",
                                       os.path.join(out, "monitor"), "--no-console", "--log-level", "warn"]
                               + ds_args + sec_args, stderr=subprocess.DEVNULL)
    time.sleep(0.5)
    epoch = time.time()
    agents = []
    started = time.time()
    for i, name in enumerate(names):
        cfg = os.path.join(out, f"{name}.yaml")
        write_agent_config(cfg, name, i, team, domain, 1, epoch, profile, agent_servers[i] + sec_key)
        where = hosts.on(1 + i % host_count) if hosts else []
        with open(os.path.join(out, f"{name}.log"), "w") as log:
            agents.append(subprocess.Popen(where + [os.path.join(BIN, "lost-agent"), "--config", cfg], stderr=log))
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

    first, last, first_heard = {}, {}, {}
    with open(os.path.join(out, "monitor", "status.csv")) as f:
        for row in csv.DictReader(f):
            stamp_sent = (float(row["stamp_s"]), int(row["trails_sent"]))
            first.setdefault(row["robot"], stamp_sent)
            last[row["robot"]] = stamp_sent
            first_heard.setdefault(row["robot"], float(row["recv_s"]))
    # A crumb counts when it left before the sender's last logged status; in
    # the steady share, also after its first.
    received = received_all = 0
    with open(os.path.join(out, "monitor", "crumbs.csv")) as f:
        for row in csv.DictReader(f):
            robot, stamp = row["robot"], float(row["stamp_s"])
            if robot in last and stamp <= last[robot][0]:
                received_all += 1
                received += stamp > first[robot][0]
    sent_all = sum(v[1] for v in last.values())
    sent = sum(last[r][1] - first[r][1] for r in last)
    heard_all = max(first_heard.values()) - started if len(first_heard) == n else None
    if len(first_heard) < n:
        names = {os.path.basename(c)[:-5] for c in os.listdir(out) if c.endswith(".yaml")}
        print(f"scale: the monitor never heard {sorted(names - set(first_heard))}", file=sys.stderr)
    # A team of one has nobody to hear: done at its start.
    mates_at = [heard_everyone_at(os.path.join(out, f"{name}.log"), n - 1) if n > 1 else started for name in robot_names(n)]
    mates_done = [t for t in mates_at if t is not None]
    agent_cpu = sum(cpu[p.pid] for p in agents) / n
    agent_rss = sum(rss[p.pid] for p in agents) / n
    return {
        "agents": n, "mode": mode, "security": r["security"], "agent_cpu": agent_cpu, "agent_rss": agent_rss,
        "monitor_cpu": cpu[monitor.pid], "monitor_rss": rss[monitor.pid],
        "share": received / sent if sent else None, "share_all": received_all / sent_all if sent_all else None,
        "heard": len(first_heard), "discovery": heard_all,
        "mates": max(mates_done) - started if len(mates_done) == n else None, "mates_done": len(mates_done),
    }


MATES = re.compile(r"^\[(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3})\] .* first trail from \S+: (\d+) team-mates heard")


def heard_everyone_at(log, mates):
    """The wall time (s since the epoch) an agent's log says it heard its `mates`-th team-mate; None: never."""
    with open(log, errors="replace") as f:
        for line in f:
            m = MATES.match(line)
            if m and int(m.group(2)) >= mates:
                return datetime.datetime.strptime(m.group(1), "%Y-%m-%d %H:%M:%S.%f").timestamp()
    return None


def main():
    global PROFILES, PROFILE
    p = argparse.ArgumentParser()
    p.add_argument("--sizes", type=int, nargs="+", default=[10, 50, 100])
    p.add_argument("--seconds", type=float, default=60.0)
    p.add_argument("--discovery", choices=["simple", "server", "both"], default="both")
    p.add_argument("--domain", type=int, default=90)
    p.add_argument("--security", choices=["plain", "secure", "both"], default="plain")
    p.add_argument("--keep", action="store_true", help="keep the run folders")
    p.add_argument("--profiles", default=PROFILES, help="the DDS profiles file every process reads (to try other QoS)")
    p.add_argument("--participant-profile", default=PROFILE,
                   help="the participant profile on this host's loopback (with --hosts: lost_participant)")
    p.add_argument("--hosts", type=int, default=0, help="spread the agents over this many network-namespace hosts")
    p.add_argument("--servers", type=int, default=1,
                   help="with server discovery: this many linked servers, agent i a client of server i mod K")
    p.add_argument("--server-period-ms", type=int, default=None,
                   help="with server discovery: each server's routine period (Fast DDS's default 450 ms)")
    args = p.parse_args()
    if args.server_period_ms is not None and not 1 <= args.server_period_ms <= 60000:
        sys.exit("scale: --server-period-ms: 1 to 60000")
    if args.servers < 1 or args.servers > 16:
        sys.exit("scale: --servers: 1 to 16")
    if args.hosts < 0 or args.hosts > 200:
        sys.exit("scale: --hosts: 0 (this host's loopback) to 200")
    PROFILES = os.path.realpath(args.profiles)
    PROFILE = args.participant_profile
    modes = ["simple", "server"] if args.discovery == "both" else [args.discovery]
    securities = [False, True] if args.security == "both" else [args.security == "secure"]
    work = tempfile.mkdtemp(prefix="lost-scale-")
    rows = []
    hosts = None
    try:
        if args.hosts:
            hosts = Hosts(args.hosts + 1)
        for mode in modes:
            for n in args.sizes:
                kinds = " and ".join("secure" if s else "plain" for s in securities)
                where = f" over {args.hosts} hosts" if args.hosts else ""
                print(f"scale: {n} agents{where}, {mode} discovery, {kinds}, {args.seconds:g} s ...", file=sys.stderr, flush=True)
                runs = [start(n, mode, args.domain + k, work, secure, hosts, args.hosts, args.servers,
                              args.server_period_ms)
                        for k, secure in enumerate(securities)]
                time.sleep(args.seconds)
                rows += [finish(r) for r in runs]
    finally:
        if hosts:
            hosts.close()
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    print("| agents | discovery | security | agent CPU % | agent RSS MB | monitor CPU % | monitor RSS MB | crumbs to monitor "
          "| all crumbs | discovery s | mates s |")
    print("|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    pct = lambda v: f"{100 * v:.2f}%" if v is not None else "-"
    for r in rows:
        disc = f"{r['discovery']:.1f}" if r["discovery"] is not None else f"{r['heard']}/{r['agents']} heard"
        mates = f"{r['mates']:.1f}" if r["mates"] is not None else f"{r['mates_done']}/{r['agents']} heard all"
        print(f"| {r['agents']} | {r['mode']} | {r['security']} | {r['agent_cpu']:.2f} | {r['agent_rss']:.1f} | "
              f"{r['monitor_cpu']:.2f} | {r['monitor_rss']:.1f} | {pct(r['share'])} | {pct(r['share_all'])} | {disc} | {mates} |")


if __name__ == "__main__":
    main()
