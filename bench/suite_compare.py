#!/usr/bin/env python3
"""Two world-suite runs compared pairwise, by world, seed and condition: the
table a change to the Agent or the controller is judged by
(docs/experiments.md, "How a rule is judged").

    bench/suite_compare.py A/results.csv B/results.csv

Per family and condition: runs paired, mean trips and hour-3 efficiency of
A and B, and how many runs B made fewer trips in ("worse"). Runs in only one
of the two files are left out and counted on stderr.
"""
import csv
import sys


def load(path):
    with open(path, newline="") as f:
        return {(r["world"], int(r["seed"]), r["condition"]): r for r in csv.DictReader(f)}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__.strip().splitlines()[-1].strip())
    a, b = load(sys.argv[1]), load(sys.argv[2])
    keys = sorted(set(a) & set(b))
    unpaired = len(set(a) ^ set(b))
    if unpaired:
        print("suite_compare: %d runs are in one file only, left out" % unpaired, file=sys.stderr)
    if not keys:
        sys.exit("suite_compare: no run is in both files")
    family = lambda world: world.rpartition("-")[0]
    conditions = sorted({k[2] for k in keys})
    print("%-14s %-8s %3s %8s %8s %8s %8s %5s" % ("family", "cond", "n", "trips_a", "trips_b", "h3_a", "h3_b", "worse"))
    for group in sorted({family(k[0]) for k in keys}) + ["all"]:
        for c in conditions:
            rows = [k for k in keys if k[2] == c and (group == "all" or family(k[0]) == group)]
            if not rows:
                continue
            mean = lambda d, f: sum(float(d[k][f]) for k in rows) / len(rows)
            worse = sum(1 for k in rows if int(b[k]["trips"]) < int(a[k]["trips"]))
            print("%-14s %-8s %3d %8.1f %8.1f %7.1f%% %7.1f%% %5d" % (
                group, c, len(rows), mean(a, "trips"), mean(b, "trips"), 100 * mean(a, "hour3_eff"),
                100 * mean(b, "hour3_eff"), worse))


if __name__ == "__main__":
    main()
