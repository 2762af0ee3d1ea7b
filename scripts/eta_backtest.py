#!/usr/bin/python3
"""Backtest of the progress line's two estimates of the time left.

At each collision count n of a grown aggregate or checkpoint (FILE.json's
collision records), the progress line estimates the work of the collisions
still to come from the last 20 collisions (growth/progress_estimate.hpp):
  eta           their mean steps for every collision to come;
  at the cap    collision.max_time times their mean 1 / dt for every one.
Collision k moves k + 1 monomers (M = 1). With the pace held fixed, an
estimate's time over the time taken is its work over the work done, here
over the collisions that followed, up to the last one in FILE (for a
checkpoint, the estimates are cut to those collisions too). A ratio of 1 is
right; below 1 the estimate runs low.

    scripts/eta_backtest.py results/growth_benchmark_runs/kinetic_N100/N100_seed3.txt
"""
import argparse
import json


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+", help="grown aggregates or checkpoints (their FILE.json is read)")
    ap.add_argument("--at", type=int, nargs="+", default=[10, 20, 30, 50, 80, 100, 120, 150],
                    help="collision counts to estimate at")
    ap.add_argument("--window", type=int, default=20, help="collisions the estimates average over")
    args = ap.parse_args()
    print("| file | collisions known | n | eta / taken | at the cap / taken |")
    print("|---|---|---|---|---|")
    for f in args.files:
        with open(f + ".json") as fh:
            meta = json.load(fh)
        if meta.get("M", 1) != 1:
            raise SystemExit(f"{f}: M = {meta['M']}; this backtest is for monomer growths (M = 1)")
        max_time = meta["config"]["collision"]["max_time"]
        recs = meta["collisions"]
        last = len(recs)
        for n in args.at:
            if n >= last or n < 1:
                continue
            w = recs[max(0, n - args.window):n]
            taken = sum(r["steps"] * (r["index"] + 1) for r in recs[n:])
            spheres = sum(r["index"] + 1 for r in recs[n:])
            eta = sum(r["steps"] for r in w) / len(w) * spheres
            cap = max_time * sum(1.0 / r["dt_s"] for r in w) / len(w) * spheres
            print(f"| {f.split('/')[-1]} | {last} | {n} | {eta / taken:.2f} | {cap / taken:.2f} |")


if __name__ == "__main__":
    main()
