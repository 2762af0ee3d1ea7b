"""The statistics of scripts/ensemble_compare.py (the validation studies' verdicts) against closed forms and
exact enumerations, and the whole script on two tiny ensembles that must agree exactly."""
import itertools
import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

import scripts_support
import ensemble_compare as ec


def ks_brute_force(a, b):
    """D by direct counting at every pooled value: max |#(a <= x)/n_a - #(b <= x)/n_b|."""
    return max(abs(sum(v <= x for v in a) / len(a) - sum(v <= x for v in b) / len(b)) for x in list(a) + list(b))


class KsStatistic(unittest.TestCase):
    def test_closed_forms(self):
        self.assertEqual(ec.ks_statistic(np.array([1.0, 2, 3]), np.array([4.0, 5, 6])), 1.0)
        self.assertEqual(ec.ks_statistic(np.array([1.0, 2, 3, 4]), np.array([3.0, 4, 5, 6])), 0.5)
        self.assertEqual(ec.ks_statistic(np.array([1.0, 2, 3]), np.array([3.0, 1, 2])), 0.0)
        # unequal sizes: the largest gap is at x = 2, F_a = 1, F_b = 1/3
        self.assertAlmostEqual(ec.ks_statistic(np.array([1.0, 2]), np.array([1.5, 2.5, 3.5])), 2 / 3, places=15)

    def test_matches_direct_count_with_ties(self):
        rng = np.random.default_rng(7)
        for _ in range(50):
            a = rng.integers(0, 5, size=rng.integers(3, 12)).astype(float)  # a discrete metric: many ties
            b = rng.integers(0, 5, size=rng.integers(3, 12)).astype(float)
            self.assertAlmostEqual(ec.ks_statistic(a, b), ks_brute_force(a, b), places=12)


class PermutationPValues(unittest.TestCase):
    """The Monte Carlo p-values against the exact ones from all relabellings / sign patterns; the estimate of p
    from n draws has a standard deviation sqrt(p (1 - p) / n), and the tolerance is 5 of those."""

    def assert_estimates(self, estimate, exact, n):
        self.assertLess(abs(estimate - exact), 5 * math.sqrt(exact * (1 - exact) / n) + 1 / n,
                        f"estimate {estimate}, exact {exact}")

    def test_ks_separated_samples(self):
        # 3 + 3 values, fully separated: D = 1 only for the observed split and its mirror, p = 2 / C(6, 3)
        a, b = np.array([1.0, 2, 3]), np.array([4.0, 5, 6])
        d, p = ec.ks_permutation(a, b, np.random.default_rng(1))
        self.assertEqual(d, 1.0)
        self.assert_estimates(p, 2 / 20, ec.PERMUTATIONS)

    def test_ks_with_ties_against_enumeration(self):
        a, b = np.array([0.0, 1, 1, 2, 2]), np.array([1.0, 2, 2, 3, 3, 3])
        pooled = np.concatenate([a, b])
        d_obs = ec.ks_statistic(a, b)
        splits = list(itertools.combinations(range(len(pooled)), len(a)))
        hits = sum(ec.ks_statistic(pooled[list(s)], np.delete(pooled, s)) >= d_obs - 1e-12 for s in splits)
        exact = hits / len(splits)
        self.assertGreater(exact, 0.01)  # a case where the p-value is neither trivial nor tiny
        self.assertLess(exact, 0.5)
        d, p = ec.ks_permutation(a, b, np.random.default_rng(2))
        self.assertEqual(d, d_obs)
        self.assert_estimates(p, exact, ec.PERMUTATIONS)

    def test_sign_flip_against_enumeration(self):
        diff = np.array([0.3, -0.1, 0.5, 0.2, 0.4, -0.2, 0.1, 0.6, 0.05, 0.15])
        obs = abs(diff.mean())
        patterns = itertools.product([-1.0, 1.0], repeat=len(diff))
        exact = sum(abs((np.array(s) * diff).mean()) >= obs - 1e-15 for s in patterns) / 2 ** len(diff)
        self.assertGreater(exact, 0.005)
        self.assertLess(exact, 0.2)
        self.assert_estimates(ec.sign_flip_p(diff, np.random.default_rng(3)), exact, ec.PERMUTATIONS)


class SpreadPermutation(unittest.TestCase):
    def test_against_enumeration(self):
        a, b = np.array([0.1, 0.5, 0.4, 0.9, 0.3]), np.array([0.2, 1.9, -0.8, 1.4, 0.6, -0.3])
        da, db = np.abs(a - np.median(a)), np.abs(b - np.median(b))
        pooled, obs = np.concatenate([da, db]), abs(db.mean() - da.mean())
        splits = list(itertools.combinations(range(len(pooled)), len(a)))
        exact = sum(abs(np.delete(pooled, s).mean() - pooled[list(s)].mean()) >= obs - 1e-12 for s in splits)
        exact /= len(splits)
        self.assertGreater(exact, 0.005)  # neither trivial nor tiny
        self.assertLess(exact, 0.3)
        ratio, p = ec.spread_permutation(a, b, np.random.default_rng(6))
        self.assertAlmostEqual(ratio, b.std(ddof=1) / a.std(ddof=1), places=14)
        PermutationPValues.assert_estimates(self, p, exact, ec.PERMUTATIONS)

    def test_a_shift_is_no_spread_and_a_wider_ensemble_is(self):
        x = np.random.default_rng(8).normal(size=30)
        ratio, p = ec.spread_permutation(x, x + 10.0, np.random.default_rng(9))
        self.assertAlmostEqual(ratio, 1.0, places=12)
        self.assertEqual(p, 1.0)  # the same deviations from the medians: every relabelling is as far
        y = np.random.default_rng(10).normal(size=30)
        ratio, p = ec.spread_permutation(x, 3.0 * y, np.random.default_rng(11))
        self.assertGreater(ratio, 2.0)
        self.assertLess(p, 0.01)
        ratio, p = ec.spread_permutation(x, y, np.random.default_rng(12))  # equal spreads: no verdict
        self.assertGreater(p, 0.05)


class Compare(unittest.TestCase):
    def test_hand_computed_values(self):
        c = ec.compare(np.array([1.0, 2, 3, 4]), np.array([2.0, 2, 4, 4]), np.random.default_rng(4))
        self.assertAlmostEqual(c["mean_a"], 2.5)
        self.assertAlmostEqual(c["se_a"], math.sqrt(5 / 3) / 2)  # sample s.d. sqrt(5/3), 4 values
        self.assertAlmostEqual(c["mean_b"], 3.0)
        self.assertAlmostEqual(c["se_b"], math.sqrt(4 / 3) / 2)
        self.assertAlmostEqual(c["z"], -0.5 / math.sqrt(0.75))
        # per-seed differences -1, 0, -1, 0: mean -1/2, s.e. sqrt(1/3) / 2
        self.assertAlmostEqual(c["z_paired"], -0.5 / (math.sqrt(1 / 3) / 2))
        self.assertAlmostEqual(c["r"], 2 / math.sqrt(5))
        self.assertAlmostEqual(c["ks_d"], 0.25)
        # sign flips of (-1, 0, -1, 0): |mean| = 1/2 only when both -1 keep one sign: p = 2 / 4 exactly
        self.assertAlmostEqual(c["p_paired"], 0.5, delta=5 * math.sqrt(0.25 / ec.PERMUTATIONS))
        self.assertAlmostEqual(c["sd_ratio"], math.sqrt(4 / 5))
        # deviations from the medians (2.5 and 3): 1.5, 0.5, 0.5, 1.5 and 1, 1, 1, 1, both of mean 1: p = 1
        self.assertEqual(c["p_spread"], 1.0)

    def test_the_spread_test_draws_from_its_own_stream(self):
        # with spread_rng, the paired and KS p-values are those drawn from rng alone, as before the spread test
        xa, xb = np.array([0.31, 0.42, 0.35, 0.29, 0.44, 0.38]), np.array([0.36, 0.30, 0.47, 0.40, 0.33, 0.45])
        c = ec.compare(xa, xb, np.random.default_rng(4), np.random.default_rng(99))
        rng = np.random.default_rng(4)
        self.assertEqual(c["p_paired"], ec.sign_flip_p(xa - xb, rng))
        self.assertEqual(c["ks_p"], ec.ks_permutation(xa, xb, rng)[1])
        self.assertEqual(c["p_spread"], ec.spread_permutation(xa, xb, np.random.default_rng(99))[1])

    def test_identical_ensembles(self):
        x = np.array([0.3, 0.35, 0.32, 0.31])
        c = ec.compare(x, x.copy(), np.random.default_rng(5))
        self.assertEqual((c["z"], c["z_paired"], c["p_paired"], c["ks_d"]), (0.0, 0.0, 1.0, 0.0))
        self.assertAlmostEqual(c["r"], 1.0)
        self.assertEqual(c["ks_p"], 1.0)
        self.assertEqual((c["sd_ratio"], c["p_spread"]), (1.0, 1.0))



class EnsembleCompareRun(unittest.TestCase):
    """The whole script with the real dustagg on tiny ensembles."""

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def run_script(self, *args, n=3):
        return subprocess.run([sys.executable, os.path.join(scripts_support.SCRIPTS, "ensemble_compare.py"),
                               "--binary", scripts_support.BINARY, "--N", str(n), "--jobs", "1", "--out", self.dir.name,
                               *args], capture_output=True, text=True)

    def test_two_variants_of_the_same_configuration_agree_exactly(self):
        # A and B differ only in how they are written: the same aggregates, so every difference is zero
        r = self.run_script("--seeds", "3", "--a", "growth.T=1000", "--b", "growth.T=1000.0")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(self.dir.name, "report.md")) as f:
            report = f.read()
        cells = [line.split("|")[1:-1] for line in report.splitlines() if line.startswith("| ")]
        rows = [c for c in cells if c[0].strip() in ec.METRICS]
        self.assertEqual([c[0].strip() for c in rows], ec.METRICS)
        for c in rows:
            a_mean, b_mean = c[1].strip(), c[2].strip()
            self.assertEqual(a_mean, b_mean)
            self.assertEqual([x.strip() for x in c[3:5]], ["+0.00", "+0.00"])
            self.assertEqual([x.strip() for x in c[7:9]], ["0.000", "1.000"])  # KS D and its p
            self.assertEqual([x.strip() for x in c[9:11]], ["1.00", "1.000"])  # s.d. B / A and the spread p
        # the cost line: each variant's steps, CPU and wall time per aggregate, from its files
        cost = next(line for line in report.splitlines() if line.startswith("Cost per aggregate"))
        for v in "AB":
            runs = []
            for seed in (1, 2, 3):
                with open(os.path.join(self.dir.name, f"{v}_seed{seed:03d}.txt.json")) as f:
                    runs.append(json.load(f))
            steps = sum(c["steps"] for j in runs for c in j["collisions"]) / 3
            cpu = sum(j["cpu_time_s"] for j in runs) / 3
            wall = sum(j["wall_time_s"] for j in runs) / 3
            self.assertIn(f"{v} {steps:.3g} steps, {cpu:.1f} s of CPU ({wall:.1f} s wall)", cost)
        # --report-only rewrites the same report from the runs, growing nothing
        again = self.run_script("--seeds", "3", "--a", "growth.T=1000", "--b", "growth.T=1000.0", "--report-only")
        self.assertEqual(again.returncode, 0, again.stderr)
        with open(os.path.join(self.dir.name, "report.md")) as f:
            self.assertEqual(f.read(), report)
        # a file of a build that did not record the CPU time: the line says so, the rest is unchanged (steps and
        # wall: B's, the loop's last)
        meta = os.path.join(self.dir.name, "B_seed002.txt.json")
        with open(meta) as f:
            j = json.load(f)
        del j["cpu_time_s"]
        with open(meta, "w") as f:
            json.dump(j, f)
        again = self.run_script("--seeds", "3", "--a", "growth.T=1000", "--b", "growth.T=1000.0", "--report-only")
        self.assertEqual(again.returncode, 0, again.stderr)
        with open(os.path.join(self.dir.name, "report.md")) as f:
            old = f.read()
        self.assertIn(f"B {steps:.3g} steps, CPU time not in every file ({wall:.1f} s wall).", old)
        self.assertEqual(old.split("Cost per aggregate")[0], report.split("Cost per aggregate")[0])

    def test_stop_at_stops_and_the_same_command_goes_on(self):
        variants = ("--seeds", "2", "--a", "growth.T=1000", "--b", "growth.T=500")
        # no time left: nothing starts, status 3, no report
        r = self.run_script(*variants, "--stop-at", "0")
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertIn("stopped (--stop-at 0 s or a signal) with 4 of 4 aggregates not grown", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir.name, "report.md")))
        self.assertFalse(os.path.exists(os.path.join(self.dir.name, "A_seed001.txt.partial")))
        # 0.5 s: the first run gets the time left as its --stop-at and stops (N = 6 takes ~1 s), keeping its
        # checkpoint: inside its first collisions, or, on a loaded machine, between them (where a run stops is
        # dustagg's, tested in test_cli_stop_inside.cpp); no other run starts. (The time from the script's start
        # to its first run's is taken from the limit; 0.5 s leaves room for a loaded machine: with 0.05 s and N = 3
        # the script once found no time left, under four other jobs on two cores.)
        r = self.run_script(*variants, "--stop-at", "0.5", n=6)
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertRegex(r.stderr, r"dustagg: stopped \(--stop-at 0\.([0-4]\d*|50*) s")  # 0.5 s less the start (%g: 0.5 when it rounds up)
        self.assertTrue(os.path.exists(os.path.join(self.dir.name, "A_seed001.txt.partial")), r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir.name, "B_seed001.txt.partial")))
        # with time enough, the runs get the time left as their --stop-at and finish, the stopped one going on from
        # where it stopped: the report is that of a run without a limit
        r = self.run_script(*variants, "--stop-at", "600", n=6)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(self.dir.name, "report.md")) as f:
            limited = [line for line in f if line.startswith("| ")]
        with tempfile.TemporaryDirectory() as other:
            r = subprocess.run([sys.executable, os.path.join(scripts_support.SCRIPTS, "ensemble_compare.py"),
                                "--binary", scripts_support.BINARY, "--N", "6", "--jobs", "1", "--out", other,
                                *variants], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(other, "report.md")) as f:
                self.assertEqual([line for line in f if line.startswith("| ")], limited)
        r = self.run_script(*variants, "--stop-at", "-1")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--stop-at -1.0: must be seconds >= 0", r.stderr)

    def test_a_run_stopped_by_a_signal_ends_the_study(self):
        # SIGTERM to one dustagg grow (not to the script): it stops inside its collision, and no other run starts
        proc = subprocess.Popen([sys.executable, os.path.join(scripts_support.SCRIPTS, "ensemble_compare.py"),
                                 "--binary", scripts_support.BINARY, "--N", "12", "--jobs", "1", "--seeds", "2",
                                 "--out", self.dir.name], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        first = os.path.join(self.dir.name, "A_seed001.txt")
        deadline = time.monotonic() + 60
        while not os.path.exists(first + ".partial") and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.005)
        subprocess.run(["pkill", "-TERM", "-f", f"out {first} "])
        out, err = proc.communicate(timeout=120)
        self.assertEqual(proc.returncode, 3, err)
        self.assertIn("ensemble_compare: stopped (a signal) with 4 of 4 aggregates not grown", err)
        self.assertTrue(os.path.exists(first + ".partial"), err)
        self.assertFalse(os.path.exists(os.path.join(self.dir.name, "B_seed001.txt.partial")), err)

    def start_study(self, **popen):
        """The study of N = 30 (minutes a run), started; returns it once its first run has written its checkpoint."""
        proc = subprocess.Popen([sys.executable, os.path.join(scripts_support.SCRIPTS, "ensemble_compare.py"),
                                 "--binary", scripts_support.BINARY, "--N", "30", "--jobs", "1", "--seeds", "2",
                                 "--out", self.dir.name], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                **popen)
        first = os.path.join(self.dir.name, "A_seed001.txt")
        deadline = time.monotonic() + 60
        while not os.path.exists(first + ".partial") and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.005)
        return proc, first

    def assert_stopped_inside_the_first_run(self, proc, first, signal_name):
        out, err = proc.communicate(timeout=120)
        self.assertEqual(proc.returncode, 3, err)
        self.assertIn("ensemble_compare: stopped (a signal) with 4 of 4 aggregates not grown", err)
        self.assertIn(f"dustagg: stopped ({signal_name})", err)  # the run stopped as it does at a signal, keeping
        self.assertTrue(os.path.exists(first + ".partial"), err)  # its checkpoint (and collision in progress)
        self.assertFalse(os.path.exists(os.path.join(self.dir.name, "B_seed001.txt.partial")), err)

    def test_sigterm_to_the_script_alone_stops_its_runs(self):
        # `kill PID` of the script: the run it started is sent SIGTERM (5 s later) and stops inside its collision
        proc, first = self.start_study()
        proc.send_signal(signal.SIGTERM)
        self.assert_stopped_inside_the_first_run(proc, first, "SIGTERM")

    def test_a_script_killed_outright_stops_its_runs(self):
        # SIGKILL to the script (no chance to forward a signal): its run, which shares the script's stderr, gets SIGTERM
        # as its parent-death signal and stops inside its collision as at a SIGTERM, instead of growing on without it
        proc, first = self.start_study()
        proc.kill()
        try:
            out, err = proc.communicate(timeout=60)  # the run holds the script's stderr open until it ends
        finally:
            subprocess.run(["pkill", "-KILL", "-f", f"out {first} "])  # a run still going (the test failed) goes
        self.assertEqual(proc.returncode, -signal.SIGKILL)
        self.assertIn("dustagg: stopped (SIGTERM)", err)
        self.assertTrue(os.path.exists(first + ".partial"), err)
        self.assertFalse(os.path.exists(os.path.join(self.dir.name, "B_seed001.txt.partial")), err)

    def test_a_signal_to_the_whole_process_group_reaches_a_run_once(self):
        # a batch system's SIGTERM at its limit (and Ctrl-C's SIGINT in a terminal) reaches the script and its runs:
        # a run gets that one signal, not a second SIGTERM from the script too, which would end it at once (exit
        # status -15: a failed run)
        proc, first = self.start_study(start_new_session=True)
        os.killpg(proc.pid, signal.SIGTERM)
        self.assert_stopped_inside_the_first_run(proc, first, "SIGTERM")

    def test_one_seed_is_refused(self):
        r = self.run_script("--seeds", "1")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--seeds 1: at least 2", r.stderr)


if __name__ == "__main__":
    unittest.main()
