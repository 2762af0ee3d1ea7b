#!/usr/bin/python3
"""A long growth run in pieces: what each piece cost, and the time to the end.

A growth to N = 300 takes days of one core and runs in pieces (batch jobs,
sessions), each resumed from the last one's checkpoint. The sidecar keeps
every collision's record but only the CPU time of the growth so far; the
pieces file (FILE.pieces.tsv, one line per piece: N at its stop, the
sidecar's cpu_time_s there, and when and where it ran; the first line is
where the growth starts; scripts/growth_benchmark.py appends a line after
each run) keeps the CPU time at each stop. This script prints
a markdown table of the pieces (collisions, CPU, steps per collision, how
many ran to the cap, mean simulated time and impact speed, particle-steps
per second, CPU per sphere in motion) and the extrapolation to N at the CPU
per sphere in motion of all pieces: collision k (1 = the first) moves k + 1
spheres (monomer growth), so the collisions n ... N - 1 still to come cost
rate * sum(k + 1).

    scripts/growth_pieces.py results/growth_benchmark_runs/partial/kinetic/N300_seed1.txt

The pieces file is FILE.pieces.tsv with FILE's ".partial" dropped (it outlives
the checkpoint); --pieces names another. It exits 1 if the pieces and the
sidecar disagree (a piece past the sidecar's last collision, or N not
increasing).
"""
import argparse
import json
import os
import statistics
import sys

from growth_benchmark import sidecar


def read_pieces(path):
    pieces = []
    with open(path) as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            n, cpu, what = line.rstrip("\n").split("\t", 2)
            pieces.append((int(n), float(cpu), what))
    return pieces


def sci(x, digits=3):
    """4.76e7 rather than 4.76e+07."""
    mantissa, exponent = f"{x:.{digits - 1}e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("file", help="growth file (FILE.partial or a finished FILE; FILE "
                    "alone means FILE.partial while the growth is unfinished); its sidecar is FILE.json")
    ap.add_argument("--pieces", help="pieces file (default: FILE.pieces.tsv, '.partial' dropped)")
    ap.add_argument("--N", type=int, default=None, help="extrapolate to N spheres (default: the sidecar's N)")
    args = ap.parse_args()

    base = args.file[: -len(".partial")] if args.file.endswith(".partial") else args.file
    meta_path = args.file + ".json" if args.file.endswith(".partial") else sidecar(base)
    if meta_path is None or not os.path.exists(meta_path):
        also = "" if args.file.endswith(".partial") else f" (nor a checkpoint {args.file}.partial.json)"
        sys.exit(f"growth_pieces: no sidecar {args.file}.json{also}")
    with open(meta_path) as f:
        meta = json.load(f)
    if meta.get("M", 1) != 1:
        sys.exit("growth_pieces: only monomer growths (M = 1) are supported")
    pieces_path = args.pieces or base + ".pieces.tsv"
    if not os.path.exists(pieces_path):
        sys.exit(f"growth_pieces: no pieces file {pieces_path} (scripts/growth_benchmark.py writes it; --pieces "
                 "names another)")
    pieces = read_pieces(pieces_path)
    records = {r["index"]: r for r in meta["collisions"]}
    n_now = meta["projectiles_used"]
    target = args.N or meta["N"]
    if len(pieces) < 2:
        sys.exit(f"growth_pieces: {pieces_path} needs a start and at least one piece")
    for (n0, _, _), (n1, _, _) in zip(pieces, pieces[1:]):
        if n1 <= n0:
            print(f"growth_pieces: {pieces_path}: N {n1} does not follow {n0}", file=sys.stderr)
            return 1
    if pieces[-1][0] > n_now:
        print(f"growth_pieces: {pieces_path} goes to N = {pieces[-1][0]}, the sidecar to {n_now}", file=sys.stderr)
        return 1

    print(f"Pieces of `{os.path.basename(base)}` (from `{os.path.basename(pieces_path)}`; CPU time of one core):\n")
    print("| run | collisions | CPU [s] | min per collision | CPU so far [s] | steps per collision: mean (median; range) "
          "| ran to 5e-4 s | simulated time, mean [s] | impact speed, mean [cm/s] | particle-steps/s | CPU per sphere in motion [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")

    def row(label, n0, cpu0, n1, cpu1, so_far):
        c = [records[k] for k in range(n0, n1)]
        steps = [r["steps"] for r in c]
        spheres = sum(r["index"] + 1 for r in c)
        work = sum(r["steps"] * (r["index"] + 1) for r in c)
        cpu = cpu1 - cpu0
        capped = sum(1 for r in c if not r["settled"])
        collisions = f"{n0}-{n1 - 1}" if n1 - 1 > n0 else f"{n0}"
        spread = f" ({sci(statistics.median(steps))}; {sci(min(steps))}-{sci(max(steps))})" if len(c) > 1 else ""
        print(f"| {label} | {collisions} ({len(c)}) | {cpu:.0f} | {cpu / len(c) / 60:.1f} | {so_far} "
              f"| {sci(statistics.mean(steps))}{spread} | {capped} "
              f"| {sci(statistics.mean(r['simulated_time_s'] for r in c), 2)} "
              f"| {statistics.mean(r['speed_cm_s'] for r in c):.1f} | {sci(work / cpu) if cpu > 0 else '-'} "
              f"| {cpu / spheres:.2f} |")  # '-': a piece too short for the 0.1 s of the pieces file
        return cpu / spheres

    for (n0, cpu0, _), (n1, cpu1, what) in zip(pieces, pieces[1:]):
        row(what, n0, cpu0, n1, cpu1, f"{cpu1:.0f}")
    (n_start, cpu_start, _), (n_end, cpu_end, _) = pieces[0], pieces[-1]
    rate = row("**all pieces**", n_start, cpu_start, n_end, cpu_end, f"**{cpu_end:.0f}**")
    if n_end >= target:
        print(f"\nFinished at N = {n_end}: {cpu_end:.0f} s of CPU ({cpu_end / 86400:.2f} days), {rate:.2f} s per "
              f"sphere in motion over collisions {n_start}-{n_end - 1}.")
        return 0
    left = rate * sum(k + 1 for k in range(n_end, target))
    n_left = target - n_end
    print(f"\nAt N = {n_end}: {cpu_end:.0f} s of CPU ({cpu_end / 86400:.2f} days). At the {rate:.2f} s of CPU per "
          f"sphere in motion of collisions {n_start}-{n_end - 1}, the {n_left} collision{'s' * (n_left != 1)} to "
          f"N = {target} need{'s' * (n_left == 1)} {left:.0f} s ({left / 86400:.2f} days): {(cpu_end + left) / 86400:.2f} "
          "days for the whole growth.")
    if n_now > n_end:
        print(f"(The sidecar is at N = {n_now}, past the last piece: add its line to {pieces_path}.)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
