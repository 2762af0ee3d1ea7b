#!/usr/bin/python3
"""Mean coordination number of two ensembles, counting pairs with d < f (ri + rj)
for several factors f (f = 1: the coordination metric, touching pairs).

Tells whether two ensembles differ in touching contacts or only in how close
their near-contacts are: if they differ at f = 1 but agree at f = 1.01, the
difference is near-contacts (gaps below 1% of the radii sum) that one variant
has closed and the other has not.

    scripts/coordination_by_gap.py --seeds 30 \\
        --a-files 'results/validation/N10_c0.01_vs_c0.03/A_seed{seed:03d}.txt' \\
        --b-files 'results/validation/settle_study_c0.01/fixed_N10_M1_seed{seed:03d}.txt'
"""
import argparse
import math

import numpy as np

FACTORS = [1.0, 1.001, 1.003, 1.01, 1.03, 1.1]


def coordination(path, factors):
    a = np.loadtxt(path, ndmin=2)
    x, r = a[:, 0:3], a[:, 3]
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    s = r[:, None] + r[None, :]
    iu = np.triu_indices(len(r), 1)
    return [2.0 * np.sum(d[iu] < f * s[iu]) / len(r) for f in factors]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, required=True)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--a-files", required=True, help="path pattern with {seed}")
    ap.add_argument("--b-files", required=True, help="path pattern with {seed}")
    args = ap.parse_args()
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    a = np.array([coordination(args.a_files.format(seed=s), FACTORS) for s in seeds])
    b = np.array([coordination(args.b_files.format(seed=s), FACTORS) for s in seeds])
    n = len(seeds)
    print(f"{n} seeds; A: {args.a_files}; B: {args.b_files}\n")
    print("| pairs counted | A mean +- s.e. | B mean +- s.e. | (A - B) / s.e. |")
    print("|---|---|---|---|")
    for k, f in enumerate(FACTORS):
        sa, sb = a[:, k].std(ddof=1) / math.sqrt(n), b[:, k].std(ddof=1) / math.sqrt(n)
        se = math.hypot(sa, sb)
        z = (a[:, k].mean() - b[:, k].mean()) / se if se > 0 else 0.0
        print(f"| d < {f:g} (ri + rj) | {a[:, k].mean():.3f} +- {sa:.3f} | {b[:, k].mean():.3f} +- {sb:.3f} | {z:.2f} |")


if __name__ == "__main__":
    main()
