#!/usr/bin/env python3
"""Two world-suite runs compared pairwise, by world, seed and condition: the
table a change to the Agent or the controller is judged by
(docs/experiments.md, "How a rule is judged").

    bench/suite_compare.py A/results.csv B/results.csv

Per family and condition: runs paired, mean trips and hour-3 efficiency of
A and B, how many runs B made fewer trips in ("worse"), and the paired
difference's standard error ("se", trips) and its ratio to it ("t"): a
family loses by more than noise when t is below -2. Runs in only one of
the two files are left out and counted on stderr.
"""
import csv
import math
import sys


def load(path):
    with open(path, newline="") as f:
        return {(r["world"], int(r["seed"]), r["condition"]): r for r in csv.DictReader(f)}


def paired_se(rows, a, b):
    """The standard error of the mean difference in trips, B - A, and the
    mean over it; None where fewer than two runs or no spread."""
    diffs = [int(b[k]["trips"]) - int(a[k]["trips"]) for k in rows]
    if len(diffs) < 2:
        return None, None
    m = sum(diffs) / len(diffs)
    sd = math.sqrt(sum((d - m) ** 2 for d in diffs) / (len(diffs) - 1))
    se = sd / math.sqrt(len(diffs))
    return se, (m / se if se > 0 else None)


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
    print("%-14s %-8s %3s %8s %8s %8s %8s %5s %6s %6s" % (
        "family", "cond", "n", "trips_a", "trips_b", "h3_a", "h3_b", "worse", "se", "t"))
    for group in sorted({family(k[0]) for k in keys}) + ["all"]:
        for c in conditions:
            rows = [k for k in keys if k[2] == c and (group == "all" or family(k[0]) == group)]
            if not rows:
                continue
            mean = lambda d, f: sum(float(d[k][f]) for k in rows) / len(rows)
            worse = sum(1 for k in rows if int(b[k]["trips"]) < int(a[k]["trips"]))
            se, t = paired_se(rows, a, b)
            print("%-14s %-8s %3d %8.1f %8.1f %7.1f%% %7.1f%% %5d %6s %6s" % (
                group, c, len(rows), mean(a, "trips"), mean(b, "trips"), 100 * mean(a, "hour3_eff"),
                100 * mean(b, "hour3_eff"), worse, "-" if se is None else "%.2f" % se,
                "-" if t is None else "%+.2f" % t))


if __name__ == "__main__":
    main()
