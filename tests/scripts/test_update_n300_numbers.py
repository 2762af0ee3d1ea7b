"""results/growth_benchmark_runs/update_n300_numbers.py, on a copy of the repository's N = 300 data and docs.

- The docs are its fixed point: run with the label of the cost model's last history row and the dates of the
  latest host's row, it rewrites README.md, results/growth_benchmark.md and the cost model's N300.txt byte for byte.
  So every number it carries agrees with the data, and every pattern it looks for still matches the text.
- A finished growth whose pieces file lacks its last piece (so that it does not end at the growth's N) stops it
  before any file is written.
- A pattern that no longer matches stops it before any file is written.
- Both seeds finished are written as finished (their CPU times, "Finished at N = ..", the N = 300 section's heading
  and account of the runs, the commands on the finished files), and that text is again its fixed point. (Both
  growths finished on 2026-12-25, and the docs are in that form since. The forms for a seed in progress, which the
  script wrote while the growths ran, were tested on the data of then: this file at commit c4fbbcb.)
- A finished seed 2 with seed 1 in progress (its text is not written) stops it with a message that says so, before any
  file is written.

The copy is of the working tree. While a growth runs, its checkpoint can be a collision ahead of its pieces file;
the docs are then not yet written for it, and the two fixed-point tests are skipped."""
import os
import difflib
import json
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import scripts_support
from growth_pieces import read_pieces

R = "results/growth_benchmark_runs"
K = f"{R}/partial/kinetic"
# each N = 300 seed as a checkpoint (.partial) or, once finished, as the grown file
DATA = [*(f"{K}/N300_seed{k}.txt{ext}" for k in (1, 2) for ext in (".partial", ".partial.json", "", ".json",
                                                                     ".pieces.tsv")),
        f"{R}/kinetic_N100/N100_seed3.txt", f"{R}/kinetic_N100/N100_seed3.txt.json"]
DOCS = ["README.md", "results/growth_benchmark.md", f"{R}/cost_model/N300.txt"]
SCRIPT = f"{R}/update_n300_numbers.py"


def read(root, path):
    with open(os.path.join(root, path)) as f:
        return f.read()


def arguments(doc):
    """The label of the cost model's last history row and the sessions of the last row of "Hosts"."""
    i = doc.index("| checkpoints (UTC) | seed 1 at N |")
    label = doc[i:doc.index("\n\n", i)].splitlines()[-1].split("|")[1].strip()
    i = doc.index("| host, as `/proc/cpuinfo` names it |")
    sessions = doc[i:doc.index("\n\n", i)].splitlines()[-1].split("|")[2].strip()
    return label, sessions


class UpdateN300Numbers(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.root = self.dir.name
        for path in DATA + DOCS + [SCRIPT]:
            if path in DATA and not os.path.exists(os.path.join(scripts_support.SOURCE_DIR, path)):
                continue  # the other form of a growth
            os.makedirs(os.path.dirname(os.path.join(self.root, path)), exist_ok=True)
            shutil.copy(os.path.join(scripts_support.SOURCE_DIR, path), os.path.join(self.root, path))
        shutil.copytree(scripts_support.SCRIPTS, os.path.join(self.root, "scripts"),
                        ignore=shutil.ignore_patterns("__pycache__"))
        self.label, self.sessions = arguments(read(self.root, "results/growth_benchmark.md"))

    def tearDown(self):
        self.dir.cleanup()

    def update(self):
        return subprocess.run([sys.executable, SCRIPT, self.label, self.sessions], cwd=self.root,
                              capture_output=True, text=True)

    def pieces(self, k):
        """growth_pieces.py's report on seed k: of its checkpoint, or of the finished file."""
        path = f"{K}/N300_seed{k}.txt"
        if os.path.exists(os.path.join(self.root, path + ".partial")):
            path += ".partial"
        return subprocess.run([sys.executable, "scripts/growth_pieces.py", path],
                              cwd=self.root, capture_output=True, text=True, check=True).stdout

    def assert_a_second_run_changes_nothing(self):
        before = {p: read(self.root, p) for p in DOCS}
        r = self.update()
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        for p in DOCS:
            self.assertEqual(read(self.root, p), before[p], f"{p} changed on a second run")

    def skip_while_a_growth_runs(self):
        for k in (1, 2):
            if "past the last piece" in self.pieces(k):
                self.skipTest(f"seed {k}'s checkpoint is past its pieces file (a growth is running)")

    def test_the_docs_are_its_fixed_point(self):
        self.skip_while_a_growth_runs()
        before = {p: read(self.root, p) for p in DOCS}
        r = self.update()
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("by hand:", r.stdout)
        for p in DOCS:
            diff = "".join(difflib.unified_diff(before[p].splitlines(True), read(self.root, p).splitlines(True),
                                                f"{p} (as committed)", f"{p} (as the script makes it)"))
            self.assertEqual(diff, "", f"{p} differs from what the script makes of the data")

    def finish(self, k):
        """Make seed k look finished where its pieces end: the checkpoint renamed to the finished file, its sidecar
        complete with N = the last piece's N."""
        base = os.path.join(self.root, f"{K}/N300_seed{k}.txt")
        with open(base + ".partial.json") as f:
            meta = json.load(f)
        last = read_pieces(os.path.join(self.root, f"{K}/N300_seed{k}.txt.pieces.tsv"))[-1][0]
        meta["N"], meta["projectiles_used"], meta["complete"] = last, last, True
        meta["collisions"] = [c for c in meta["collisions"] if c["index"] < meta["N"]]
        with open(base + ".json", "w") as f:
            json.dump(meta, f)
        os.rename(base + ".partial", base)
        os.remove(base + ".partial.json")
        self.assertIn("Finished at N = ", self.pieces(k))

    def test_a_finished_growth_whose_pieces_end_short_stops_it_before_writing(self):
        for k in (1, 2):
            if os.path.exists(os.path.join(self.root, f"{K}/N300_seed{k}.txt.partial")):
                self.finish(k)
        path = os.path.join(self.root, f"{K}/N300_seed2.txt.pieces.tsv")
        lines = read(self.root, path).splitlines(keepends=True)
        last = max(i for i, l in enumerate(lines) if l.strip() and not l.startswith("#"))
        with open(path, "w") as f:
            f.writelines(lines[:last] + lines[last + 1:])  # seed 2's last piece dropped
        before = {p: read(self.root, p) for p in DOCS}
        r = self.update()
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("seed 2's file is the finished one, but its pieces do not end at its N", r.stderr)
        for p in DOCS:
            self.assertEqual(read(self.root, p), before[p], f"{p} was written")

    def test_a_pattern_that_no_longer_matches_stops_it_before_writing(self):
        md = os.path.join(self.root, "results/growth_benchmark.md")
        text = read(self.root, "results/growth_benchmark.md")
        self.assertEqual(len(re.findall(r"## Summary \(\d{4}-\d\d-\d\d\)", text)), 1)
        with open(md, "w") as f:
            f.write(re.sub(r"## Summary \(\d{4}-\d\d-\d\d\)", "## Summary", text))
        before = {p: read(self.root, p) for p in DOCS}
        r = self.update()
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("AssertionError", r.stderr)
        self.assertIn("Summary", r.stderr)
        for p in DOCS:
            self.assertEqual(read(self.root, p), before[p], f"{p} was written")

    def test_both_seeds_finished_are_written_as_finished(self):
        self.skip_while_a_growth_runs()
        for k in (1, 2):
            if os.path.exists(os.path.join(self.root, f"{K}/N300_seed{k}.txt.partial")):
                self.finish(k)
        m = {k: re.search(r"Finished at N = (\d+): (\d+) s of CPU \(([\d.]+) days\)", self.pieces(k)).groups()
             for k in (1, 2)}
        (n1, cpu1, days1), (n2, cpu2, days2) = m[1], m[2]
        r = self.update()
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        readme, md = read(self.root, "README.md"), read(self.root, "results/growth_benchmark.md")
        self.assertIn(f"(two growths took {days1} and {days2} days)", readme)
        self.assertIn(f"| 300 | 2 | seed 1: **{cpu1} s = {days1} days**; seed 2: **{cpu2} s = {days2} days** (model: ",
                      md)
        self.assertIn(f"| 300 | seed 1: {cpu1} s = {days1} days; seed 2: {cpu2} s = {days2} days |", md)
        self.assertIn(f"- Seed 1 took **{days1} days** and seed 2 **{days2} days**; the model gives", md)
        self.assertIn(f"and its whole growth\n  took {days2} days (model: ", md)
        self.assertIn("**The defaults to N = 300, seed 1, finished on ", md)
        self.assertIn(f" UTC, when it reached N = {n1} (aggregate\n`N300_seed1.txt`", md)
        self.assertIn("scripts/eta_backtest.py $R/partial/kinetic/N300_seed1.txt $R/partial/kinetic/N300_seed2.txt ", md)
        seed1 = md[md.index("Pieces of `N300_seed1.txt`"):md.index("Pieces of `N300_seed2.txt`")]
        self.assertIn(f"\nFinished at N = {n1}: {cpu1} s of CPU", seed1)
        self.assertNotIn("\nAt N = ", seed1)
        self.assertIn("\n## The defaults at N = 300\n", md)
        self.assertIn("**Seed 2, finished on ", md)
        self.assertIn(f"`N300_seed2.txt.pieces.tsv`; it reached N = {n2} on ", md)
        self.assertNotIn("N300_seed2.txt.partial\n", md)  # the commands name the finished file
        self.assertIn(f"measured below: two seeds, {days1} and {days2}\ndays)", md)
        self.assertNotIn("seed 2 in progress", md)
        self.assertNotIn("seed 2 so far", md)
        self.assertIn(f"seed 1 finished at N = {n1}, seed 2 finished at N = {n2})\n",
                      read(self.root, f"{R}/cost_model/N300.txt"))
        seed2 = md[md.index("Pieces of `N300_seed2.txt`"):]
        self.assertIn(f"\nFinished at N = {n2}: {cpu2} s of CPU", seed2)
        self.assert_a_second_run_changes_nothing()  # the finished form is its fixed point

    def test_a_finished_seed_2_before_seed_1_stops_it_before_writing(self):
        # (seed 1 is finished here; a seed 1 made to look in progress again, with seed 2 finished)
        path = os.path.join(self.root, f"{K}/N300_seed1.txt")
        if not os.path.exists(path + ".partial"):
            os.rename(path, path + ".partial")
            os.rename(path + ".json", path + ".partial.json")
        if os.path.exists(os.path.join(self.root, f"{K}/N300_seed2.txt.partial")):
            self.finish(2)
        before = {p: read(self.root, p) for p in DOCS}
        r = self.update()
        self.assertEqual(r.returncode, 1)
        self.assertIn("seed 2 has finished before seed 1", r.stderr)
        for p in DOCS:
            self.assertEqual(read(self.root, p), before[p], f"{p} was written")

if __name__ == "__main__":
    unittest.main()
