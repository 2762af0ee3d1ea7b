"""scripts/settle_summary.py, the summary of study (a)'s per-collision rows (bench/settle_study).

- On made-up row files every cell is checked against values worked out by hand: the kinds of run come from the
  file names, a collision is stopped early when it took fewer steps than the fixed run, the displacement's median
  and 90th percentile (linear interpolation), the fractions beyond 0.01 and 0.1 r0, the collisions with a contact
  made or broken, and the step saving; lines that are not rows are skipped.
- On the committed study folders it gives the tables of results/validation/README.md: all of settle_study_c0.03,
  and settle_study_c0.01 with the N = 10 seeds 1-20 that the report's table uses."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import scripts_support

SCRIPT = os.path.join(scripts_support.SCRIPTS, "settle_summary.py")
VALIDATION = os.path.join(scripts_support.SOURCE_DIR, "results", "validation")


def row(seed, collision, n, steps_settle, steps_fixed, disp, made, broken):
    # seed | collision | N after | speed | t_settle | steps (settle) | steps (fixed) | contacts | disp | made | broken
    return (f"| {seed} | {collision} | {n} | 5.0 | 1e-05 | {steps_settle} | {steps_fixed} | 0/0 | {disp:.2e} "
            f"| {made} | {broken} |\n")


def summarise(folder):
    r = subprocess.run([sys.executable, SCRIPT, folder], capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(r.stdout + r.stderr)
    return r.stdout


def table_after(text, anchor):
    """The markdown table that follows anchor in text, as a list of lines."""
    i = text.index("\n| ", text.index(anchor)) + 1
    return text[i:text.index("\n\n", i)].splitlines()


class MadeUpRows(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        a = ["| seed | collision | N after | ... |\n", "|---|---|---|\n",
             row(1, 1, 2, 100, 1000, 0.0, 0, 0), row(1, 2, 3, 100, 1000, 0.001, 0, 0),
             row(1, 3, 4, 100, 1000, 0.004, 1, 0), row(1, 4, 5, 200, 1000, 0.02, 0, 0),
             "a note between the rows\n"]
        a2 = [row(2, 1, 6, 1000, 1000, 0.2, 0, 2)]  # ran to the end in both runs: not stopped early
        b = [row(1, 63, 64, 50, 500, 0.04, 2, 1)]
        for name, lines in (("rows_fixed_N10_M1_seed001.md", a), ("rows_fixed_N10_M1_seed002.md", a2),
                            ("rows_from62_N64_M1_seed001.md", b), ("fixed_N10_M1_seed001.txt", ["| 9 | not rows |\n"])):
            with open(os.path.join(cls.dir.name, name), "w") as f:
                f.writelines(lines)
        cls.out = summarise(cls.dir.name).splitlines()

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def cells(self, name):
        line = next(l for l in self.out if l.startswith(f"| {name} |"))
        return [c.strip() for c in line.strip().strip("|").split("|")]

    def test_one_kind(self):
        # displacements 0, 0.001, 0.004, 0.02, 0.2: median 0.004; 90th percentile at position 0.9 * 4 = 3.6,
        # 0.02 + 0.6 (0.2 - 0.02) = 0.128; 2 of 5 beyond 0.01 r0, 1 beyond 0.1 r0; contacts changed in 2 collisions
        # (1 made, 2 broken); steps 5000 fixed / (100 + 100 + 100 + 200 + 1000) = 3.3
        self.assertEqual(self.cells("fixed_N10_M1"),
                         ["fixed_N10_M1", "2-6", "5", "4", "4.0e-03", "1.3e-01", "2.0e-01", "0.400", "0.200",
                          "2 (0.400)", "1 / 2", "3x"])

    def test_all_kinds(self):
        # with the seventh collision (disp 0.04, 2 made, 1 broken, 500 / 50 steps): six collisions, median
        # (0.004 + 0.02) / 2 = 0.012, 90th percentile at 4.5: (0.04 + 0.2) / 2 = 0.12, 3 of 6 beyond 0.01 r0;
        # steps 5500 / 1550 = 3.5
        self.assertEqual(self.cells("from62_N64_M1")[1:4], ["64-64", "1", "1"])
        self.assertEqual(self.cells("**all**"),
                         ["**all**", "2-64", "6", "5", "1.2e-02", "1.2e-01", "2.0e-01", "0.500", "0.167",
                          "3 (0.500)", "3 / 3", "4x"])

    def test_rows_and_nothing_else(self):
        self.assertEqual(len([l for l in self.out if l.startswith("| ") and not l.startswith("| runs")]), 3)


class CommittedStudies(unittest.TestCase):
    def setUp(self):
        with open(os.path.join(VALIDATION, "README.md")) as f:
            self.report = f.read()

    def test_c003(self):
        table = table_after(self.report, "The same at c = 0.03")
        self.assertEqual(summarise(os.path.join(VALIDATION, "settle_study_c0.03")).splitlines(), table)

    def test_c001_seeds_1_to_20(self):
        table = table_after(self.report, "Summary by\n`scripts/settle_summary.py DIR`")
        with tempfile.TemporaryDirectory() as d:
            source = os.path.join(VALIDATION, "settle_study_c0.01")
            for name in os.listdir(source):
                m = re.match(r"rows_fixed_N10_M1_seed(\d+)\.md$", name)
                if name.startswith("rows_") and (m is None or int(m.group(1)) <= 20):
                    shutil.copy(os.path.join(source, name), d)
            self.assertEqual(summarise(d).splitlines(), table)


if __name__ == "__main__":
    unittest.main()
