#!/usr/bin/python3
"""Summarise the per-collision rows of bench/settle_study (study a).

Reads the per-seed row files DIR/rows_<kind>_N<N>_M<M>_seed<S>.md written by
settle_study and prints, per kind of run (fixed_N10_M1, fixed_N20_M5,
from96_N100_M1, ...) and over all of them: collisions, how many the settle
criterion stopped early, the distribution of the largest non-rigid
displacement between the settle point and the full 5e-4 s (in r0), the
collisions whose contact set still changed, and the step saving.

  scripts/settle_summary.py results/validation/settle_study_c0.03
"""
import glob
import os
import re
import sys

import numpy as np


def read_rows(path):
    rows = []
    with open(path) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) != 11 or not cells[0].isdigit():
                continue
            rows.append({"seed": int(cells[0]), "collision": int(cells[1]), "n": int(cells[2]),
                         "t_settle": float(cells[4]), "steps_settle": int(cells[5]), "steps_fixed": int(cells[6]),
                         "disp": float(cells[8]), "made": int(cells[9]), "broken": int(cells[10])})
    return rows


def summary(name, rows):
    d = np.array([r["disp"] for r in rows])
    early = sum(1 for r in rows if r["steps_settle"] < r["steps_fixed"])
    changed = sum(1 for r in rows if r["made"] + r["broken"] > 0)
    made = sum(r["made"] for r in rows)
    broken = sum(r["broken"] for r in rows)
    saving = sum(r["steps_fixed"] for r in rows) / max(1, sum(r["steps_settle"] for r in rows))
    n_lo, n_hi = min(r["n"] for r in rows), max(r["n"] for r in rows)
    return (f"| {name} | {n_lo}-{n_hi} | {len(rows)} | {early} | {np.median(d):.1e} | {np.percentile(d, 90):.1e} | "
            f"{d.max():.1e} | {np.mean(d > 0.01):.3f} | {np.mean(d > 0.1):.3f} | {changed} ({changed / len(rows):.3f}) | "
            f"{made} / {broken} | {saving:.0f}x |")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    groups = {}
    for path in sorted(glob.glob(os.path.join(sys.argv[1], "rows_*_seed*.md"))):
        m = re.match(r"rows_(.+)_seed\d+\.md$", os.path.basename(path))
        groups.setdefault(m.group(1), []).extend(read_rows(path))
    print("| runs | N after | collisions | stopped early | displacement median [r0] | 90th pct | max | "
          "fraction > 0.01 r0 | fraction > 0.1 r0 | collisions with contacts changed | contacts made / broken | "
          "steps saved (fixed / settle) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    every = []
    for name, rows in groups.items():
        if rows:
            print(summary(name, rows))
            every += rows
    if every:
        print(summary("**all**", every))


if __name__ == "__main__":
    main()
