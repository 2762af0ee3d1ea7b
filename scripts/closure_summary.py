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

Tables that carry the touching pairs at 1e-5, 1.25e-4 and 2.5e-4 s (columns
"touching Fc at ..."; closure_study since it has --settle-until) get a second
table: the late closures of each run, L(t) = touching(t) - touching(1e-5 s),
summed over the collisions, at 1.25e-4 s, 2.5e-4 s and the end (--max-time,
default 5e-4 s), and two paired tests of each other run F against the
reference: "same t" compares L_F(t) with L_ref(t) (what real dynamics
predict), "t scaled" compares L_F(t) with L_ref(F t) (what a creep whose
rate is proportional to dt predicts), at the largest t for which F t is one
of the probe times; mean difference per collision +- its standard error.

    scripts/closure_summary.py [--max-time 5e-4] FILE [FILE ...]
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


PROBES = (1e-5, 1.25e-4, 2.5e-4)


def mean_se(d):
    n = len(d)
    m = sum(d) / n
    if n < 2:
        return m, float("nan")
    var = sum((x - m) ** 2 for x in d) / (n - 1)
    return m, math.sqrt(var / n)


def late_closures(header, rows, runs, n_cols, max_time):
    p_cols = [header.index(f"touching {r} at 1e-5/1.25e-4/2.5e-4 s") if
              f"touching {r} at 1e-5/1.25e-4/2.5e-4 s" in header else None for r in runs]
    if any(c is None for c in p_cols) or not rows:
        return
    times = PROBES + (max_time,)
    factor = [float(r[:-1]) for r in runs]  # "0.5c" -> 0.5, relative to the reference
    ref = factor[0]

    def counts(row, k):  # touching at each time in `times`
        return [int(x) for x in row[p_cols[k]].split("/")] + [int(row[n_cols[k]])]

    def late(row, k):
        c = counts(row, k)
        return [x - c[0] for x in c]

    print(f"Late closures L(t) = touching(t) - touching(1e-5 s), summed over {len(rows)} collisions "
          f"(end = {max_time:g} s):\n")
    print("| run | touching at 1e-5 s | L(1.25e-4 s) | L(2.5e-4 s) | L(end) |")
    print("|---|---|---|---|---|")
    for k, r in enumerate(runs):
        tot = [sum(counts(row, k)[0] for row in rows)] + [sum(late(row, k)[i] for row in rows) for i in (1, 2, 3)]
        print(f"| {r} | {tot[0]} | {tot[1]:+d} | {tot[2]:+d} | {tot[3]:+d} |")
    print()
    print("| run | same t: L_F(t) - L_ref(t) per collision | t scaled: L_F(t) - L_ref(F t) per collision |")
    print("|---|---|---|")
    for k in range(1, len(runs)):
        rel = factor[k] / ref
        same = [late(row, k)[3] - late(row, 0)[3] for row in rows]
        m1, s1 = mean_se(same)
        scaled = "-"
        for i in range(len(times) - 1, 0, -1):  # largest t with rel * t a probe time
            j = next((j for j, t in enumerate(times) if abs(t - rel * times[i]) < 1e-9 * t), None)
            if j is not None and j > 0:
                d = [late(row, k)[i] - late(row, 0)[j] for row in rows]
                m2, s2 = mean_se(d)
                scaled = f"{m2:+.2f} +- {s2:.2f} (t = {times[i]:g} s vs {times[j]:g} s)"
                break
        print(f"| {runs[k]} | {m1:+.2f} +- {s1:.2f} (t = end) | {scaled} |")
    print()


def main():
    args = sys.argv[1:]
    max_time = 5e-4
    if len(args) >= 2 and args[0] == "--max-time":
        max_time = float(args[1])
        args = args[2:]
    if not args:
        sys.exit(__doc__)
    for path in args:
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
        late_closures(header, rows, runs, n_cols, max_time)


if __name__ == "__main__":
    main()
