#!/usr/bin/env python3
"""deploy/lost-team's parse_duration against the cases every tool shares
(test/data/durations.txt; test_core checks core::parse_duration on them).
Usage: duration_grammar.py LOST_TEAM DURATIONS_TXT"""
import importlib.machinery
import importlib.util
import sys

loader = importlib.machinery.SourceFileLoader("lost_team", sys.argv[1])
spec = importlib.util.spec_from_loader("lost_team", loader)
lost_team = importlib.util.module_from_spec(spec)
loader.exec_module(lost_team)
fails = cases = 0
for line in open(sys.argv[2], encoding="utf-8"):
    if line.startswith("#") or not line.strip("\n"):
        continue
    text, want = line.rstrip("\n").split("\t")
    cases += 1
    try:
        got = lost_team.parse_duration(text)
    except Exception:  # argparse.ArgumentTypeError: refused
        got = "error"
    if (want == "error") != (got == "error") or (want != "error" and abs(float(want) - got) > 1e-9):
        print(f"FAIL - '{text}': want {want}, got {got}")
        fails += 1
print(f"{cases - fails} of {cases} durations as the shared grammar says")
sys.exit(1 if fails else 0)
