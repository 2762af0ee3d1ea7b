"""Imported first by the script tests: puts the repository's scripts/ on sys.path, and names the dustagg binary
(DUSTAGG_BINARY, set by ctest) for the tests that run it."""
import os
import sys

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPTS = os.path.join(SOURCE_DIR, "scripts")
sys.path.insert(0, SCRIPTS)
BINARY = os.environ.get("DUSTAGG_BINARY", os.path.join(SOURCE_DIR, "build", "release", "dustagg"))
