"""scripts/engine_ab.py, the interleaved A/B timing of two bench_engine builds, with two stand-in binaries.

The stand-ins print Google Benchmark's console lines (counters as name=value, rates with k/M prefixes) with a
different rate on every call, and log each call. Checked by hand: the calls alternate A, B, A, B with the filter and
--benchmark_min_time passed on; per benchmark the medians, their ratio and every single value are printed; a
filter that matches nothing and --rounds 0 are errors."""
import os
import re
import stat
import subprocess
import sys
import tempfile
import textwrap
import unittest

import scripts_support

SCRIPT = os.path.join(scripts_support.SCRIPTS, "engine_ab.py")

# one call per line of rates (particle-steps/s) for two benchmarks; google benchmark writes 6.5e6 as "6.5M"
STAND_IN = textwrap.dedent("""\
    #!{python}
    import os, sys
    log, rates = {log!r}, {rates!r}
    calls = open(log).read().count("{name} ") if os.path.exists(log) else 0
    with open(log, "a") as f:
        f.write("{name} " + " ".join(sys.argv[1:]) + "\\n")
    flt = sys.argv[1].split("=", 1)[1]
    if flt == "nothing":
        sys.exit(0)
    small, large = rates[calls]
    print("engine_steps/compact_cutoff/300   4.78 ms   4.73 ms   300 N=300 contacts=1.434k "
          "far_refresh_per_step=266.667u ns_per_particle_step=157.556ns particle_steps_per_s=" + small + "/s")
    print("engine_steps/porous_cutoff/300   2.04 ms   1.96 ms   769 N=300 contacts=197 "
          "far_refresh_per_step=0.0186086 ns_per_particle_step=65.2928ns particle_steps_per_s=" + large + "/s")
""")


class EngineAB(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.log = os.path.join(self.dir.name, "calls.log")
        self.a = self.stand_in("A", [("6M", "14M"), ("8M", "12M"), ("7M", "900k")])
        self.b = self.stand_in("B", [("7.5M", "15M"), ("7M", "15.5M"), ("8M", "16M")])

    def tearDown(self):
        self.dir.cleanup()

    def stand_in(self, name, rates):
        path = os.path.join(self.dir.name, f"bench_{name}")
        with open(path, "w") as f:
            f.write(STAND_IN.format(python=sys.executable, log=self.log, rates=rates, name=name))
        os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
        return path

    def run_ab(self, *extra):
        return subprocess.run([sys.executable, SCRIPT, "--a", self.a, "--b", self.b, *extra],
                              capture_output=True, text=True)

    def test_medians_ratio_and_every_value(self):
        r = self.run_ab("--rounds", "3", "--filter", "cutoff/300$", "--min-time", "0.5")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        rows = {l.split(" | ")[0][2:]: [c.strip(" |") for c in l.split(" | ")[1:]]
                for l in r.stdout.splitlines() if l.startswith("| engine_steps/")}
        # compact: A 6, 8, 7 (median 7), B 7.5, 7, 8 (median 7.5), B / A = 1.07
        self.assertEqual(rows["engine_steps/compact_cutoff/300"],
                         ["7.00e6", "7.50e6", "1.07", "6.00, 8.00, 7.00", "7.50, 7.00, 8.00"])
        # porous: A 14, 12, 0.9 (the k prefix; median 12), B 15, 15.5, 16 (median 15.5), B / A = 1.29
        self.assertEqual(rows["engine_steps/porous_cutoff/300"],
                         ["12.00e6", "15.50e6", "1.29", "14.00, 12.00, 0.90", "15.00, 15.50, 16.00"])
        self.assertIn("rounds = 3, interleaved A, B", r.stdout)
        with open(self.log) as f:
            calls = f.read().splitlines()
        self.assertEqual([c.split()[0] for c in calls], ["A", "B"] * 3)
        for c in calls:
            self.assertEqual(c.split()[1:], ["--benchmark_filter=cutoff/300$", "--benchmark_min_time=0.5"])

    def test_a_filter_that_matches_nothing(self):
        r = self.run_ab("--rounds", "1", "--filter", "nothing")
        self.assertNotEqual(r.returncode, 0)
        self.assertRegex(r.stderr, re.escape(f"engine_ab: no benchmark of {self.a} matched 'nothing'"))

    def test_no_rounds(self):
        r = self.run_ab("--rounds", "0")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--rounds must be at least 1", r.stderr)
        self.assertFalse(os.path.exists(self.log))


if __name__ == "__main__":
    unittest.main()
