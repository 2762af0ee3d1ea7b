"""results/validation/far_gap_per_collision/summary.py, the per-collision table of study e.

- Made-up earlier rows (--with-csv) give every cell of two of its lines as worked out by hand: the median and 90th
  percentile (linear interpolation) of the displacements, the counts beyond 0.01 and 0.1 r0, the collisions whose
  contact counts differ, and the mean log ratio of the settle times with its standard error.
- A workdir collision joins them, after the earlier rows; its three outcomes are the same spheres moved rigidly, so
  its displacements are 0.
- The committed per_collision.csv files give back their committed table.md (and the same csv).
- No collision at all is a clear error, and so is an earlier csv whose columns are not the ones the script writes.
- The sensitivity table of study e's N = 100 collision (compare.py, which imports this script's fit) is its committed
  table.md."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import scripts_support

STUDY = os.path.join(scripts_support.SOURCE_DIR, "results", "validation")
SCRIPT = os.path.join(STUDY, "far_gap_per_collision", "summary.py")
HEADER = "target,speed_cm_s,t_A_s,t_B_s,t_C_s,contacts_A,contacts_B,contacts_C,disp_CA_r0,disp_CB_r0,disp_AB_r0\n"
EARLIER = HEADER + ("x1.txt,5,0.0001,0.0001,0.0002,10,10,11,0.005,0.02,0.003\n"
                    "x2.txt,7,0.0002,0.0001,0.0002,20,21,20,0.2,0.001,0.004\n")


def summarise(workdir, *args):
    return subprocess.run([sys.executable, SCRIPT, workdir, *args], capture_output=True, text=True)


class FarGapSummary(unittest.TestCase):
    def test_hand_worked_rows(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "earlier.csv"), "w") as f:
                f.write(EARLIER)
            r = summarise(os.path.join(d), "--with-csv", os.path.join(d, "earlier.csv"))
            self.assertEqual(r.returncode, 0, r.stderr)
            lines = r.stdout.splitlines()
            self.assertIn("| C (no hold) - A (1.5, default) | 1.0e-01 | 1.8e-01 | 2.0e-01 | 1 / 2 | 1 / 2 | 1 / 2 "
                          "| +0.35 +- 0.35 |", lines)
            self.assertIn("| A (1.5) - B (0.5) | 3.5e-03 | 3.9e-03 | 4.0e-03 | 0 / 2 | 0 / 2 | 1 / 2 | +0.35 +- 0.35 |",
                          lines)

    def test_workdir_collision_joins_after_the_earlier_rows(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "earlier.csv"), "w") as f:
                f.write(EARLIER)
            rng = np.random.default_rng(3)
            p = rng.normal(size=(6, 3)) * 1e-5
            c, s = np.cos(0.4), np.sin(0.4)
            turned = p @ np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]).T + 2e-5
            for v, pos, t in (("A", p, 1e-4), ("B", p + 1e-5, 1e-4), ("C", turned, 1e-4)):
                np.savetxt(os.path.join(d, f"{v}_y.txt"), np.hstack([pos, np.full((6, 1), 1e-5)]))
                with open(os.path.join(d, f"{v}_y.txt.json"), "w") as f:
                    json.dump({"collisions": [{"speed_cm_s": 3.0, "simulated_time_s": t, "contacts": 5}]}, f)
            out = os.path.join(d, "all.csv")
            r = summarise(d, "--with-csv", os.path.join(d, "earlier.csv"), "--csv", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(out) as f:
                rows = f.read().splitlines()
            self.assertEqual(rows[:3], EARLIER.splitlines())
            self.assertEqual(len(rows), 4)
            last = rows[3].split(",")
            self.assertEqual(last[:8], ["y.txt", "3", "0.0001", "0.0001", "0.0001", "5", "5", "5"])
            self.assertTrue(all(float(x) < 1e-9 for x in last[8:]), last)
            self.assertIn("| 1 / 3 | 1 / 3 | 1 / 3 |", r.stdout)  # C - A: x2 beyond both, contacts differ in x1

    def test_committed_tables(self):
        for folder in ("far_gap_per_collision", "far_gap_per_collision_N50_N100"):
            csv = os.path.join(STUDY, folder, "per_collision.csv")
            with tempfile.TemporaryDirectory() as d:
                r = summarise(d, "--with-csv", csv, "--csv", os.path.join(d, "again.csv"))
                self.assertEqual(r.returncode, 0, r.stderr)
                with open(os.path.join(STUDY, folder, "table.md")) as f:
                    self.assertEqual(r.stdout, f.read(), folder)
                with open(csv) as f, open(os.path.join(d, "again.csv")) as g:
                    self.assertEqual(g.read(), f.read(), folder)

    def test_no_collision_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            r = summarise(d)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("no collisions in", r.stderr)

    def test_other_columns_are_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "earlier.csv"), "w") as f:
                f.write(EARLIER.replace("disp_AB_r0", "disp_BA_r0"))
            r = summarise(d, "--with-csv", os.path.join(d, "earlier.csv"))
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("earlier.csv: header", r.stderr)
            self.assertIn("disp_BA_r0", r.stderr)

    def test_sensitivity_table(self):
        folder = os.path.join(STUDY, "far_gap_per_collision_N50_N100", "sensitivity_N100_seed1")
        r = subprocess.run([sys.executable, os.path.join(folder, "compare.py")], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(folder, "table.md")) as f:
            self.assertEqual(r.stdout, f.read())


if __name__ == "__main__":
    unittest.main()
