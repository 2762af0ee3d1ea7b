#!/usr/bin/python3
"""Interleaved A/B timing of two bench_engine binaries.

The machine's speed drifts by up to ~30% over minutes (shared host), so two
builds are only comparable when run alternately: A, B, A, B, ... Prints, per
benchmark, the median particle-steps/s of each binary over the rounds, their
ratio, and every single value (so that the spread is visible).

Example (old = a binary of the previous commit, copied aside before building):
  scripts/engine_ab.py --a /tmp/bench_engine_old --b build/release/bench/bench_engine \\
      --rounds 5 --filter 'cutoff/300$'
"""
import argparse
import re
import statistics
import subprocess


def run(binary, flt, min_time):
    out = subprocess.run([binary, f"--benchmark_filter={flt}", f"--benchmark_min_time={min_time}"],
                         check=True, capture_output=True, text=True).stdout
    rates = {}
    for line in out.splitlines():
        m = re.match(r"(engine_steps/\S+).*particle_steps_per_s=([\d.]+)([kM]?)/s", line)
        if m:
            rates[m[1]] = float(m[2]) * {"": 1.0, "k": 1e3, "M": 1e6}[m[3]]
    if not rates:
        raise SystemExit(f"engine_ab: no benchmark of {binary} matched {flt!r}")
    return rates


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--a", required=True, help="binary A (e.g. the previous commit's bench_engine)")
    ap.add_argument("--b", required=True, help="binary B")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--filter", default="cutoff")
    ap.add_argument("--min-time", type=float, default=1.0, help="--benchmark_min_time per run [s]")
    args = ap.parse_args()
    if args.rounds < 1:
        raise SystemExit("engine_ab: --rounds must be at least 1")
    ra, rb = {}, {}
    for _ in range(args.rounds):
        for binary, acc in ((args.a, ra), (args.b, rb)):
            for k, v in run(binary, args.filter, args.min_time).items():
                acc.setdefault(k, []).append(v)
    print(f"A = {args.a}\nB = {args.b}\nrounds = {args.rounds}, interleaved A, B\n")
    print("| benchmark | A median | B median | B / A | A runs | B runs |")
    print("|---|---|---|---|---|---|")
    for k in ra:
        a, b = statistics.median(ra[k]), statistics.median(rb.get(k, [float("nan")]))
        fmt = lambda xs: ", ".join(f"{x / 1e6:.2f}" for x in xs)
        print(f"| {k} | {a / 1e6:.2f}e6 | {b / 1e6:.2f}e6 | {b / a:.2f} | {fmt(ra[k])} | {fmt(rb.get(k, []))} |")


if __name__ == "__main__":
    main()
