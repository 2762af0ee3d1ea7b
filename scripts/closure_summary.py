#!/usr/bin/python3
"""Summarise bench/closure_study tables (one or more files, finished or not).

    scripts/closure_summary.py FILE [FILE ...]

For each file (its first factor is the reference run, e.g. 1c; the others
e.g. 0.5c or 2c): collisions, how many have a late last change of the
touching set (t_last > 1e-5 s) in any run, and for each other run the
collisions whose touching pairs at the end differ from the reference's:
how many end with more, how many with fewer, the net difference in pairs,
and the two-sided sign-test p-value of more against fewer (the chance of so
lopsided a split if the time step did not matter).
"""
import math
import re
import sys


def sign_test(k, n):
    """Two-sided binomial sign test: P(split at least as lopsided as k of n | p = 1/2)."""
    if n == 0:
        return 1.0
    m = max(k, n - k)
    tail = sum(math.comb(n, i) for i in range(m, n + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def read(path):
    header, rows = None, []
    with open(path) as f:
        for line in f:
            if not line.startswith("| "):
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if cells[0] == "seed":
                header = cells
            elif header and len(cells) == len(header) and cells[0].isdigit():
                rows.append(cells)
            elif header and cells[0] == "run":
                break  # the study's own summary follows
    if header is None:
        sys.exit(f"closure_summary: {path} has no closure_study table")
    return header, rows


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        header, rows = read(path)
        runs = [h[len("t_last "):-len(" [s]")] for h in header if h.startswith("t_last ")]
        t_cols = [header.index(f"t_last {r} [s]") for r in runs]
        n_cols = [header.index(f"touching {r}") for r in runs]
        late = sum(1 for r in rows if any(float(r[c]) > 1e-5 for c in t_cols))
        seeds = sorted({int(r[0]) for r in rows})
        print(f"{path}: {len(rows)} collisions, seeds {seeds[0]}-{seeds[-1]} ({len(seeds)}), "
              f"late (t_last > 1e-5 s in any run): {late}\n")
        print(f"| run | collisions whose touching pairs at the end differ from {runs[0]} | more | fewer "
              f"| net pairs | sign-test p |")
        print("|---|---|---|---|---|---|")
        for k in range(1, len(runs)):
            d = [int(r[n_cols[k]]) - int(r[n_cols[0]]) for r in rows]
            more, fewer = sum(x > 0 for x in d), sum(x < 0 for x in d)
            print(f"| {runs[k]} | {more + fewer} | {more} | {fewer} | {sum(d):+d} | {sign_test(more, more + fewer):.3f} |")
        print()


if __name__ == "__main__":
    main()
