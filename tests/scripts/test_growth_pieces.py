"""scripts/growth_pieces.py: the cost of a growth run in pieces and its extrapolation, on a made-up growth whose
numbers are worked out by hand."""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

import scripts_support

SCRIPT = os.path.join(scripts_support.SCRIPTS, "growth_pieces.py")


def collision(k):
    """Collision k (from 1) of the made-up growth: 1000 k steps, every other one to the cap."""
    return {"index": k, "steps": 1000 * k, "settled": k % 2 == 0, "simulated_time_s": 1e-4 * k, "speed_cm_s": 2.0 * k}


class GrowthPieces(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.base = os.path.join(self.dir.name, "N10_seed1.txt")

    def tearDown(self):
        self.dir.cleanup()

    def write(self, pieces, m=1, used=6):
        """A checkpoint after `used` projectiles of a growth to N = 10, and its pieces file."""
        with open(self.base + ".partial.json", "w") as f:
            json.dump({"N": 10, "M": m, "projectiles_used": used, "collisions": [collision(k) for k in range(1, used)]}, f)
        with open(self.base + ".pieces.tsv", "w") as f:
            f.write("# N\tcpu_so_far_s\trun\n")
            f.writelines(f"{n}\t{cpu}\t{what}\n" for n, cpu, what in pieces)

    def run_script(self, *extra):
        return subprocess.run([sys.executable, SCRIPT, self.base, *extra], capture_output=True, text=True)

    def test_table_and_extrapolation(self):
        self.write([(1, 0.0, "start"), (4, 30.0, "run a"), (6, 70.0, "run b")])
        r = self.run_script()
        self.assertEqual(r.returncode, 0, r.stderr)
        # run a: collisions 1-3 move 2 + 3 + 4 = 9 spheres in 30 s; 1000*2 + 2000*3 + 3000*4 = 20000 particle-steps;
        # collisions 1 and 3 ran to the cap; mean simulated time 2e-4 s, mean speed 4 cm/s
        self.assertIn("| run a | 1-3 (3) | 30 | 0.2 | 30 | 2.00e3 (2.00e3; 1.00e3-3.00e3) | 2 | 2.0e-4 | 4.0 "
                      "| 6.67e2 | 3.33 |", r.stdout)
        # run b: collisions 4-5 move 5 + 6 = 11 spheres in 40 s; 4000*5 + 5000*6 = 50000 particle-steps
        self.assertIn("| run b | 4-5 (2) | 40 | 0.3 | 70 |", r.stdout)
        self.assertIn("| 1.25e3 | 3.64 |", r.stdout)
        # all pieces: 20 spheres in 70 s = 3.5 s per sphere; collisions 6-9 still to come move 7 + 8 + 9 + 10 = 34
        # spheres: 119 s, and 189 s for the whole growth
        m = re.search(r"the 4 collisions to N = 10 need (\d+) s \(([\d.]+) days\): ([\d.]+) days", r.stdout)
        self.assertIsNotNone(m, r.stdout)
        self.assertEqual(m.group(1), "119")
        self.assertEqual(m.group(3), f"{189 / 86400:.2f}")
        self.assertIn("3.50 s of CPU per sphere in motion of collisions 1-5", r.stdout)

    def test_extrapolates_to_another_N(self):
        self.write([(1, 0.0, "start"), (6, 70.0, "run")])
        r = self.run_script("--N", "9")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("the 3 collisions to N = 9 need 84 s", r.stdout)  # 3.5 * (7 + 8 + 9)
        r = self.run_script("--N", "7")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("the 1 collision to N = 7 needs 24 s", r.stdout)  # 3.5 * 7

    def test_a_checkpoint_past_the_last_piece_is_pointed_out(self):
        self.write([(1, 0.0, "start"), (4, 30.0, "run a")])
        r = self.run_script()
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("The sidecar is at N = 6, past the last piece", r.stdout)

    def test_inconsistent_pieces_are_an_error(self):
        self.write([(1, 0.0, "start"), (4, 30.0, "a"), (4, 40.0, "b")])
        r = self.run_script()
        self.assertEqual(r.returncode, 1)
        self.assertIn("N 4 does not follow 4", r.stderr)
        self.write([(1, 0.0, "start"), (7, 30.0, "a")])
        r = self.run_script()
        self.assertEqual(r.returncode, 1)
        self.assertIn("goes to N = 7, the sidecar to 6", r.stderr)

    def test_fragment_growths_and_missing_files_are_refused(self):
        self.write([(1, 0.0, "start"), (6, 70.0, "run")], m=5)
        r = self.run_script()
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("only monomer growths (M = 1)", r.stderr)
        r = subprocess.run([sys.executable, SCRIPT, self.base + "x"], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no sidecar", r.stderr)
        self.write([(1, 0.0, "start"), (6, 70.0, "run")])
        os.remove(self.base + ".pieces.tsv")
        r = self.run_script()
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(f"no pieces file {self.base}.pieces.tsv", r.stderr)
        self.assertNotIn("Traceback", r.stderr)


if __name__ == "__main__":
    unittest.main()
