"""scripts/coordination_by_gap.py: its count at f = 1 is dustagg's coordination metric (an independent
all-pairs count in numpy against the C++ one in the sidecar), the counts grow with f, and a made-up chain has the
closed-form values."""
import os
import tempfile
import unittest

import numpy as np

import scripts_support
import coordination_by_gap as cg


class CoordinationByGap(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def test_f_1_is_the_coordination_metric(self):
        for seed in (1, 2):
            path = os.path.join(self.dir.name, f"g{seed}.txt")
            meta, _ = scripts_support.grow(path, 8, seed)
            counts = cg.coordination(path, cg.FACTORS)
            self.assertAlmostEqual(counts[0], meta["metrics"]["coordination"], places=12)
            self.assertEqual(counts, sorted(counts))
            self.assertGreaterEqual(counts[0], 2 * 7 / 8)  # one connected aggregate: at least N - 1 contacts

    def test_chain_by_hand(self):
        # spheres of radius 1 on a line, radii sums 2: pair (0, 1) at d = 2 exactly (not d < 2, but < 2.002),
        # (1, 2) at 1.99 (overlapping), (2, 3) at 2.01 (< 2.02 from f = 1.01 on); the rest are far apart
        path = os.path.join(self.dir.name, "chain.txt")
        np.savetxt(path, [[0, 0, 0, 1], [2.0, 0, 0, 1], [3.99, 0, 0, 1], [6.0, 0, 0, 1]])
        self.assertEqual(cg.coordination(path, [1.0, 1.001, 1.01, 1.1]), [0.5, 1.0, 1.5, 1.5])


if __name__ == "__main__":
    unittest.main()
