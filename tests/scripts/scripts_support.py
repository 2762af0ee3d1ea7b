"""Imported first by the script tests: puts the repository's scripts/ on sys.path, names the dustagg binary
(DUSTAGG_BINARY, set by ctest) and grows the small aggregates that some tests read."""
import json
import os
import subprocess
import sys

import numpy as np

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPTS = os.path.join(SOURCE_DIR, "scripts")
sys.path.insert(0, SCRIPTS)
BINARY = os.environ.get("DUSTAGG_BINARY", os.path.join(SOURCE_DIR, "build", "release", "dustagg"))


def grow(path, n, seed, *overrides):
    """dustagg grow --N n --seed seed into path (with --set overrides); its sidecar and its radii in order of
    arrival."""
    cmd = [BINARY, "grow", "--N", str(n), "--seed", str(seed), "--out", path, "--quiet"]
    for o in overrides:
        cmd += ["--set", o]
    subprocess.run(cmd, check=True)
    with open(path + ".json") as f:
        return json.load(f), np.loadtxt(path, ndmin=2)[:, 3]
