#!/usr/bin/python3
"""Summarise bench/settle_criteria output: one Markdown row per settle criterion.

    scripts/criteria_summary.py DIR [DIR ...] [--pattern 'criteria_fixed_N10_*.csv'] [--seeds 1-30]

For every (settle_energy, settle_window) pair over all collisions of the CSV
files: how many runs it stops before 5e-4 s, what still happens after its stop
(largest non-rigid displacement to the final state in r0: median, 90th
percentile, max; fractions beyond 0.01 and 0.1 r0; collisions whose contact
set (d < 1.01 (ri + rj)) changes; contacts made / broken; touching pairs
(d < ri + rj, what the coordination number counts) made / broken; stops whose state is not one connected
piece), how many stops come before the structure is final (t_stop < t_struct,
the time after which the fixed run's structure stayed within 0.01 r0 of final
with the final contact set), and the cost: steps saved against the fixed
duration and the mean t_stop.

Then, for every criterion against the first one listed (the reference,
normally the energy criterion alone), where its extra simulated time goes:
the summed t_stop beyond the reference's on collisions in which it makes
touching pairs that the reference leaves for after its stop ("useful"),
and on the others (the price of checking).
"""
import argparse
import glob
import os
import sys

import numpy as np
import numpy.lib.recfunctions  # noqa: F401 (append_fields)


def seed_range(text):
    a, _, b = text.partition("-")
    return set(range(int(a), int(b or a) + 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--pattern", default="criteria_*.csv")
    ap.add_argument("--seeds", type=seed_range, default=None, help="e.g. 1-30")
    args = ap.parse_args()
    files = sorted(f for d in args.dirs for f in glob.glob(os.path.join(d, args.pattern)))
    if not files:
        sys.exit(f"criteria_summary: no files {args.pattern} in {args.dirs}")
    data = [np.genfromtxt(f, delimiter=",", names=True, ndmin=1) for f in files]
    # files from before the near-contact check have no near_gap column (near_gap 0); per file, and in one field
    # order, so that old and new files concatenate
    data = [d if "near_gap" in d.dtype.names else
            np.lib.recfunctions.append_fields(d, "near_gap", np.zeros(len(d)), usemask=False) for d in data]
    data = [np.lib.recfunctions.repack_fields(d[sorted(d.dtype.names)]) for d in data]
    # the file a row comes from: runs pooled from several growths (e.g. M = 1
    # and M = 5) share seed numbers, so a collision is (file, seed, collision)
    data = [np.lib.recfunctions.append_fields(d, "file", np.full(len(d), i), usemask=False)
            for i, d in enumerate(data)]
    rows = np.concatenate(data)
    if args.seeds is not None:
        rows = rows[np.isin(rows["seed"].astype(int), sorted(args.seeds))]
    crit = sorted({(float(e), float(w), float(g)) for e, w, g in
                   zip(rows["settle_energy"], rows["settle_window"], rows["near_gap"])},
                  key=lambda c: (c[2], -c[0], c[1]))
    n_runs = len(set(zip(rows["file"].astype(int), rows["seed"].astype(int))))
    print(f"{len(files)} files, {n_runs} growth runs, N after {int(rows['n_after'].min())}-{int(rows['n_after'].max())}\n")
    print("| settle_energy | settle_window [s] | near_gap | collisions | stopped early | displacement median [r0] | 90th pct | max "
          "| > 0.01 r0 | > 0.1 r0 | contacts changed | made / broken | touching pairs made / broken "
          "| not connected at stop | stopped before t_struct "
          "| mean t_stop [s] | steps saved (fixed / criterion) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for e, w, g in crit:
        r = rows[(rows["settle_energy"] == e) & (rows["settle_window"] == w) & (rows["near_gap"] == g)]
        d = r["disp_r0"]
        changed = (r["made"] + r["broken"]) > 0
        before = (r["stopped"] == 1) & (r["t_stop"] < r["t_struct"])
        print(f"| {e:g} | {w:g} | {g:g} | {len(r)} | {int(r['stopped'].sum())} | {np.median(d):.1e} | "
              f"{np.percentile(d, 90):.1e} | {d.max():.1e} | {np.mean(d > 0.01):.3f} | {np.mean(d > 0.1):.3f} | "
              f"{int(changed.sum())} ({np.mean(changed):.3f}) | {int(r['made'].sum())} / {int(r['broken'].sum())} | "
              f"{int(r['touch_made'].sum())} / {int(r['touch_broken'].sum())} | "
              f"{int((r['connected'] == 0).sum())} | {int(before.sum())} ({np.mean(before):.3f}) | "
              f"{r['t_stop'].mean():.2e} | {r['steps_fixed'].sum() / r['steps_stop'].sum():.2g}x |")
    def key(r):
        return {(int(f), int(a), int(b)): i for i, (f, a, b) in enumerate(zip(r["file"], r["seed"], r["collision"]))}

    def of(c):
        return rows[(rows["settle_energy"] == c[0]) & (rows["settle_window"] == c[1]) & (rows["near_gap"] == c[2])]

    ref = of(crit[0])
    ref_at = key(ref)
    print(f"\nExtra simulated time against the reference criterion {crit[0][0]:g} / {crit[0][1]:g} s / {crit[0][2]:g}:\n")
    print("| settle_energy | settle_window [s] | near_gap | extra time, total [s] | on collisions where it catches touching "
          "pairs the reference misses [s] | on the others [s] | collisions catching |")
    print("|---|---|---|---|---|---|---|")
    for c in crit[1:]:
        r = of(c)
        useful = other = 0.0
        catching = 0
        for k, i in key(r).items():
            if k not in ref_at:
                continue
            j = ref_at[k]
            extra = r["t_stop"][i] - ref["t_stop"][j]
            if ref["touch_made"][j] > r["touch_made"][i]:
                useful += extra
                catching += 1
            else:
                other += extra
        print(f"| {c[0]:g} | {c[1]:g} | {c[2]:g} | {useful + other:.2e} | {useful:.2e} ({useful / max(useful + other, 1e-300):.2f}) "
              f"| {other:.2e} | {catching} |")
    one = rows[(rows["settle_energy"] == crit[0][0]) & (rows["settle_window"] == crit[0][1]) &
               (rows["near_gap"] == crit[0][2])]
    ts = one["t_struct"]
    print(f"\nt_struct (fixed runs, {len(ts)} collisions): median {np.median(ts):.2e} s, 90th pct "
          f"{np.percentile(ts, 90):.2e} s, max {ts.max():.2e} s; > 1e-4 s: {int((ts > 1e-4).sum())}")


if __name__ == "__main__":
    main()
