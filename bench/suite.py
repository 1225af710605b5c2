#!/usr/bin/env python3
"""The world-suite benchmark: lost-sim over the suite's worlds x seeds x
conditions, two runs at a time, and one table per world family.

    bench/suite.py [--seeds N] [--first-seed S] [--conditions LIST] [--worlds NAME,...] [--duration D]
                   [--jobs J] [--out DIR] [--sim PATH] [--set SECTION.KEY=VALUE ...]

Worlds come from deploy/worlds/make_worlds.py (the suite in
deploy/worlds/suite.txt unless --worlds names FAMILY-SEED worlds), generated
into OUT/worlds. Conditions (default paper,drift0,none):
  paper     the scenarios' drifts (the paper's 0.35 to 2 deg/min), optimistic
  drift0    every drift 0, optimistic
  pess0     every drift 0, pessimistic
  pess      the scenarios' drifts, pessimistic
  drift10   every drift 10 deg/min, optimistic
  none      every drift 0, policy none (no frame correction: the base behaviour)
--set passes lost-sim's --set to every run (a parameter to try on the whole
suite, e.g. --set lost.decay_s=720). Per run it reads summary.json and trips.csv and reports trips, the hour-3
efficiency (optimal trip over mean trip duration, trips ending in the run's
last hour), idle robots (robots with no trip ending in the last hour), the
first trip's time and stuck robot-seconds (spells of 10 min or more in which a
robot stayed within 1.5 m, from crumbs.csv's true positions). Every run's row goes to OUT/results.csv, so two builds can
be compared pairwise by world and seed. Progress goes to stderr.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONDITIONS = {
    "paper": [],
    "drift0": ["--drift", "0"],
    "pess0": ["--drift", "0", "--policy", "pessimistic"],
    "pess": ["--policy", "pessimistic"],
    "drift10": ["--drift", "10"],
    "none": ["--drift", "0", "--policy", "none"],
}


def seconds(text):
    units = {"s": 1, "min": 60, "m": 60, "h": 3600}
    for u in sorted(units, key=len, reverse=True):
        if text.endswith(u) and text[:-len(u)].replace(".", "", 1).isdigit():
            return float(text[:-len(u)]) * units[u]
    if text.replace(".", "", 1).isdigit():
        return float(text)
    raise argparse.ArgumentTypeError("'%s' is not a duration (90s, 20min, 3h)" % text)


STUCK_WINDOW_S, STUCK_RADIUS_M = 600.0, 1.5


def stuck_seconds(crumbs_csv, duration):
    """Robot-seconds in spells of STUCK_WINDOW_S or more in which a robot's
    true position stayed within STUCK_RADIUS_M of where the spell began: robots
    that stopped for good, or turn on the spot. A robot that does not move
    lays no crumb, so its last crumb holds until the run's end."""
    tracks = {}
    with open(crumbs_csv, newline="") as f:
        for row in csv.DictReader(f):
            tracks.setdefault(row["robot"], []).append((float(row["t"]), float(row["true_x"]), float(row["true_y"])))
    total = 0.0
    for points in tracks.values():
        points.append((duration, points[-1][1], points[-1][2]))
        k = 0
        while k < len(points):
            t0, x0, y0 = points[k]
            m = k
            while m + 1 < len(points) and (points[m + 1][1] - x0) ** 2 + (points[m + 1][2] - y0) ** 2 <= STUCK_RADIUS_M ** 2:
                m += 1
            if points[m][0] - t0 >= STUCK_WINDOW_S:
                total += points[m][0] - t0
                k = m + 1
            else:
                k += 1
    return total


def run_one(sim, scenario, seed, condition, duration, out, settings):
    cmd = [sim, "--scenario", scenario, "--seed", str(seed), "--duration", "%gs" % duration, "--out", out,
           "--no-progress", "--threads", "1", "--no-html"] + CONDITIONS[condition] + [a for s in settings for a in ("--set", s)]
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), done.returncode, done.stderr.strip()[-300:]))
    summary = json.load(open(os.path.join(out, "summary.json")))
    last_hour = max(duration - 3600.0, 0.0)
    late, robots_late = [], set()
    with open(os.path.join(out, "trips.csv")) as f:
        for row in csv.DictReader(f):
            if float(row["end_s"]) > last_hour:
                late.append(float(row["duration_s"]))
                robots_late.add(row["robot"])
    optimal = summary["optimal_trip_s"]
    return {
        "trips": summary["total_trips"],
        "hour3_eff": (optimal * len(late) / sum(late)) if late and optimal else 0.0,
        "idle": summary["robots"] - len(robots_late),
        "first_trip_s": summary["first_trip_s"] if summary["first_trip_s"] is not None else duration,
        "wall_s": summary["wall_seconds"],
        "stuck_s": stuck_seconds(os.path.join(out, "crumbs.csv"), duration),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=4, help="N seeds per world (default 4)")
    ap.add_argument("--first-seed", type=int, default=1, help="the first of them (default 1): held-out seeds")
    ap.add_argument("--conditions", default="paper,drift0,none", help="comma-separated, of " + ",".join(CONDITIONS))
    ap.add_argument("--worlds", default="", help="FAMILY-SEED,... instead of the suite")
    ap.add_argument("--duration", type=seconds, default=seconds("3h"), help="simulated time per run (default 3h)")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    ap.add_argument("--out", help="folder for worlds, runs and results.csv (default: a temporary one)")
    ap.add_argument("--sim", default=os.path.join(ROOT, "build", "bin", "lost-sim"))
    ap.add_argument("--set", dest="settings", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="lost-sim --set for every run (repeatable)")
    args = ap.parse_args()
    conditions = [c for c in args.conditions.split(",") if c]
    bad = [c for c in conditions if c not in CONDITIONS]
    if bad or not conditions:
        ap.error("--conditions: '%s' is not one of %s" % (",".join(bad), ",".join(CONDITIONS)))
    if not 1 <= args.seeds <= 1000 or not 1 <= args.first_seed <= 100000 or not 1 <= args.jobs <= 64:
        ap.error("--seeds must be 1-1000, --first-seed 1-100000 and --jobs 1-64")
    if not os.access(args.sim, os.X_OK):
        ap.error("no lost-sim at %s (make build, or --sim PATH)" % args.sim)
    out = args.out or tempfile.mkdtemp(prefix="lost-suite-")
    worlds_dir = os.path.join(out, "worlds")
    gen = [sys.executable, os.path.join(ROOT, "deploy", "worlds", "make_worlds.py"), "--out", worlds_dir]
    gen += [w for w in args.worlds.split(",") if w]
    listing = subprocess.run(gen, check=True, stdout=subprocess.PIPE, text=True).stdout.split("\n")
    worlds = [line.split()[0] for line in listing if line.strip()]

    seeds = range(args.first_seed, args.first_seed + args.seeds)
    jobs = [(w, s, c) for w in worlds for s in seeds for c in conditions]
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(run_one, args.sim, os.path.join(worlds_dir, "scenarios", w + ".yaml"), s, c,
                               args.duration, os.path.join(out, "runs", "%s.%d.%s" % (w, s, c)),
                               args.settings): (w, s, c)
                   for w, s, c in jobs}
        for k, fut in enumerate(concurrent.futures.as_completed(futures), 1):
            key = futures[fut]
            results[key] = fut.result()
            print("[%d/%d] %s seed %d %s: %d trips, hour-3 %.1f%%" % (k, len(jobs), key[0], key[1], key[2],
                  results[key]["trips"], 100 * results[key]["hour3_eff"]), file=sys.stderr, flush=True)

    with open(os.path.join(out, "results.csv"), "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["world", "seed", "condition", "trips", "hour3_eff", "idle", "first_trip_s", "wall_s", "stuck_s"])
        for (w, s, c) in jobs:
            r = results[(w, s, c)]
            wr.writerow([w, s, c, r["trips"], "%.4f" % r["hour3_eff"], r["idle"], "%.1f" % r["first_trip_s"],
                         "%.2f" % r["wall_s"], "%.0f" % r["stuck_s"]])

    family = lambda w: w.rpartition("-")[0]
    families = sorted({family(w) for w in worlds})
    mean = lambda xs: sum(xs) / len(xs) if xs else 0.0
    print("world suite: %d worlds, seeds %d-%d, %g s each; means per run" % (len(worlds), seeds[0], seeds[-1], args.duration))
    print("%-14s %-8s %8s %9s %9s %8s %8s %8s" % ("family", "cond", "trips", "hour3", "worst", "idle", "first_s", "stuck_s"))
    for group in families + ["all"]:
        for c in conditions:
            rows = [results[(w, s, c)] for w in worlds for s in seeds
                    if group == "all" or family(w) == group]
            # "worst" is the worst world's mean hour-3 efficiency in the group.
            per_world = {}
            for w in worlds:
                if group == "all" or family(w) == group:
                    per_world[w] = mean([results[(w, s, c)]["hour3_eff"] for s in seeds])
            print("%-14s %-8s %8.1f %8.1f%% %8.1f%% %8.2f %8.0f %8.0f" % (
                group, c, mean([r["trips"] for r in rows]), 100 * mean([r["hour3_eff"] for r in rows]),
                100 * min(per_world.values()), mean([r["idle"] for r in rows]),
                mean([r["first_trip_s"] for r in rows]), mean([r["stuck_s"] for r in rows])))
    print("results: %s" % os.path.join(out, "results.csv"))


if __name__ == "__main__":
    main()
