#!/usr/bin/python3
"""What set each collision's time step in a monomer growth.

The reference rule (SPEC 3) with the per-collision stiffness rule (SPEC 2),
when k_in dominates k_eff (it does for these growths), gives

    dt = c sqrt(m_min / k_in),  k_in = kappa (4 pi rho / 3) r_max v_eff^2 / dmax^2,

so dt * v_eff = (c dmax / sqrt(kappa)) r_min^(3/2) / r_max^(1/2) for one
density, r_min and r_max over the spheres in motion: the smallest and the
largest monomer so far set the time step for the rest of the growth, the
impact speed v_eff = max(v, v_floor) for the one collision. This script reads
an aggregate file (spheres in order of arrival) and its JSON sidecar and
prints, per stretch of collisions with the same r_min and r_max, dt * v_eff,
its ratio to r_min^(3/2) / r_max^(1/2), which the rule says is
c dmax / sqrt(kappa) (from the sidecar's configuration), and the stretch's
mean time step. It exits 1 if a ratio is off by more than 1e-9 (as where the
van der Waals term sets k_eff, or the densities differ).

    scripts/timestep_summary.py results/growth_benchmark_runs/partial/kinetic/N300_seed2.txt.partial
"""
import argparse
import json
import statistics
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("file", help="aggregate file; its sidecar is FILE.json")
    ap.add_argument("--v-floor", type=float, default=None,
                    help="stiffness.v_floor [cm/s]; default: the sidecar's")
    args = ap.parse_args()

    with open(args.file + ".json") as f:
        meta = json.load(f)
    radius = np.loadtxt(args.file, ndmin=2)[:, 3]
    cfg = meta["config"]
    v_floor = args.v_floor if args.v_floor is not None else cfg["stiffness"]["v_floor"]
    expected = cfg["engine"]["c"] * cfg["stiffness"]["dmax"] / cfg["stiffness"]["kappa"] ** 0.5

    rows = []
    for c in meta["collisions"]:
        i = c["index"]  # collision i brings sphere i; spheres 0..i are in motion
        if i + 1 > len(radius):
            sys.exit(f"{args.file}: collision {i} but only {len(radius)} spheres")
        r_min, r_max = radius[: i + 1].min(), radius[: i + 1].max()
        dtv = c["dt_s"] * max(c["speed_cm_s"], v_floor)
        rows.append((i, r_min, r_max, dtv, dtv / (r_min ** 1.5 / r_max ** 0.5), c["dt_s"]))

    print(f"# {args.file}: {len(rows)} collisions, v_floor = {v_floor} cm/s, "
          f"c dmax / sqrt(kappa) = {expected:.5g}")
    print("# collisions  r_min[cm]  r_max[cm]  dt*v_eff[cm]  ratio[cm^0]  mean dt[s]")
    start = 0
    for k in range(1, len(rows) + 1):
        if k < len(rows) and rows[k][1:3] == rows[start][1:3]:
            continue
        part = rows[start:k]
        dtv = [r[3] for r in part]
        ratio = [r[4] for r in part]
        spread = (max(ratio) - min(ratio)) / statistics.mean(ratio)
        print(f"{part[0][0]:4d}-{part[-1][0]:<4d}  {part[0][1]:.4g}  {part[0][2]:.4g}  "
              f"{statistics.mean(dtv):.4g}  {statistics.mean(ratio):.5g} (spread {spread:.1e})  "
              f"{statistics.mean(r[5] for r in part):.3g}")
        start = k
    worst = max(abs(r[4] / expected - 1.0) for r in rows)
    print(f"# largest relative deviation of the ratio from c dmax / sqrt(kappa): {worst:.1e}")
    if worst > 1e-9:
        sys.exit(1)


if __name__ == "__main__":
    main()
