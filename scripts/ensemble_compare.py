#!/usr/bin/python3
"""Compare the structure of two ensembles of grown aggregates.

Grows `--seeds` aggregates for each of two variants A and B of a growth
configuration (each variant: a list of `key=value` overrides for
`dustagg grow --set`), then compares the distributions of the structure
metrics (P_abc, P_KBM, A, S, coordination) between A and B: mean and standard
error of each, their difference in units of the combined standard error, and
the two-sample Kolmogorov-Smirnov statistic D with its permutation p-value
(the pooled values relabelled at random; exact for the ties of a discrete
metric such as the coordination number, where the asymptotic Kolmogorov
p-value is far too high). Both ensembles use the same seeds, and a seed
fixes a growth's first random draws, so the report also gives the
difference paired by seed (mean of the per-seed differences over its
standard error) with its sign-flip permutation p-value, and the correlation
r of A and B across seeds: where r > 0 the paired test is the more
sensitive. It also gives the ratio of the spreads, s_B / s_A, with a
permutation p-value of the Brown-Forsythe statistic, since the KS test is
weak against a difference of spread alone. The permutations use fixed
random streams, so a report is reproducible; `--report-only` rewrites a report from existing runs and
grows nothing.

Used for the validation studies of the settle criterion (settle vs fixed
duration) and of the time-step factor c. Finished runs are kept, so an
interrupted study resumes; runs go `--jobs` at a time. `--stop-at SECONDS` ends
the study at a time (a batch job's limit): the runs stop inside their
collisions, keeping them, and the same command goes on from there. A run
stopped otherwise (SIGTERM to it) also ends the study: no run starts after it.
So does SIGTERM, SIGINT or SIGHUP to this script (`kill PID`, Ctrl-C, a batch
system's limit, its terminal gone; SIGHUP not under nohup): the runs going stop the same way, keeping their collisions
(reached by the signal themselves, or sent SIGTERM 5 s later if not:
scripts/stop_forwarding.py), and the script exits with status 3. A variant can instead
be read from aggregates grown elsewhere (`--a-files` / `--b-files`, a path
pattern with {seed}, e.g. the fixed-duration aggregates of
bench/settle_study, or the runs of an earlier comparison); those must exist.
Several patterns pool ensembles: for each seed the first pattern whose file
exists is read (e.g. seeds 1-30 from one study, 31-60 from its extension).

Example:
  scripts/ensemble_compare.py --N 10 --seeds 30 --jobs 2 \\
      --a collision.duration=settle --b collision.duration=fixed \\
      --out results/validation/N10_settle_vs_fixed
  scripts/ensemble_compare.py --N 10 --seeds 30 \\
      --a-files 'results/validation/N10_c0.01_vs_c0.03/B_seed{seed:03d}.txt' \\
      --b-files 'results/validation/settle_study_c0.03/fixed_N10_M1_seed{seed:03d}.txt' \\
      --out results/validation/N10_settle_vs_fixed_c0.03
"""
import argparse
import json
import math
import os
import shlex
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import stop_forwarding

METRICS = ["P_abc", "P_KBM", "A", "S", "coordination"]


PERMUTATIONS = 20000


def ks_statistic(a, b):
    """Two-sample KS statistic D: the largest gap between the empirical CDFs."""
    a, b = np.sort(a), np.sort(b)
    grid = np.concatenate([a, b])
    cdf_a = np.searchsorted(a, grid, side="right") / len(a)
    cdf_b = np.searchsorted(b, grid, side="right") / len(b)
    return float(np.max(np.abs(cdf_a - cdf_b)))


def relabelled_p(pooled, n_a, statistic, at_least, rng, n_perm):
    """The fraction of random relabellings of the pooled values (including the observed one) for which
    statistic(the first n_a, the rest) >= at_least."""
    hits = 1
    for _ in range(n_perm):
        x = rng.permutation(pooled)
        hits += statistic(x[:n_a], x[n_a:]) >= at_least
    return hits / (n_perm + 1)


def ks_permutation(a, b, rng, n_perm=PERMUTATIONS):
    """KS D and its permutation p-value: the fraction of random relabellings
    of the pooled values (including the observed one) with D at least as large."""
    d = ks_statistic(a, b)
    return d, relabelled_p(np.concatenate([a, b]), len(a), ks_statistic, d - 1e-12, rng, n_perm)


def sign_flip_p(diff, rng, n_perm=PERMUTATIONS):
    """Two-sided p-value of the mean per-seed difference: the fraction of random
    sign flips of the differences (including none) with |mean| at least as large."""
    obs = abs(diff.mean())
    signs = rng.choice([-1.0, 1.0], size=(n_perm, len(diff)))
    hits = 1 + int(np.sum(np.abs((signs * diff).mean(axis=1)) >= obs - 1e-15 * max(obs, 1e-300)))
    return hits / (n_perm + 1)


def spread_permutation(a, b, rng, n_perm=PERMUTATIONS):
    """Do A and B differ in spread? The ratio of their sample standard deviations s_B / s_A, and the two-sided
    permutation p-value of the Brown-Forsythe statistic: the difference of the mean absolute deviations from each
    ensemble's own median, with those deviations relabelled at random (including the observed labels). The
    deviations from estimated medians are not exactly exchangeable, so the p-value is approximate; the KS test
    is weak against a difference of spread alone at 30 seeds."""
    da, db = np.abs(a - np.median(a)), np.abs(b - np.median(b))
    obs = abs(db.mean() - da.mean())
    p = relabelled_p(np.concatenate([da, db]), len(a), lambda u, v: abs(v.mean() - u.mean()),
                     obs - 1e-12 * max(obs, 1e-300), rng, n_perm)
    sa, sb = a.std(ddof=1), b.std(ddof=1)
    return (sb / sa if sa > 0 else (1.0 if sb == 0 else math.inf)), p


def compare(xa, xb, rng, spread_rng=None):
    """One metric's values in A and B, paired by seed (xa[i], xb[i] from seed i): the means and their standard
    errors, z of the difference of the means, z of the mean per-seed difference and its sign-flip p-value, the
    correlation r across seeds, the KS D with its permutation p-value, and the ratio of the spreads s_B / s_A with
    its permutation p-value (spread_permutation, drawing from spread_rng, by default rng)."""
    ea, eb = xa.std(ddof=1) / math.sqrt(len(xa)), xb.std(ddof=1) / math.sqrt(len(xb))
    diff = xa - xb
    ed = diff.std(ddof=1) / math.sqrt(len(diff))
    p_paired = sign_flip_p(diff, rng) if ed > 0 else 1.0  # before the KS draws: the order of the random stream
    d, p = ks_permutation(xa, xb, rng)
    sd_ratio, p_spread = spread_permutation(xa, xb, rng if spread_rng is None else spread_rng)
    return {"mean_a": xa.mean(), "se_a": ea, "mean_b": xb.mean(), "se_b": eb,
            "z": (xa.mean() - xb.mean()) / math.hypot(ea, eb) if math.hypot(ea, eb) > 0 else 0.0,
            "z_paired": diff.mean() / ed if ed > 0 else 0.0, "p_paired": p_paired,
            "r": float(np.corrcoef(xa, xb)[0, 1]) if xa.std() > 0 and xb.std() > 0 else 0.0,
            "ks_d": d, "ks_p": p, "sd_ratio": sd_ratio, "p_spread": p_spread}


STOPPED = stop_forwarding.STOPPED  # a run was stopped (--stop-at, a signal to it or to this script): none starts


def run_one(binary, out_dir, variant, overrides, n, m, seed, patterns=None, grow=True, deadline=None):
    """The aggregate of one variant and seed: found, or grown (resumed if a run of it stopped). None: not grown
    to the end, because the deadline (time.monotonic(), --stop-at) passed before it started, or it or another run
    was stopped (by the deadline or a signal; its checkpoint and collision in progress kept)."""
    if patterns:
        tried = [pat.format(seed=seed) for pat in patterns]
        path = next((t for t in tried if os.path.exists(t + ".json")), None)
        if path is None:
            sys.exit(f"ensemble_compare: no {' or '.join(t + '.json' for t in tried)} (variant {variant}, seed {seed})")
        with open(path + ".json") as f:
            j = json.load(f)
        if not j.get("complete") or j.get("N") != n or j.get("M") != m:
            sys.exit(f"ensemble_compare: {path}.json is not a complete aggregate of N = {n}, M = {m}")
        return path
    path = os.path.join(out_dir, f"{variant}_seed{seed:03d}.txt")
    meta = path + ".json"
    if os.path.exists(meta):
        with open(meta) as f:
            if json.load(f).get("complete"):
                return path
    if not grow:
        sys.exit(f"ensemble_compare: --report-only: {meta} is missing or not complete (variant {variant}, seed {seed})")
    cmd = [binary, "grow", "--N", str(n), "--M", str(m), "--seed", str(seed), "--out", path, "--quiet", "--resume"]
    for o in overrides:
        cmd += ["--set", o]
    if deadline is not None:
        left = deadline - time.monotonic()
        if left <= 0:
            return None
        cmd += ["--stop-at", f"{left:.3f}"]
    rc = stop_forwarding.run(cmd)
    if rc is None:  # another run was stopped, or a signal came: none starts
        return None
    if rc == 3:  # stopped at --stop-at or by a signal, inside a collision if need be: --resume goes on
        STOPPED.set()
        return None
    if rc != 0:
        sys.exit(f"ensemble_compare: dustagg grow failed (exit status {rc}): {shlex.join(cmd)}")
    return path


def load(path):
    with open(path + ".json") as f:
        j = json.load(f)
    steps = sum(c["steps"] for c in j["collisions"])
    # (files written before cpu_time_s was recorded have none: NaN)
    return [j["metrics"][k] for k in METRICS], (steps, j.get("cpu_time_s", math.nan), j["wall_time_s"])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--N", type=int, required=True)
    ap.add_argument("--M", type=int, default=1)
    ap.add_argument("--seeds", type=int, default=30)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--a", nargs="*", default=[], help="overrides of variant A (key=value)")
    ap.add_argument("--b", nargs="*", default=[], help="overrides of variant B (key=value)")
    ap.add_argument("--a-files", nargs="+", help="read variant A from these files (patterns with {seed}; for each "
                    "seed the first that exists) instead of growing it")
    ap.add_argument("--b-files", nargs="+", help="read variant B from these files (as --a-files)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", required=True, help="directory for the runs and the report (report.md)")
    ap.add_argument("--binary", default=os.path.join(os.path.dirname(__file__), "..", "build", "release", "dustagg"))
    ap.add_argument("--stop-at", type=float, metavar="SECONDS",
                    help="stop at SECONDS of this script's wall time (a batch job's limit less a margin): each "
                         "dustagg grow is given --stop-at with the time left, and stops inside its collision keeping "
                         "it; no run starts after that. The script then exits with status 3 and writes no report; "
                         "the same command goes on where every run stopped")
    ap.add_argument("--report-only", action="store_true",
                    help="rewrite the report from the runs there; grow nothing (a missing run is an error)")
    args = ap.parse_args()
    if args.seeds < 2:
        ap.error(f"--seeds {args.seeds}: at least 2 (a standard error needs two aggregates per variant)")
    if args.stop_at is not None and args.stop_at < 0:
        ap.error(f"--stop-at {args.stop_at}: must be seconds >= 0")
    deadline = None if args.stop_at is None else time.monotonic() + args.stop_at
    stop_forwarding.install()
    os.makedirs(args.out, exist_ok=True)
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    jobs = [(v, o, s) for s in seeds for v, o in (("A", args.a), ("B", args.b))]
    files = {"A": args.a_files, "B": args.b_files}
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        paths = list(pool.map(lambda t: run_one(args.binary, args.out, t[0], t[1], args.N, args.M, t[2], files[t[0]],
                                                not args.report_only, deadline), jobs))
    if None in paths:
        left = sum(p is None for p in paths)
        why = "a signal" if args.stop_at is None else f"--stop-at {args.stop_at:g} s or a signal"
        print(f"ensemble_compare: stopped ({why}) with {left} of {len(paths)} "
              "aggregates not grown to the end (their checkpoints kept); run the same command again to go on",
              file=sys.stderr)
        sys.exit(3)
    data = {"A": [], "B": []}
    cost = {"A": np.zeros(3), "B": np.zeros(3)}  # steps, CPU and wall time [s], summed over the seeds
    for (v, _, _), p in zip(jobs, paths):
        values, spent = load(p)
        data[v].append(values)
        cost[v] += spent
    lines = [f"# Ensemble comparison, N = {args.N}, M = {args.M}, {args.seeds} seeds (from {args.first_seed})", "",
             f"A: `{' '.join(args.a_files or args.a) or '(defaults)'}`  ",
             f"B: `{' '.join(args.b_files or args.b) or '(defaults)'}`", "",
             f"Command: `{shlex.join(a for a in sys.argv if a != '--report-only')}`", "",
             "| metric | A mean +- s.e. | B mean +- s.e. | (A - B) / s.e. | paired by seed | paired p | r | KS D | KS p "
             "| s.d. B / A | spread p |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    rng = np.random.default_rng(20261220)  # the permutations: a fixed stream, so the report is reproducible
    spread_rng = np.random.default_rng(20261224)  # the spread test's own: the other p-values are those of older reports
    a, b = np.array(data["A"]), np.array(data["B"])
    for k, name in enumerate(METRICS):
        c = compare(a[:, k], b[:, k], rng, spread_rng)
        lines.append(f"| {name} | {c['mean_a']:.4f} +- {c['se_a']:.4f} | {c['mean_b']:.4f} +- {c['se_b']:.4f} "
                     f"| {c['z']:+.2f} | {c['z_paired']:+.2f} | {c['p_paired']:.3f} | {c['r']:+.2f} | {c['ks_d']:.3f} "
                     f"| {c['ks_p']:.3f} | {c['sd_ratio']:.2f} | {c['p_spread']:.3f} |")
    lines += ["", f"paired p: sign-flip permutation test of the mean per-seed difference; KS p: permutation "
                  f"p-value of D (the pooled values relabelled); s.d. B / A: the ratio of the sample standard "
                  "deviations, spread p: permutation p-value of the Brown-Forsythe statistic (the mean absolute "
                  f"deviation from each ensemble's median, the deviations relabelled; approximate); {PERMUTATIONS} "
                  "random draws each, so a p-value "
                  f"is known to about +-{2 * math.sqrt(0.25 / PERMUTATIONS):.3f}. z-values refer to the normal "
                  "distribution; no correction for the 5 metrics compared (at least one of 5 independent ones falls "
                  "below p = 0.05 by chance in 23% of comparisons of equal ensembles).",
              "", "Cost per aggregate (as recorded in the files): "
                  + "; ".join(f"{v} {c[0]:.3g} steps, "
                              + (f"{c[1]:.1f} s of CPU" if math.isfinite(c[1]) else "CPU time not in every file")
                              + f" ({c[2]:.1f} s wall)"
                              for v, c in ((v, cost[v] / args.seeds) for v in "AB")) + "."]
    report = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "report.md"), "w") as f:
        f.write(report)
    print(report)


if __name__ == "__main__":
    main()
