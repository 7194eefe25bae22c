#!/usr/bin/env python3
"""Compares two flapwing history CSVs row by row (by step) on every column but the wall time:
relative difference max |a - b| / max(|a|, |b|) <= tol. Usage: A B TOL [STEP_MIN]."""
import csv
import sys


def rows(path):
    with open(path, newline="") as f:
        return {int(r["step"]): r for r in csv.DictReader(f)}


a, b = rows(sys.argv[1]), rows(sys.argv[2])
tol = float(sys.argv[3])
first = int(sys.argv[4]) if len(sys.argv) > 4 else 1
steps = sorted(s for s in b if s >= first)
if not steps or any(s not in a for s in steps):
    sys.exit(f"FAILED: steps {steps} of {sys.argv[2]} are not all in {sys.argv[1]}")
worst = (0.0, None, None)
for s in steps:
    for key, va in a[s].items():
        if key == "wall_time_s":
            continue
        x, y = float(va), float(b[s][key])
        d = abs(x - y) / max(abs(x), abs(y), 1e-300)
        if d > worst[0]:
            worst = (d, s, key)
print(f"compared steps {steps[0]}..{steps[-1]}: max relative difference {worst[0]:.3e}"
      f" (step {worst[1]}, {worst[2]})")
sys.exit(0 if worst[0] <= tol else 1)
