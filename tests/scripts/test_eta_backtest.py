"""scripts/eta_backtest.py on made-up growths whose ratios are known: steps and time steps constant (both
estimates exact), and steps growing linearly (eta from the last 20 runs low, by a ratio worked out here)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import scripts_support

SCRIPT = os.path.join(scripts_support.SCRIPTS, "eta_backtest.py")


class EtaBacktest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def growth(self, name, steps, dt, m=1):
        """A sidecar of collisions 1..len(steps) with these steps and time steps, max_time 5e-4 s."""
        path = os.path.join(self.dir.name, name)
        recs = [{"index": k + 1, "steps": s, "dt_s": d} for k, (s, d) in enumerate(zip(steps, dt))]
        with open(path + ".json", "w") as f:
            json.dump({"M": m, "config": {"collision": {"max_time": 5e-4}}, "collisions": recs}, f)
        return path

    def rows(self, *args):
        r = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        return {int(c[3]): (float(c[4]), float(c[5])) for c in
                (line.split("|") for line in r.stdout.splitlines()[2:])}

    def test_constant_collisions_are_estimated_exactly(self):
        # every collision runs to the cap at dt = 1e-11 s: 5e7 steps
        path = self.growth("const", [50_000_000] * 60, [1e-11] * 60)
        self.assertEqual(self.rows(path, "--at", "10", "30", "59"), {10: (1.0, 1.0), 30: (1.0, 1.0), 59: (1.0, 1.0)})

    def test_growing_collisions(self):
        # steps_k = 1000 k: at n the last 20 average 1000 (n - 9.5), the work to come is sum 1000 k (k + 1)
        L = 100
        path = self.growth("linear", [1000 * k for k in range(1, L + 1)], [1e-11] * L)
        for n in (30, 60):
            spheres = sum(k + 1 for k in range(n + 1, L + 1))
            taken = sum(1000 * k * (k + 1) for k in range(n + 1, L + 1))
            eta = 1000 * (n - 9.5) * spheres
            cap = 5e-4 / 1e-11 * spheres
            self.assertEqual(self.rows(path, "--at", str(n))[n], (round(eta / taken, 2), round(cap / taken, 2)))
        self.assertLess(self.rows(path, "--at", "30")[30][0], 0.7)  # a case where eta does run low

    def test_fragment_growths_are_refused(self):
        r = subprocess.run([sys.executable, SCRIPT, self.growth("frag", [1] * 5, [1e-11] * 5, m=5)],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("M = 5", r.stderr)


if __name__ == "__main__":
    unittest.main()
