"""scripts/criteria_summary.py, the whole script, on small synthetic bench/settle_criteria CSVs whose every printed
cell is worked out by hand in the comments: both tables, the order of the criteria, a collision as (file, seed,
collision) (two files here share seed 1, collision 1), the t_struct line, --seeds, --pattern, the exit when no file
matches, and files from before the near_gap column (near_gap 0), alone and pooled with newer ones.
(The tables in results/validation/README.md are not checked: their columns predate the script's present ones.)"""
import os
import subprocess
import sys
import tempfile
import unittest

import scripts_support

SCRIPT = os.path.join(scripts_support.SCRIPTS, "criteria_summary.py")
HEADER = ("seed,collision,n_after,speed,dt,steps_fixed,retries,t_struct,settle_energy,settle_window,near_gap,"
          "stopped,t_stop,steps_stop,disp_r0,made,broken,touch_made,touch_broken,connected")
R, W, N = (1e-6, 2e-6, 0), (1e-6, 1e-5, 0), (1e-6, 2e-6, 0.01)  # the script's order: near_gap, -energy, window
# per collision (seed, collision, n_after, steps_fixed, t_struct), then per criterion (stopped, t_stop, steps_stop,
# disp_r0, made, broken, touch_made, touch_broken, connected); each collision's rows in the order N, W, R
FILES = {
    "criteria_a.csv": [
        ((1, 1, 2, 1000, 1e-5), {N: (1, 2.5e-5, 125, 0.002, 0, 0, 0, 0, 1), W: (1, 3e-5, 150, 0.001, 0, 0, 0, 0, 1),
                                 R: (1, 2e-5, 100, 0.002, 0, 0, 0, 0, 1)}),
        ((1, 2, 3, 2000, 4e-5), {N: (1, 8e-5, 400, 0.003, 0, 0, 0, 0, 1), W: (1, 6e-5, 300, 0.004, 0, 0, 0, 0, 1),
                                 R: (1, 5e-5, 200, 0.05, 1, 0, 2, 0, 1)})],
    "criteria_b.csv": [
        ((1, 1, 5, 3000, 2e-4), {N: (1, 1.5e-4, 900, 0.02, 1, 0, 1, 0, 1), W: (1, 1e-4, 600, 0.03, 1, 1, 1, 1, 1),
                                 R: (1, 3e-5, 300, 0.25, 2, 1, 3, 1, 0)}),
        # W never stops here; its t_stop < t_struct is not what a real run writes, it checks that stopped == 0
        # never counts as "stopped before t_struct"
        ((3, 1, 6, 4000, 5e-4), {N: (1, 3e-4, 1775, 0.01, 0, 1, 1, 0, 1), W: (0, 4.1e-4, 4000, 0.0, 0, 0, 0, 0, 1),
                                 R: (1, 4e-5, 400, 0.006, 0, 1, 1, 0, 1)})],
}
# R: disp sorted 0.002 0.006 0.05 0.25: median (0.006 + 0.05) / 2 = 0.028, 90th pct at rank 0.9 * 3 = 2.7:
#    0.05 + 0.7 (0.25 - 0.05) = 0.19; > 0.01: 2 of 4, > 0.1: 1; changed: collisions a12, b11, b31; made 1 + 2,
#    broken 1 + 1; touching made 2 + 3 + 1, broken 1; b11 not connected; before t_struct: b11, b31 (a11 2e-5 >
#    1e-5, a12 5e-5 > 4e-5); mean t_stop (2 + 5 + 3 + 4) / 4 e-5; steps 10000 / 1000
# W: disp 0 0.001 0.004 0.03: median 0.0025, 90th 0.004 + 0.7 * 0.026 = 0.0222; 3 stopped; before: b11 only;
#    t_stop (0.3 + 0.6 + 1 + 4.1) / 4 e-4 = 1.5e-4; steps 10000 / 5050 = 1.98 -> "2x"
# N: disp 0.002 0.003 0.01 0.02: median 0.0065, 90th 0.01 + 0.7 * 0.01 = 0.017; > 0.01: 0.02 only (0.01 is not);
#    before: b11, b31; t_stop (0.25 + 0.8 + 1.5 + 3) / 4 e-4 = 1.3875e-4; steps 10000 / 3200 = 3.125
TABLE = [
    "| 1e-06 | 2e-06 | 0 | 4 | 4 | 2.8e-02 | 1.9e-01 | 2.5e-01 | 0.500 | 0.250 | 3 (0.750) | 3 / 2 | 6 / 1 | 1 "
    "| 2 (0.500) | 3.50e-05 | 10x |",
    "| 1e-06 | 1e-05 | 0 | 4 | 3 | 2.5e-03 | 2.2e-02 | 3.0e-02 | 0.250 | 0.000 | 1 (0.250) | 1 / 1 | 1 / 1 | 0 "
    "| 1 (0.250) | 1.50e-04 | 2x |",
    "| 1e-06 | 2e-06 | 0.01 | 4 | 4 | 6.5e-03 | 1.7e-02 | 2.0e-02 | 0.250 | 0.000 | 2 (0.500) | 1 / 1 | 2 / 0 | 0 "
    "| 2 (0.500) | 1.39e-04 | 3.1x |"]
# extra t_stop against R, "useful" where R's touch_made exceeds the criterion's:
# W: a11 +1e-5 (0 vs 0: other), a12 +1e-5 (2 > 0), b11 +7e-5 (3 > 1), b31 +3.7e-4 (1 > 0): useful 4.5e-4 of 4.6e-4
# N: a11 +5e-6 (other), a12 +3e-5 (2 > 0), b11 +1.2e-4 (3 > 1), b31 +2.6e-4 (1 vs 1: other): useful 1.5e-4 of 4.15e-4
# (a collision keyed by (seed, collision) alone would take b11 for a11 too: W other 0, N other 2.6e-4)
EXTRA = ["| 1e-06 | 1e-05 | 0 | 4.60e-04 | 4.50e-04 (0.98) | 1.00e-05 | 3 |",
         "| 1e-06 | 2e-06 | 0.01 | 4.15e-04 | 1.50e-04 (0.36) | 2.65e-04 | 2 |"]


def write(path, collisions, near_gap=True):
    with open(path, "w") as f:
        f.write((HEADER if near_gap else HEADER.replace("near_gap,", "")) + "\n")
        for (seed, coll, n, steps, t_struct), by_criterion in collisions:
            for (e, w, g), out in by_criterion.items():
                f.write(",".join(map(str, [seed, coll, n, 1.5, 1e-11, steps, 0, t_struct, e, w]
                                     + ([g] if near_gap else []) + list(out))) + "\n")


def table(out, header_start):
    """The rows of the table whose header line starts with header_start."""
    lines = out.splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith(header_start)) + 2
    return lines[i:lines.index("", i)]


class CriteriaSummary(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir, cls.old_dir = os.path.join(cls.tmp.name, "new"), os.path.join(cls.tmp.name, "old")
        os.mkdir(cls.dir)
        os.mkdir(cls.old_dir)
        for name, collisions in FILES.items():
            write(os.path.join(cls.dir, name), collisions)
        with open(os.path.join(cls.dir, "late_touch_a.csv"), "w") as f:  # not criteria_*.csv: must be left alone
            f.write("seed,collision,i,j\n1,1,0,1\n")
        # from before the near-contact check; energies listed in increasing order
        write(os.path.join(cls.old_dir, "criteria_old.csv"),
              [((1, 1, 7, 5000, 3e-5), {(1e-8, 2e-6, 0): (1, 2e-5, 1000, 0.001, 0, 0, 0, 0, 1),
                                        (1e-6, 2e-6, 0): (1, 1e-5, 500, 0.004, 0, 0, 0, 0, 1)})], near_gap=False)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def run_script(self, *args, dirs=None):
        return subprocess.run([sys.executable, SCRIPT, *(dirs or [self.dir]), *args], capture_output=True, text=True)

    def output(self, *args, dirs=None):
        r = self.run_script(*args, dirs=dirs)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        return r.stdout

    def test_both_tables_and_t_struct(self):
        out = self.output()
        self.assertTrue(out.startswith("2 files, 3 growth runs, N after 2-6\n"))  # runs (a, 1), (b, 1), (b, 3)
        self.assertEqual(table(out, "| settle_energy | settle_window [s] | near_gap | collisions"), TABLE)
        self.assertIn("against the reference criterion 1e-06 / 2e-06 s / 0:", out)
        self.assertEqual(table(out, "| settle_energy | settle_window [s] | near_gap | extra time"), EXTRA)
        # R's t_struct 1e-5 4e-5 2e-4 5e-4: median 1.2e-4, 90th 2e-4 + 0.7 * 3e-4 = 4.1e-4; > 1e-4: 2
        self.assertIn("t_struct (fixed runs, 4 collisions): median 1.20e-04 s, 90th pct 4.10e-04 s, max 5.00e-04 s; "
                      "> 1e-4 s: 2", out)

    def test_seeds(self):
        out = self.output("--seeds", "1-2")  # drops seed 3 (b31)
        self.assertTrue(out.startswith("2 files, 2 growth runs, N after 2-5\n"))
        # 1e-5 4e-5 2e-4: median 4e-5, 90th 4e-5 + 0.8 * 1.6e-4 = 1.68e-4; > 1e-4: 1
        self.assertIn("t_struct (fixed runs, 3 collisions): median 4.00e-05 s, 90th pct 1.68e-04 s, max 2.00e-04 s; "
                      "> 1e-4 s: 1", out)
        self.assertTrue(self.output("--seeds", "3").startswith("2 files, 1 growth runs, N after 6-6\n"))

    def test_pattern(self):
        out = self.output("--pattern", "criteria_b*.csv")
        self.assertTrue(out.startswith("1 files, 2 growth runs, N after 5-6\n"))
        # 2e-4 5e-4: median 3.5e-4, 90th 2e-4 + 0.9 * 3e-4 = 4.7e-4
        self.assertIn("t_struct (fixed runs, 2 collisions): median 3.50e-04 s, 90th pct 4.70e-04 s, max 5.00e-04 s; "
                      "> 1e-4 s: 2", out)

    def test_no_files(self):
        r = self.run_script("--pattern", "nothing_*.csv")
        self.assertEqual(r.returncode, 1)
        self.assertIn("nothing_*.csv", r.stderr)
        self.assertEqual(r.stdout, "")

    def test_files_without_near_gap(self):
        out = self.output(dirs=[self.old_dir])
        self.assertEqual(table(out, "| settle_energy | settle_window [s] | near_gap | collisions"), [
            "| 1e-06 | 2e-06 | 0 | 1 | 1 | 4.0e-03 | 4.0e-03 | 4.0e-03 | 0.000 | 0.000 | 0 (0.000) | 0 / 0 | 0 / 0 | 0 "
            "| 1 (1.000) | 1.00e-05 | 10x |",
            "| 1e-08 | 2e-06 | 0 | 1 | 1 | 1.0e-03 | 1.0e-03 | 1.0e-03 | 0.000 | 0.000 | 0 (0.000) | 0 / 0 | 0 / 0 | 0 "
            "| 1 (1.000) | 2.00e-05 | 5x |"])
        self.assertEqual(table(out, "| settle_energy | settle_window [s] | near_gap | extra time"),
                         ["| 1e-08 | 2e-06 | 0 | 1.00e-05 | 0.00e+00 (0.00) | 1.00e-05 | 0 |"])  # 2e-5 - 1e-5
        # pooled with a newer file: its rows join that file's near_gap 0 criterion (R: a11, a12 and the old one)
        out = self.output("--pattern", "criteria_[ao]*.csv", dirs=[self.dir, self.old_dir])
        self.assertTrue(out.startswith("2 files, 2 growth runs, N after 2-7\n"))
        rows = table(out, "| settle_energy | settle_window [s] | near_gap | collisions")
        self.assertEqual([r.split(" | ")[:4] for r in rows], [
            ["| 1e-06", "2e-06", "0", "3"], ["| 1e-06", "1e-05", "0", "2"], ["| 1e-08", "2e-06", "0", "1"],
            ["| 1e-06", "2e-06", "0.01", "2"]])


if __name__ == "__main__":
    unittest.main()
