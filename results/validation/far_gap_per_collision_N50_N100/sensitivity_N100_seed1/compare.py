#!/usr/bin/python3
"""The outcomes of collision 100 of N = 100 seed 1 under five settings of the far-force hold (this folder's A-E, see
run.sh), each against C (no hold): the largest sphere displacements after the best-fit rigid motion [r0] and which
spheres, the contacts, the settle time and the collision's CPU time (the sidecar's less the target's).
Usage: compare.py [FOLDER] > table.md"""
import json, os, sys
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "far_gap_per_collision"))
from summary import check_max_displacement, displacements  # noqa: E402  (study e's Kabsch fit, not a copy)

R0 = 1e-5  # cm
HERE = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
TARGET = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "growth_benchmark_runs", "partial",
                      "kinetic", "N100_seed1.txt.json")
SETTINGS = {"A": "far_gap 1.5 (default)", "B": "far_gap 0.5", "C": "far_gap 9 (no hold)", "D": "far_gap 1.0",
            "E": "far_gap 0.5, far_refresh 1e-4"}


check_max_displacement()
with open(TARGET) as f:
    cpu0 = json.load(f)["cpu_time_s"]
pos = {v: np.loadtxt(os.path.join(HERE, f"{v}_N100_seed1.txt"))[:, :3] for v in SETTINGS}
print("| run | setting | largest displacement from C [r0] (sphere) | 2nd (sphere) | contacts | settle time [s] "
      "| steps | CPU [s] |")
print("|---|---|---|---|---|---|---|---|")
for v, label in SETTINGS.items():
    with open(os.path.join(HERE, f"{v}_N100_seed1.txt.json")) as f:
        j = json.load(f)
    c = j["collisions"][-1]
    d = displacements(pos["C"], pos[v]) / R0
    i = np.argsort(d)[::-1]
    print(f"| {v} | {label} | {d[i[0]]:.4f} ({i[0]}) | {d[i[1]]:.4f} ({i[1]}) | {c['contacts']} "
          f"| {c['simulated_time_s']:.3e} | {c['steps']:.3e} | {j['cpu_time_s'] - cpu0:.0f} |")
