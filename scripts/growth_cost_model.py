#!/usr/bin/python3
"""Expected CPU cost of a monomer growth, and its scatter from seed to seed.

A collision k (spheres 0..k in motion) costs (k+1) steps_k particle-steps,
steps_k = T_k / dt_k, with T_k its simulated time and (scripts/timestep_summary.py)
dt_k = s r_min,k^(3/2) / (r_max,k^(1/2) v_eff,k),  s = c dmax / sqrt(kappa),
so the seed enters through the radii drawn (smallest and largest so far), the
impact speeds drawn and the simulated times. Slow impacts tend to last longer,
so T_k and v_eff,k are pooled together: q_k = T_k v_eff,k / a_k, with
a_k = sqrt(k_B T / m_k) the thermal speed scale of projectile k's mass, is
taken from the growths given (a moving mean over +-5 collisions; past the
data, the mean of the last 30 collisions known). With a run's throughput P
(particle-steps per CPU second, from its sidecar) and radii drawn from the
lognormal (SPEC 1) the script gives
  - per growth given: its CPU time; the model's CPU time for its own radii
    (a check of the pooling; printed as a ratio, and in s for a finished
    one); for a partial one the expected CPU time to --N
    given the radii it has drawn so far; and where its radii rank (the
    percentile of the model's cost among random radii over its collisions);
  - for a random seed: mean and 10/50/90th percentiles of the CPU time to
    --N from the radii alone (q(k) and the pooled P held fixed).
It is a model: what a collision's simulated time and impact speed add to the
scatter from seed to seed is not in the percentiles.

    R=results/growth_benchmark_runs
    scripts/growth_cost_model.py --N 300 $R/kinetic_N100/N100_seed*.txt   # the command of each file in $R/cost_model/ is its first line
"""
import argparse
import json
import math

import numpy as np

K_B = 1.380649e-16  # erg/K


def load(path):
    with open(path + ".json") as f:
        meta = json.load(f)
    radius = np.loadtxt(path, ndmin=2)[:, 3]
    return meta, radius


def step_scale(cfg):
    """s = c dmax / sqrt(kappa) of a growth's resolved configuration: dt_k = s / (extreme_factor v_eff,k)."""
    return cfg["engine"]["c"] * cfg["stiffness"]["dmax"] / math.sqrt(cfg["stiffness"]["kappa"])


def extreme_factor(r):
    """r_max,k^(1/2) / r_min,k^(3/2) over the spheres 0..k, per k (columns)."""
    return np.sqrt(np.maximum.accumulate(r, axis=-1)) / np.minimum.accumulate(r, axis=-1) ** 1.5


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+", help="grown aggregates or checkpoints (FILE and FILE.json)")
    ap.add_argument("--N", type=int, default=300, help="size to extrapolate to [monomers]")
    ap.add_argument("--draws", type=int, default=4000, help="Monte Carlo growths")
    ap.add_argument("--seed", type=int, default=1, help="Monte Carlo seed")
    args = ap.parse_args()

    runs = [(f, *load(f)) for f in args.files]
    cfg = runs[0][1]["config"]
    for f, meta, _ in runs:
        if meta["config"]["monomer"] != cfg["monomer"] or meta["config"]["growth"]["T"] != cfg["growth"]["T"]:
            raise SystemExit(f"{f}: another monomer distribution or temperature than {runs[0][0]}")
    mono, stiff = cfg["monomer"], cfg["stiffness"]
    rho, temperature = cfg["material"]["density"], cfg["growth"]["T"]
    s = step_scale(cfg)
    n = args.N

    def thermal_scale(r):
        return np.sqrt(K_B * temperature / (4.0 / 3.0 * math.pi * rho * np.asarray(r) ** 3))

    # q(k) = T_k v_eff,k / a_k, pooled
    per_k = [[] for _ in range(n)]
    for _, meta, r in runs:
        for c in meta["collisions"]:
            k = c["index"]
            if k < n:
                v_eff = max(c["speed_cm_s"], stiff["v_floor"])
                per_k[k].append(c["simulated_time_s"] * v_eff / thermal_scale(r[k]))
    known = [k for k in range(1, n) if per_k[k]]
    tail = np.mean([q for k in known[-30:] for q in per_k[k]])
    q_pool = np.zeros(n)
    for k in range(1, n):
        window = [q for j in range(max(1, k - 5), min(n - 1, k + 5) + 1) for q in per_k[j]]
        q_pool[k] = np.mean(window) if k <= known[-1] and window else tail
    weight = (np.arange(n) + 1.0) * q_pool / s  # particle-steps per unit of a_k r_max^0.5 / r_min^1.5
    weight[0] = 0.0

    def work(r):
        """Particle-steps of the model for radii r (last axis: spheres in order of arrival)."""
        m = r.shape[-1]
        return (weight[:m] * thermal_scale(r) * extreme_factor(r)).sum(axis=-1)

    rng = np.random.default_rng(args.seed)
    if mono.get("distribution", "lognormal") == "lognormal":
        sigma = mono["sigma"]
        mu = math.log(mono["r0"]) - 1.5 * sigma * sigma
        radii = np.exp(mu + sigma * rng.standard_normal((args.draws, n)))
    else:
        radii = np.full((args.draws, n), mono["r0"])
    throughputs = []
    print(f"# q(k) from {len(runs)} growths (collisions 1-{known[-1]}); past that {tail:.3g} s; "
          f"s = c dmax / sqrt(kappa) = {s:.5g}")
    print("# growth  size  CPU[s]  P[p-steps/s]  model/CPU  radii percentile  "
          "CPU to N [s] (days): expected for a partial growth, the model's for a finished one")
    for f, meta, r in runs:
        steps = sum(c["steps"] * (c["index"] + 1) for c in meta["collisions"])
        p = steps / meta["cpu_time_s"]
        throughputs.append(p)
        size = len(meta["collisions"]) + 1
        own = work(r[:size])
        rank = 100 * (work(radii[:, :size]) < own).mean()
        line = (f"{f}  {size}  {meta['cpu_time_s']:.0f}  {p:.3g}  "
                f"{own / p / meta['cpu_time_s']:.3f}  {rank:.0f}%")
        if size < n:
            # the rest of this growth: its radii so far, then random draws
            r_all = np.concatenate([np.broadcast_to(r[:size], (args.draws, size)), radii[:, size:]], axis=1)
            rest = (work(r_all) - own) / p
            total = meta["cpu_time_s"] + rest.mean()
            line += f"  {total:.0f}  ({total / 86400:.2f})"
        else:  # the model's own cost for this growth's radii (model/CPU times its CPU, unrounded)
            line += f"  {own / p:.0f}  ({own / p / 86400:.2f})"
        print(line)
    p_pool = float(np.mean(throughputs))
    cost = work(radii) / p_pool
    q = np.percentile(cost, [10, 50, 90])
    print(f"# a random seed to N = {n} at P = {p_pool:.3g}: mean {cost.mean():.0f} s "
          f"({cost.mean() / 86400:.2f} days), 10/50/90%: {q[0]:.0f} / {q[1]:.0f} / {q[2]:.0f} s, "
          f"std/mean {cost.std() / cost.mean():.3f}")


if __name__ == "__main__":
    main()
