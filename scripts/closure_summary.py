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

    scripts/closure_summary.py [--max-time 5e-4] [--pool] FILE [FILE ...]

--pool adds the same table over the collisions of all files (those with the
same reference run), each run over the files that have it.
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
        print(f"closure_summary: {path} has no closure_study table yet, skipped\n", file=sys.stderr)
    return header, rows


PROBE_COLUMN = re.compile(r"^touching (\S+) at ([0-9eE.+\-/]+) s$")  # e.g. "touching 0.5c at 1e-5/1.25e-4/2.5e-4 s"


def mean_se(d):
    n = len(d)
    m = sum(d) / n
    if n < 2:
        return m, float("nan")
    var = sum((x - m) ** 2 for x in d) / (n - 1)
    return m, math.sqrt(var / n)


def probe_rows(header, rows, runs, n_cols):
    """The probe times named by the table's header (strings, as written) and, per row,
    {run: [touching at each probe time, at the end]}; (None, None) without the probe columns."""
    cols, probes = {}, None
    for k, h in enumerate(header):
        m = PROBE_COLUMN.match(h)
        if m:
            times = tuple(m.group(2).split("/"))  # as the table writes them
            if probes is not None and times != probes:
                sys.exit(f"closure_summary: probe columns name different times: {probes} and {times}")
            probes, cols[m.group(1)] = times, k
    if any(r not in cols for r in runs):
        return None, None
    return probes, [{r: [int(x) for x in row[cols[r]].split("/")] + [int(row[n])] for r, n in zip(runs, n_cols)}
                    for row in rows]


def late_closures(prow, runs, probes, max_time, what):
    if not prow:
        return
    times = tuple(float(t) for t in probes) + (max_time,)
    ref = runs[0]
    factor = {r: float(r[:-1]) for r in runs}  # "0.5c" -> 0.5

    def late(row, r):
        c = row[r]
        return [x - c[0] for x in c]

    print(f"Late closures L(t) = touching(t) - touching({probes[0]} s), summed over {what} "
          f"(end = {max_time:g} s):\n")
    print(f"| run | collisions | touching at {probes[0]} s | "
          + " | ".join(f"L({t} s)" for t in probes[1:]) + " | L(end) |")
    print("|---" * (len(probes) + 3) + "|")
    for r in runs:
        rs = [row for row in prow if r in row]
        tot = [sum(late(row, r)[i] for row in rs) for i in range(1, len(times))]
        print(f"| {r} | {len(rs)} | {sum(row[r][0] for row in rs)} | " + " | ".join(f"{x:+d}" for x in tot) + " |")
    print()
    print(f"| run | same t: L_F(t) - L_{ref}(t) per collision | t scaled: L_F(t) - L_{ref}(F t) per collision |")
    print("|---|---|---|")
    for r in runs[1:]:
        rs = [row for row in prow if r in row and ref in row]
        rel = factor[r] / factor[ref]
        m1, s1 = mean_se([late(row, r)[-1] - late(row, ref)[-1] for row in rs])
        scaled = "-"
        for i in range(len(times) - 1, 0, -1):  # largest t with rel * t a probe time
            j = next((j for j, t in enumerate(times) if abs(t - rel * times[i]) < 1e-9 * t), None)
            if j is not None and j > 0:
                m2, s2 = mean_se([late(row, r)[i] - late(row, ref)[j] for row in rs])
                scaled = f"{m2:+.2f} +- {s2:.2f} (t = {times[i]:g} s vs {times[j]:g} s)"
                break
        print(f"| {r} | {m1:+.2f} +- {s1:.2f} (t = end, {len(rs)} collisions) | {scaled} |")
    print()


def main():
    args = sys.argv[1:]
    max_time, pool = 5e-4, False
    while args and args[0].startswith("--"):
        if args[0] == "--max-time" and len(args) >= 2:
            max_time = float(args[1])
            args = args[2:]
        elif args[0] == "--pool":
            pool = True
            args = args[1:]
        else:
            sys.exit(__doc__)
    if not args:
        sys.exit(__doc__)
    pooled, pooled_runs, pooled_probes = [], [], None
    for path in args:
        header, rows = read(path)
        if header is None:
            continue
        if not rows:
            print(f"closure_summary: {path} has no collisions yet, skipped\n", file=sys.stderr)
            continue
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
        probes, prow = probe_rows(header, rows, runs, n_cols)
        late_closures(prow, runs, probes, max_time, f"{len(rows)} collisions")
        if prow and (not pooled_runs or (runs[0] == pooled_runs[0] and probes == pooled_probes)):
            pooled_probes = probes
            pooled += prow
            pooled_runs += [r for r in runs if r not in pooled_runs]
    if pool and pooled:
        print("## All files pooled\n")
        late_closures(pooled, pooled_runs, pooled_probes, max_time, "the collisions of all files that have the run")


if __name__ == "__main__":
    main()
