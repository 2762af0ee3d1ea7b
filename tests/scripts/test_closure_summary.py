"""scripts/closure_summary.py: its sign test against closed forms and an enumeration of all sign patterns; its
reader and the whole script on small synthetic bench/closure_study tables whose counts, sums and per-collision
means +- standard errors are worked out by hand here; and its --pool table of d4 in results/validation/README.md,
which must come out of the committed closure_study files line for line. A table with a header and no
collision yet is skipped with a message (it used to raise an IndexError)."""
import contextlib
import glob
import io
import itertools
import math
import os
import statistics
import subprocess
import sys
import tempfile
import unittest

import scripts_support
import closure_summary as cs

SCRIPT = os.path.join(scripts_support.SCRIPTS, "closure_summary.py")
STUDY = os.path.join(scripts_support.SOURCE_DIR, "results", "validation", "closure_study")
RUNS = ("1c", "0.5c", "2c")
# (seed, collision, {run: (t_last [s], touching at the end, touching at 1e-5/1.25e-4/2.5e-4 s)})
A = [(3, 1, {"1c": (4.0e-6, 10, (10, 10, 10)), "0.5c": (4.1e-6, 10, (10, 10, 10)), "2c": (3.9e-6, 10, (10, 10, 10))}),
     (3, 2, {"1c": (3.0e-4, 14, (10, 12, 13)), "0.5c": (2.0e-4, 12, (10, 11, 12)), "2c": (4.0e-4, 16, (11, 13, 15))}),
     (4, 1, {"1c": (5.0e-6, 20, (20, 20, 20)), "0.5c": (1.5e-4, 22, (20, 21, 22)), "2c": (6.0e-6, 20, (20, 20, 20))}),
     # t_last = 1e-5 exactly is not late (t_last > 1e-5)
     (4, 2, {"1c": (1.0e-5, 30, (30, 30, 30)), "0.5c": (9.0e-6, 30, (30, 30, 30)), "2c": (8.0e-6, 31, (31, 31, 31))}),
     (6, 1, {"1c": (1.2e-4, 40, (35, 40, 40)), "0.5c": (4.5e-4, 42, (36, 38, 40)), "2c": (2.6e-4, 42, (35, 40, 41))})]
B = [(7, 1, {"1c": (3.0e-4, 50, (48, 49, 49)), "0.5c": (5.0e-6, 48, (48, 48, 48))}),
     (7, 2, {"1c": (5.0e-6, 60, (60, 60, 60)), "0.5c": (3.5e-4, 62, (60, 60, 61))})]


def table(collisions, runs, probes=True):
    """The table as bench/closure_study prints it, then its own summary."""
    cols = ["seed", "collision", "N after", "speed [cm/s]"]
    cols += [c for r in runs for c in (f"t_last {r} [s]", f"touching {r}")] + [f"disp {r} vs 1c [r0]" for r in runs[1:]]
    cols += [f"touching {r} at 1e-5/1.25e-4/2.5e-4 s" for r in runs] if probes else []
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for seed, p, run in collisions:
        cells = [seed, p, p + 1, 5.0] + [x for r in runs for x in (f"{run[r][0]:.3e}", run[r][1])]
        cells += ["1e-3"] * (len(runs) - 1)
        cells += ["/".join(map(str, run[r][2])) for r in runs] if probes else []
        lines.append("| " + " | ".join(map(str, cells)) + " |")
    lines += ["", "Summary (c = 0.01, ...)", "", "| run | late collisions | touching pairs differ |", "|---|---|---|"]
    return "\n".join(lines + [f"| {r} | 0 | 0 |" for r in runs]) + "\n"


def pm(d):
    """mean +- standard error of the mean, by the textbook formulas, as the script prints them."""
    return f"{statistics.mean(d):+.2f} +- {statistics.stdev(d) / math.sqrt(len(d)):.2f}"


class SignTest(unittest.TestCase):
    def test_closed_forms(self):
        self.assertEqual(cs.sign_test(0, 0), 1.0)
        self.assertEqual(cs.sign_test(0, 5), 2 / 32)  # all 5 one way: 2 of the 32 patterns are as lopsided
        self.assertEqual(cs.sign_test(5, 5), 2 / 32)
        self.assertEqual(cs.sign_test(3, 6), 1.0)  # 2 (20 + 15 + 6 + 1) / 64 > 1, capped
        self.assertEqual(cs.sign_test(1, 6), 2 * (1 + 6) / 64)
        self.assertEqual(cs.sign_test(2, 7), 2 * (1 + 7 + 21) / 128)

    def test_symmetric_and_against_enumeration(self):
        for n in range(11):
            for k in range(n + 1):
                self.assertEqual(cs.sign_test(k, n), cs.sign_test(n - k, n))
                # the patterns whose split of "more" against "fewer" is at least as far from n/2 as k's
                hits = sum(abs(2 * sum(s) - n) >= abs(2 * k - n) for s in itertools.product((0, 1), repeat=n))
                self.assertEqual(cs.sign_test(k, n), hits / 2 ** n, (k, n))


class Tables(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def write(self, name, text):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def run_script(self, *args):
        r = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        return r

    def test_read(self):
        text = table(A[:2], ["1c", "2c"], probes=False).splitlines()
        bogus = "| x | 1 | 2 | 5 | 1e-6 | 1 | 1e-6 | 1 | 0 |"  # a row of the right width that is no collision
        late = "| 9 | 1 | 2 | 5 | 1e-6 | 1 | 1e-6 | 1 | 0 |"  # after the study's summary: not read
        path = self.write("t.md", "\n".join(["grown with ...", *text[:3], bogus, *text[3:], late]) + "\n")
        header, rows = cs.read(path)
        self.assertEqual(header, ["seed", "collision", "N after", "speed [cm/s]", "t_last 1c [s]", "touching 1c",
                                  "t_last 2c [s]", "touching 2c", "disp 2c vs 1c [r0]"])
        self.assertEqual(rows, [["3", "1", "2", "5.0", "4.000e-06", "10", "3.900e-06", "10", "1e-3"],
                                ["3", "2", "3", "5.0", "3.000e-04", "14", "4.000e-04", "16", "1e-3"]])

    def test_no_table_yet(self):
        path = self.write("empty.md", "")
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            self.assertEqual(cs.read(path), (None, []))
        self.assertIn(f"{path} has no closure_study table yet, skipped", err.getvalue())
        r = self.run_script(path, self.write("a.md", table(A, RUNS)))
        self.assertIn("skipped", r.stderr)
        self.assertNotIn("empty.md", r.stdout)
        self.assertIn("a.md: 5 collisions", r.stdout)
        # a header and no collision yet (the study stopped in its first collision)
        header_only = self.write("header.md", table([], RUNS))
        r = self.run_script(header_only)
        self.assertIn(f"{header_only} has no collisions yet, skipped", r.stderr)
        self.assertEqual(r.stdout, "")

    def test_one_file(self):
        path = self.write("a.md", table(A, RUNS))
        out = self.run_script(path).stdout.splitlines()
        # late: collisions 2 (every run), 3 (0.5c), 5 (every run); 4 has t_last = 1e-5 at most
        self.assertIn(f"{path}: 5 collisions, seeds 3-6 (3), late (t_last > 1e-5 s in any run): 3", out)
        # end touching - 1c's: 0.5c 0, -2, +2, 0, +2: 2 more, 1 fewer, p = min(1, 2 (3 + 1) / 8) = 1
        self.assertIn("| 0.5c | 3 | 2 | 1 | +2 | 1.000 |", out)
        # 2c 0, +2, 0, +1, +2: 3 more, 0 fewer, p = 2 / 8
        self.assertIn("| 2c | 3 | 3 | 0 | +5 | 0.250 |", out)
        self.assertIn("| run | collisions | touching at 1e-5 s | L(1.25e-4 s) | L(2.5e-4 s) | L(end) |", out)
        # L at 1.25e-4, 2.5e-4 s, the end, per collision; 1c: (0 0 0) (2 3 4) (0 0 0) (0 0 0) (5 5 5)
        self.assertIn(f"| 1c | 5 | {10 + 10 + 20 + 30 + 35} | +7 | +8 | +9 |", out)
        # 0.5c: (0 0 0) (1 2 2) (1 2 2) (0 0 0) (2 4 6)
        self.assertIn(f"| 0.5c | 5 | {10 + 10 + 20 + 30 + 36} | +4 | +8 | +10 |", out)
        # 2c: (0 0 0) (2 4 5) (0 0 0) (0 0 0) (5 6 7)
        self.assertIn(f"| 2c | 5 | {10 + 11 + 20 + 31 + 35} | +7 | +10 | +12 |", out)
        # same t: L_F(end) - L_1c(end); t scaled: 0.5c L(end) - L_1c(2.5e-4 s), 2c L(2.5e-4 s) - L_1c(end)
        # (by hand: +0.20 +- 0.66, +0.40 +- 0.51, +0.60 +- 0.40, +0.20 +- 0.20)
        same_half, scaled_half = [0, 2 - 4, 2 - 0, 0, 6 - 5], [0, 2 - 3, 2 - 0, 0, 6 - 5]
        same_two, scaled_two = [0, 5 - 4, 0, 0, 7 - 5], [0, 4 - 4, 0, 0, 6 - 5]
        self.assertIn(f"| 0.5c | {pm(same_half)} (t = end, 5 collisions) | {pm(scaled_half)} "
                      f"(t = 0.0005 s vs 0.00025 s) |", out)
        self.assertIn(f"| 2c | {pm(same_two)} (t = end, 5 collisions) | {pm(scaled_two)} "
                      f"(t = 0.00025 s vs 0.0005 s) |", out)
        # the end at 1e-3 s: 2.5e-4 s at 0.5c is 1.25e-4 s at 1c, 1.25e-4 s at 2c is 2.5e-4 s at 1c
        # (+0.20 +- 0.49, -0.20 +- 0.20)
        out = self.run_script("--max-time", "1e-3", path).stdout
        self.assertIn("(end = 0.001 s)", out)
        self.assertIn(f"| {pm([0, 2 - 2, 2 - 0, 0, 4 - 5])} (t = 0.00025 s vs 0.000125 s) |", out)
        self.assertIn(f"| {pm([0, 2 - 3, 0, 0, 5 - 5])} (t = 0.000125 s vs 0.00025 s) |", out)
        # a table without the probe columns has no late-closure table
        self.assertNotIn("Late closures", self.run_script(self.write("old.md", table(A, RUNS, probes=False))).stdout)

    def test_pool(self):
        paths = [self.write("a.md", table(A, RUNS)), self.write("b.md", table(B, ["1c", "0.5c"]))]
        out = self.run_script("--pool", *paths).stdout
        self.assertNotIn("pooled", self.run_script(*paths).stdout)
        pooled = out[out.index("## All files pooled"):].splitlines()
        # b adds 1c (1 1 2) (0 0 0), 0.5c (0 0 0) (0 1 2) to a's sums; 2c is a's alone
        self.assertIn(f"| 1c | 7 | {105 + 48 + 60} | +8 | +9 | +11 |", pooled)
        self.assertIn(f"| 0.5c | 7 | {106 + 48 + 60} | +4 | +9 | +12 |", pooled)
        self.assertIn(f"| 2c | 5 | 107 | +7 | +10 | +12 |", pooled)
        # a's differences and b's (+0.14 +- 0.63, +0.43 +- 0.48)
        same, scaled = [0, -2, 2, 0, 1, 0 - 2, 2 - 0], [0, -1, 2, 0, 1, 0 - 1, 2 - 0]
        self.assertIn(f"| 0.5c | {pm(same)} (t = end, 7 collisions) | {pm(scaled)} "
                      f"(t = 0.0005 s vs 0.00025 s) |", pooled)
        self.assertIn(f"| 2c | {pm([0, 1, 0, 0, 2])} (t = end, 5 collisions) | {pm([0, 0, 0, 0, 1])} "
                      f"(t = 0.00025 s vs 0.0005 s) |", pooled)


class CommittedTables(unittest.TestCase):
    def test_d4_pooled_table_of_the_readme(self):
        """The tables after "`scripts/closure_summary.py --pool FILES`:" in results/validation/README.md."""
        with open(os.path.join(scripts_support.SOURCE_DIR, "results", "validation", "README.md")) as f:
            lines = f.read().splitlines()
        i = lines.index("`scripts/closure_summary.py --pool FILES`:") + 1
        block = []
        while lines[i] == "" or lines[i].startswith("|"):
            block.append(lines[i])
            i += 1
        self.assertEqual(sum(x.startswith("| ") for x in block), 2 + 3 + 2)  # two headers, 3 + 2 rows
        files = sorted(glob.glob(os.path.join(STUDY, "N96_from90_*.md")))
        self.assertEqual(len(files), 2)
        r = subprocess.run([sys.executable, SCRIPT, "--pool", *files], capture_output=True, text=True, check=True)
        self.assertIn("\n".join(block).strip() + "\n", r.stdout[r.stdout.index("## All files pooled"):])


if __name__ == "__main__":
    unittest.main()
