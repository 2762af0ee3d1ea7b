"""scripts/timestep_summary.py on a real growth: the rule dt v_eff = (c dmax / sqrt(kappa)) r_min^(3/2) /
r_max^(1/2) holds for every collision, and the script does fail (status 1) when told a wrong v_floor."""
import os
import re
import subprocess
import sys
import tempfile
import unittest

import scripts_support

SCRIPT = os.path.join(scripts_support.SCRIPTS, "timestep_summary.py")


class TimestepSummary(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.path = os.path.join(cls.dir.name, "g.txt")
        cls.meta, cls.radius = scripts_support.grow(cls.path, 8, 5)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def run_script(self, *extra):
        return subprocess.run([sys.executable, SCRIPT, self.path, *extra], capture_output=True, text=True)

    def test_the_rule_holds(self):
        r = self.run_script()
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        worst = float(re.search(r"from c dmax / sqrt\(kappa\): (\S+)", r.stdout).group(1))
        self.assertLess(worst, 1e-12)
        # one stretch per change of (r_min, r_max) over the spheres in motion; they cover collisions 1-7
        stretches = re.findall(r"^\s*(\d+)-(\d+)\s", r.stdout, re.M)
        self.assertEqual(int(stretches[0][0]), 1)
        self.assertEqual(int(stretches[-1][1]), 7)
        changes = sum(1 for k in range(2, 8) if min(self.radius[:k + 1]) != min(self.radius[:k])
                      or max(self.radius[:k + 1]) != max(self.radius[:k]))
        self.assertEqual(len(stretches), 1 + changes)

    def test_a_wrong_floor_is_caught(self):
        # with v_floor far above every impact speed, dt v_eff no longer follows the radii
        self.assertGreater(100.0, max(c["speed_cm_s"] for c in self.meta["collisions"]))
        self.assertEqual(self.run_script("--v-floor", "100").returncode, 1)


if __name__ == "__main__":
    unittest.main()
