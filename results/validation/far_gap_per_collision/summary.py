#!/usr/bin/python3
"""Summary of run.sh's collisions (those in WORKDIR): per pair of variants, the largest sphere displacement between their outcomes
after the best-fit rigid motion (in r0 = 0.1 um), whether the number of contacts differs, and the settle times' ratio.
The displacement is that of src/growth/rigid_motion.cpp's non_rigid_displacement (the same Kabsch fit, unweighted),
written again here in numpy for these files; checked against a closed form at each start.
`--with-csv` adds the collisions of earlier per_collision.csv files (this script's --csv, e.g. of a workdir since
deleted) to the table and to the --csv written.
Usage: summary.py WORKDIR [--with-csv PATH...] [--csv PATH] > table.md"""
import argparse, glob, json, math, os, sys
import numpy as np

R0 = 1e-5  # cm


def displacements(p, q):
    """Per sphere |R p_i + t - q_i| for the best-fit rotation R (Kabsch) and translation t."""
    p, q = p - p.mean(0), q - q.mean(0)
    u, _, vt = np.linalg.svd(p.T @ q)
    d = np.sign(np.linalg.det(vt.T @ u.T))
    r = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return np.linalg.norm(p @ r.T - q, axis=1)


def max_displacement(p, q):
    """Largest of displacements(p, q)."""
    return float(np.max(displacements(p, q)))


def check_max_displacement():
    """Closed form: a rotated and shifted copy is 0 apart; moving one sphere of it by 1e-3 along an axis
    (spheres spread over ~1) gives ~1e-3 (less a little, which the best fit takes up)."""
    rng = np.random.default_rng(1)
    p = rng.normal(size=(20, 3))
    c, s = np.cos(0.7), np.sin(0.7)
    q = p @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]).T + [3.0, -1.0, 2.0]
    assert max_displacement(p, q) < 1e-12
    q[4] += [0.0, 0.0, 1e-3]
    assert 0.9e-3 < max_displacement(p, q) <= 1e-3 + 1e-12


def load(w, v, name):
    with open(f"{w}/{v}_{name}.json") as f:
        c = json.load(f)["collisions"][-1]
    return c, np.loadtxt(f"{w}/{v}_{name}")[:, :3]


PAIRS = (("C", "A", "C (no hold) - A (1.5, default)"), ("C", "B", "C (no hold) - B (0.5)"), ("A", "B", "A (1.5) - B (0.5)"))
# The csv's columns, spelled once: the writer's header and the reader's keys both come from here.
T_COL, CONTACTS_COL, DISP_COL = "t_{}_s", "contacts_{}", "disp_{}{}_r0"
COLUMNS = (("target", "speed_cm_s") + tuple(T_COL.format(v) for v in "ABC")
           + tuple(CONTACTS_COL.format(v) for v in "ABC") + tuple(DISP_COL.format(v, w) for v, w, _ in PAIRS))


def csv_fields(r):
    """A table row as the csv's column -> text."""
    f = {"target": r["name"], "speed_cm_s": f"{r['speed']:.6g}"}
    f.update({T_COL.format(v): f"{r['t'][v]:.6g}" for v in "ABC"})
    f.update({CONTACTS_COL.format(v): str(r["contacts"][v]) for v in "ABC"})
    f.update({DISP_COL.format(v, w): f"{r['disp'][(v, w)]:.6g}" for v, w, _ in PAIRS})
    return f


def read_csv(path):
    """The table rows of an earlier --csv file; its header must be COLUMNS."""
    with open(path) as f:
        header = tuple(f.readline().strip().split(","))
        if header != COLUMNS:
            sys.exit(f"summary.py: {path}: header {','.join(header)} is not {','.join(COLUMNS)}")
        rows = []
        for line in f:
            c = dict(zip(header, line.strip().split(",")))
            rows.append({"name": c["target"], "speed": float(c["speed_cm_s"]),
                         "t": {v: float(c[T_COL.format(v)]) for v in "ABC"},
                         "contacts": {v: int(c[CONTACTS_COL.format(v)]) for v in "ABC"},
                         "disp": {(v, w): float(c[DISP_COL.format(v, w)]) for v, w, _ in PAIRS}})
    return rows


def main():
    check_max_displacement()
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("workdir")
    ap.add_argument("--csv")
    ap.add_argument("--with-csv", nargs="+", default=[])
    a = ap.parse_args()
    names = sorted(os.path.basename(p)[2:-5] for p in glob.glob(os.path.join(a.workdir, "A_*.txt.json")))
    rows = []  # per target: its speed, and per variant the collision's record and outcome
    for name in names:
        out = {v: load(a.workdir, v, name) for v in "ABC"}
        rows.append({"name": name, "speed": out["A"][0]["speed_cm_s"],
                     "t": {v: c["simulated_time_s"] for v, (c, _) in out.items()},
                     "contacts": {v: c["contacts"] for v, (c, _) in out.items()},
                     "disp": {(v, w): max_displacement(out[v][1], out[w][1]) / R0 for v, w, _ in PAIRS}})
    rows = [r for path in a.with_csv for r in read_csv(path)] + rows  # the --with-csv collisions first
    if not rows:
        sys.exit(f"summary.py: no collisions in {a.workdir} (no A_*.txt.json) nor in --with-csv")
    if a.csv:
        with open(a.csv, "w") as f:
            f.write(",".join(COLUMNS) + "\n")
            for r in rows:
                fields = csv_fields(r)
                f.write(",".join(fields[k] for k in COLUMNS) + "\n")
    n = len(rows)
    print("| pair | displacement median [r0] | 90th pct | max | > 0.01 r0 | > 0.1 r0 | contact count differs "
          "| mean ln(t_1 / t_2) +- s.e. |")
    print("|---|---|---|---|---|---|---|---|")
    for v, w, label in PAIRS:
        d = np.array([r["disp"][(v, w)] for r in rows])
        lt = np.array([math.log(r["t"][v] / r["t"][w]) for r in rows])
        differ = sum(r["contacts"][v] != r["contacts"][w] for r in rows)
        print(f"| {label} | {np.median(d):.1e} | {np.percentile(d, 90):.1e} | {d.max():.1e} | {(d > 0.01).sum()} / {n} "
              f"| {(d > 0.1).sum()} / {n} | {differ} / {n} | {lt.mean():+.2f} +- {lt.std(ddof=1) / math.sqrt(n):.2f} |")


if __name__ == "__main__":
    main()
