#!/usr/bin/env python3
"""How the web console's page copes with a large run: lost-sim writes
report.html for each team size, and headless Chromium (over the DevTools
protocol, test/system/browser.py) loads it and drags its time slider.

  bench/report_page.py [--robots 4,100] [--duration 3h] [--scenario deploy/scenarios/campus.yaml]
                       [--synthetic 100] [--bin build/bin] [--out DIR] [--page FILE ...]

Prints one row per page: its size, the time from navigation to the first
drawn page (parse, script and the first render: the load event), the time of
one redraw as the slider moves (20 positions over the run, each from the
input event to the next painted frame: median and max),
and the JavaScript heap. --page measures pages that exist already (e.g. from
lost-monitor report --html) instead of running lost-sim (so does --robots "").
--synthetic N adds
the worst case for the map: a monitor's 3 h log of N robots that all shuttle
home and source from the start, each in its own turned frame, with a status
every 10 s and a crumb every 4 s, reported by lost-monitor report --html.
"""
import argparse
import math
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "test", "system"))
from browser import Chromium, console_errors  # noqa: E402

# 20 slider positions from the start to the end. Each is timed from the input
# event to the frame after it has been painted: the script, style, layout and paint.
DRAG = """(async () => {
  const s = document.getElementById("slider"), times = [];
  const painted = () => new Promise((done) => requestAnimationFrame(() => setTimeout(done, 0)));
  await painted();
  for (let i = 0; i < 20; i++) {
    s.value = String(Math.round(i * Number(s.max) / 19));
    const t0 = performance.now();
    s.dispatchEvent(new Event("input"));
    await painted();
    times.push(performance.now() - t0);
  }
  return times;
})()"""


def measure(browser, session, path):
    browser.events.clear()
    browser.call("Page.navigate", {"url": "file://" + os.path.abspath(path)}, session=session)
    end = time.time() + 120
    load_ms = None
    while time.time() < end:
        r = browser.call("Runtime.evaluate", {"expression": "performance.timing.loadEventEnd > 0 ? "
                                              "performance.timing.loadEventEnd - performance.timing.navigationStart : 0",
                                              "returnByValue": True}, session=session, timeout=120)
        if r.get("result", {}).get("value"):
            load_ms = r["result"]["value"]
            break
        time.sleep(0.2)
    if load_ms is None:
        raise RuntimeError(f"{path}: the page did not load in 120 s")
    drag = browser.call("Runtime.evaluate", {"expression": DRAG, "returnByValue": True, "awaitPromise": True},
                        session=session, timeout=120)
    times = drag["result"]["value"]
    browser.call("HeapProfiler.collectGarbage", session=session)
    heap = browser.call("Runtime.getHeapUsage", session=session)["usedSize"]
    crumbs = browser.call("Runtime.evaluate", {"expression": "document.getElementById('map').dataset.crumbs",
                                               "returnByValue": True}, session=session)["result"]["value"]
    return {"load_s": load_ms / 1000.0, "median_ms": statistics.median(times), "max_ms": max(times),
            "heap_mb": heap / 1e6, "crumbs": crumbs, "errors": console_errors(browser.events)}


def synthetic_log(folder, robots, hours=3.0):
    """A monitor's logs (trips.csv, status.csv, crumbs.csv) of robots that all know both Places from the start."""
    os.makedirs(folder, exist_ok=True)
    route, speed = 40.0, 0.25   # metres between home and source, m/s: a trip of 160 s
    end = int(hours * 3600)
    with open(os.path.join(folder, "trips.csv"), "w") as trips, \
         open(os.path.join(folder, "status.csv"), "w") as status, \
         open(os.path.join(folder, "crumbs.csv"), "w") as crumbs:
        trips.write("robot,index,from,to,start_s,end_s,duration_s,distance_m\n")
        status.write("robot,recv_s,stamp_s,state,goal,last_event,last_event_s,trips,distance_m,trails_sent,rejected,places\n")
        crumbs.write("robot,recv_s,stamp_s,event,d,x,y\n")
        trip_s = route / speed
        for i in range(robots):
            name = f"r{i + 1:03d}"
            turn = math.radians(7.0 * i)   # its frame against the world's
            own = lambda x, y: (x * math.cos(turn) + y * math.sin(turn), -x * math.sin(turn) + y * math.cos(turn))
            places = "home {:.3f} {:.3f};source {:.3f} {:.3f}".format(*own(0.0, 0.0), *own(route, 0.0))
            offset = 0.5 * (i % 8)   # side by side in the corridor
            def at(t):
                leg, along = divmod(t, trip_s)
                x = speed * along if int(leg) % 2 == 0 else route - speed * along
                return own(x, offset)
            n = 0
            for t in range(0, end + 1):
                leg = int(t // trip_s)
                goal, last = ("source", "home") if leg % 2 == 0 else ("home", "source")
                if t % 10 == 0:
                    x, y = at(t)
                    status.write(f"{name},{t}.0,{t}.00,follow,{goal},{last},{leg * trip_s:.2f},{leg},{speed * t:.2f},"
                                 f"{t // 4},0,{places}\n")
                if t % 4 == 0:
                    x, y = at(t)
                    crumbs.write(f"{name},{t}.0,{t}.0,{last},{t - leg * trip_s:.1f},{x:.3f},{y:.3f}\n")
                if t > 0 and t % int(trip_s) == 0:   # the leg before this one ended: home to source on even legs
                    start, to = ("home", "source") if (leg - 1) % 2 == 0 else ("source", "home")
                    trips.write(f"{name},{n},{start},{to},{t - trip_s:.1f},{t:.1f},{trip_s:.1f},{route:.2f}\n")
                    n += 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--robots", default="4,100")
    ap.add_argument("--duration", default="3h")
    ap.add_argument("--scenario", default=os.path.join(ROOT, "deploy", "scenarios", "campus.yaml"))
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin"))
    ap.add_argument("--out", default="/tmp/lost-report-bench")
    ap.add_argument("--page", nargs="*", default=[])
    ap.add_argument("--synthetic", type=int, default=0, help="robots in a synthetic 3 h monitor log (0: none)")
    args = ap.parse_args()

    pages = [(p, "-") for p in args.page]
    if args.synthetic:
        folder = os.path.join(args.out, f"synthetic{args.synthetic}")
        synthetic_log(folder, args.synthetic)
        page = os.path.join(folder, "report.html")
        subprocess.run([os.path.join(args.bin, "lost-monitor"), "report", folder, "--html", page], check=True,
                       stdout=subprocess.DEVNULL)
        pages.append((page, f"{args.synthetic} (monitor log)"))
    if not args.page:
        for n in [int(x) for x in args.robots.split(",") if x]:
            out = os.path.join(args.out, f"robots{n}")
            print(f"lost-sim: {n} robots, {args.duration} of {os.path.basename(args.scenario)} ...", file=sys.stderr, flush=True)
            t0 = time.time()
            subprocess.run([os.path.join(args.bin, "lost-sim"), "--scenario", args.scenario, "--robots", str(n),
                            "--duration", args.duration, "--out", out, "--no-progress"], check=True,
                           stdout=subprocess.DEVNULL)
            print(f"  {time.time() - t0:.0f} s", file=sys.stderr, flush=True)
            pages.append((os.path.join(out, "report.html"), f"{n} (lost-sim)"))

    browser = Chromium()
    failed = False
    try:
        target = next(t for t in browser.call("Target.getTargets")["targetInfos"] if t["type"] == "page")
        session = browser.call("Target.attachToTarget", {"targetId": target["targetId"], "flatten": True})["sessionId"]
        for domain in ("Runtime.enable", "Log.enable", "Page.enable"):
            browser.call(domain, session=session)
        print("| robots | page MB | load to first drawn s | redraw median ms | redraw max ms | JS heap MB | crumbs drawn at the end |")
        print("|---:|---:|---:|---:|---:|---:|---:|")
        for path, robots in pages:
            m = measure(browser, session, path)
            print(f"| {robots} | {os.path.getsize(path) / 1e6:.1f} | {m['load_s']:.2f} | {m['median_ms']:.1f} | "
                  f"{m['max_ms']:.1f} | {m['heap_mb']:.0f} | {m['crumbs']} |", flush=True)
            for e in m["errors"]:
                print(f"  {path}: browser console: {e}")
                failed = True
    finally:
        browser.close()
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
