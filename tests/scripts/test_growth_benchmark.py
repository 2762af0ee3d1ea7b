"""scripts/growth_benchmark.py with the real dustagg: a growth run in pieces (--stop-after, resumed) keeps its
pieces file and session log right, ends in the aggregate of an uninterrupted run, and its table has the sidecar's
numbers; the session log drops exactly dustagg grow's "in progress" lines."""
import filecmp
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import scripts_support
import growth_benchmark as gb

SCRIPT = os.path.join(scripts_support.SCRIPTS, "growth_benchmark.py")


def bench(out, *args):
    return subprocess.run([sys.executable, SCRIPT, "--binary", scripts_support.BINARY, "--seed", "1", "--out", out, *args],
                          capture_output=True, text=True)


def data_lines(path):
    with open(path) as f:
        return [line.rstrip("\n").split("\t") for line in f if not line.startswith("#")]


class GrowthBenchmark(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.dir.name, "pieces")
        self.log = os.path.join(self.dir.name, "session.log")

    def tearDown(self):
        self.dir.cleanup()

    def test_a_growth_in_pieces(self):
        # --stop-after 0.0001 s: each run stops after its first collision, with the status 3 that says "go on"
        for _ in range(2):
            r = bench(self.out, "--sizes", "4", "--stop-after", "0.0001", "--session-log", self.log, "--piece-note", "note x")
            self.assertEqual(r.returncode, 3, r.stderr)
            self.assertIn("run the same command again to go on", r.stderr)
        r = bench(self.out, "--sizes", "4", "--session-log", self.log, "--piece-note", "note x")
        self.assertEqual(r.returncode, 0, r.stderr)
        path = os.path.join(self.out, "N4_seed1.txt")
        with open(path + ".json") as f:
            meta = json.load(f)
        self.assertTrue(meta["complete"])

        pieces = data_lines(path + ".pieces.tsv")
        self.assertEqual([p[0] for p in pieces], ["1", "2", "3", "4"])
        self.assertEqual(pieces[0][1:], ["0.0", "start"])
        self.assertEqual(pieces[-1][1], f"{meta['cpu_time_s']:.1f}")
        cpu = [float(p[1]) for p in pieces]
        self.assertEqual(cpu, sorted(cpu))
        for p in pieces[1:]:
            self.assertRegex(p[2], r"^\d{4}-\d\d-\d\d \d\d:\d\d-.* UTC, dustagg .*, note x$")

        with open(self.log) as f:
            headers = [line for line in f if line.startswith("# session of ")]
        self.assertEqual([h.split("; ")[-1].strip() for h in headers],
                         ["started at N = 1, stopped at N = 2", "resumed at N = 2, stopped at N = 3",
                          "resumed at N = 3, stopped at N = 4"])

        # a resumed run equals an uninterrupted one
        whole = os.path.join(self.dir.name, "whole")
        r2 = bench(whole, "--sizes", "4")
        self.assertEqual(r2.returncode, 0, r2.stderr)
        self.assertTrue(filecmp.cmp(path, os.path.join(whole, "N4_seed1.txt"), shallow=False))

        # the table: 3 collisions and their total steps, from the sidecar
        steps = sum(c["steps"] for c in meta["collisions"])
        row = next(line for line in r.stdout.splitlines() if line.startswith("| 4 |"))
        cells = [c.strip() for c in row.strip("|").split("|")]
        self.assertEqual(cells[4], "3")
        self.assertEqual(cells[5], f"{steps:.3g}")

        # the growth's pieces, read back by growth_pieces.py
        t = subprocess.run([sys.executable, os.path.join(scripts_support.SCRIPTS, "growth_pieces.py"), path],
                           capture_output=True, text=True)
        self.assertEqual(t.returncode, 0, t.stderr)
        # the total CPU time, to the pieces file's 0.1 s and rounded to 1 s (so not always meta's own rounding)
        finished = re.search(r"Finished at N = 4: (\d+) s of CPU", t.stdout)
        self.assertIsNotNone(finished, t.stdout)
        self.assertLessEqual(abs(int(finished.group(1)) - meta["cpu_time_s"]), 0.6, t.stdout)

    def test_a_larger_size_extends_a_finished_smaller_one(self):
        self.assertEqual(bench(self.out, "--sizes", "3").returncode, 0)
        r = bench(self.out, "--sizes", "3", "5", "--session-log", self.log)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("N = 5 goes on from " + os.path.join(self.out, "N3_seed1.txt") + " (--extend)", r.stderr)
        with open(os.path.join(self.out, "N3_seed1.txt.json")) as f:
            cpu3 = json.load(f)["cpu_time_s"]
        pieces = data_lines(os.path.join(self.out, "N5_seed1.txt.pieces.tsv"))
        self.assertEqual(pieces[0], ["3", f"{cpu3:.1f}", "start"])
        self.assertEqual(pieces[-1][0], "5")
        self.assertEqual(len([line for line in r.stdout.splitlines() if re.match(r"\| [35] \|", line)]), 2)

    def start_and_signal(self, sig, nohup=False):
        """The script growing N = 30, sent sig (to it alone) once the growth's checkpoint is there; the script's
        process, its growth's path. nohup: started with SIGHUP ignored."""
        preexec = (lambda: signal.signal(signal.SIGHUP, signal.SIG_IGN)) if nohup else None
        proc = subprocess.Popen([sys.executable, SCRIPT, "--binary", scripts_support.BINARY, "--seed", "1", "--out",
                                 self.out, "--sizes", "30", "--session-log", self.log],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=preexec)
        path = os.path.join(self.out, "N30_seed1.txt")
        deadline = time.monotonic() + 60
        while not os.path.exists(path + ".partial") and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.005)
        proc.send_signal(sig)
        return proc, path

    def test_sigterm_to_the_script_alone_stops_its_growth(self):
        # `kill PID` of the script: the growth it started is sent SIGTERM (5 s later) and stops, keeping its
        # checkpoint; the session log has the run's header and dustagg's stop line
        self.check_stopped_by(signal.SIGTERM)

    def test_sighup_to_the_script_stops_its_growth_the_same_way(self):
        # the script's terminal gone: before, the script died at once and its session log lacked the piece
        self.check_stopped_by(signal.SIGHUP)

    def test_sighup_under_nohup_is_ignored(self):
        proc, path = self.start_and_signal(signal.SIGHUP, nohup=True)
        time.sleep(1.0)
        going = proc.poll() is None
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=120)
        self.assertTrue(going, f"the script ended at a SIGHUP under nohup: {err}")
        self.assertEqual(proc.returncode, 3, err)

    def check_stopped_by(self, sig):
        proc, path = self.start_and_signal(sig)
        out, err = proc.communicate(timeout=120)
        self.assertEqual(proc.returncode, 3, err)
        self.assertIn("growth_benchmark: N = 30 stopped (a time limit or a signal)", err)
        self.assertTrue(os.path.exists(path + ".partial"), err)
        with open(self.log) as f:
            log = f.read()
        self.assertRegex(log, r"# session of .*; started at N = 1, stopped at N = \d+\n")
        self.assertIn("dustagg: stopped (SIGTERM)", log)

    def test_a_script_killed_outright_stops_its_growth(self):
        # SIGKILL to the script: its growth (stderr the script's, /dev/null here: no --session-log) gets SIGTERM as
        # its parent-death signal and stops, keeping its checkpoint, instead of growing on without the script
        proc = subprocess.Popen([sys.executable, SCRIPT, "--binary", scripts_support.BINARY, "--seed", "1", "--out",
                                 self.out, "--sizes", "30"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        path = os.path.join(self.out, "N30_seed1.txt")
        deadline = time.monotonic() + 60
        while not os.path.exists(path + ".partial") and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.005)
        proc.kill()
        proc.wait()
        growth = ["pgrep", "-f", f"out {path} "]
        deadline = time.monotonic() + 60
        while subprocess.run(growth, capture_output=True).returncode == 0 and time.monotonic() < deadline:
            time.sleep(0.05)
        going = subprocess.run(growth, capture_output=True).returncode == 0
        subprocess.run(["pkill", "-KILL", "-f", f"out {path} "])  # a growth still going (the test failed) goes
        self.assertFalse(going, "the growth went on without its script")
        self.assertTrue(os.path.exists(path + ".partial"))
        self.assertFalse(os.path.exists(path))

    def test_session_log_drops_exactly_the_progress_lines(self):
        # dustagg grow's own progress lines (one every 0.01 s of wall time), not a copy of their format
        p = subprocess.run([scripts_support.BINARY, "grow", "--N", "3", "--seed", "1", "--out",
                            os.path.join(self.dir.name, "g.txt"), "--progress-every", "0.01"],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        lines = p.stderr.splitlines(keepends=True)
        progress = [line for line in lines if "in progress" in line]
        self.assertGreater(len(progress), 0)
        gb.record_session_log(self.log, (1, 0.0), (3, 1.0), "what", lines)
        with open(self.log) as f:
            kept = f.readlines()
        self.assertEqual(kept, ["# session of what; started at N = 1, stopped at N = 3\n"]
                         + [line for line in lines if line not in progress])


if __name__ == "__main__":
    unittest.main()
