"""scripts/growth_cost_model.py: its time-step rule against the dt that dustagg grow recorded, and its
bookkeeping on a growth made to follow the model exactly (constant q = T_k v_eff,k / a_k), where the model's CPU
time must equal the growth's and its extrapolation has a closed form."""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import scripts_support
import growth_cost_model as gcm

SCRIPT = os.path.join(scripts_support.SCRIPTS, "growth_cost_model.py")


class GrowthCostModel(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.lognormal = os.path.join(cls.dir.name, "lognormal.txt")
        cls.constant = os.path.join(cls.dir.name, "constant.txt")
        cls.meta_l, cls.r_l = scripts_support.grow(cls.lognormal, 6, 3)
        cls.meta_c, cls.r_c = scripts_support.grow(cls.constant, 6, 4, 'monomer.distribution="constant"')

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_time_step_rule_is_the_engines(self):
        # the spheres of a grown file are in order of arrival: collision k moves spheres 0..k
        s = gcm.step_scale(self.meta_l["config"])
        ef = gcm.extreme_factor(self.r_l)
        v_floor = self.meta_l["config"]["stiffness"]["v_floor"]
        self.assertGreater(len(set(self.r_l)), 1)
        for c in self.meta_l["collisions"]:
            dt = s / (ef[c["index"]] * max(c["speed_cm_s"], v_floor))
            self.assertAlmostEqual(dt / c["dt_s"], 1.0, places=12)

    def test_extreme_factor_by_hand(self):
        r = np.array([2.0, 1.0, 4.0])
        np.testing.assert_allclose(gcm.extreme_factor(r), [2 ** 0.5 / 2 ** 1.5, 2 ** 0.5, 2.0])

    def made_to_follow_the_model(self, q=1e-3, cpu=100.0):
        """The constant-radius growth with simulated times q a_k / v_eff,k and steps T_k / dt_k (its recorded dt)."""
        meta = json.loads(json.dumps(self.meta_c))
        cfg = meta["config"]
        mass = 4.0 / 3.0 * math.pi * cfg["material"]["density"] * self.r_c ** 3
        a = np.sqrt(gcm.K_B * cfg["growth"]["T"] / mass)
        for c in meta["collisions"]:
            c["simulated_time_s"] = q * a[c["index"]] / max(c["speed_cm_s"], cfg["stiffness"]["v_floor"])
            c["steps"] = c["simulated_time_s"] / c["dt_s"]
        meta["cpu_time_s"] = cpu
        path = os.path.join(self.dir.name, "model.txt")
        with open(path + ".json", "w") as f:
            json.dump(meta, f)
        np.savetxt(path, np.column_stack([np.zeros((len(self.r_c), 3)), self.r_c]))
        return path

    def run_model(self, path, n):
        r = subprocess.run([sys.executable, SCRIPT, "--N", str(n), "--draws", "50", path], capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r.stdout

    def test_a_growth_that_follows_the_model(self):
        path = self.made_to_follow_the_model()
        out = self.run_model(path, 6)
        row = next(line for line in out.splitlines() if line.startswith(path)).split()
        self.assertEqual(row[1:3], ["6", "100"])
        self.assertEqual(row[4], "1.000")  # model / CPU
        self.assertEqual(row[6:8], ["100", "(0.00)"])  # finished: the model's cost for its radii, in s (days)
        # a random seed of constant radii is this growth again: 100 s, no scatter
        self.assertRegex(out, r"a random seed to N = 6 at P = .*: mean 100 s .* std/mean 0\.000")

    def test_extrapolation_in_closed_form(self):
        # collisions 1..5 moved 2 + ... + 6 = 20 spheres in 100 s; 6..8 move 7 + 8 + 9 = 24 more at the same q
        out = self.run_model(self.made_to_follow_the_model(), 9)
        m = re.search(r"  6  100  \S+  1\.000  \d+%  (\d+)  \(", out)
        self.assertIsNotNone(m, out)
        self.assertEqual(m.group(1), "220")
        self.assertRegex(out, r"a random seed to N = 9 at P = .*: mean 220 s ")


if __name__ == "__main__":
    unittest.main()
