#!/usr/bin/python3
"""Growth benchmark: wall time and steps per collision to grow aggregates by
monomers (defaults: 1000 K, lognormal radii), one run per size, one core each.

Grows `dustagg grow --N n --seed S` for each n of `--sizes` into `--out`
(finished runs are kept and reused, so an interrupted benchmark resumes; a
larger size goes on from the largest finished smaller one of the same seed
with `dustagg grow --extend`, which gives the same aggregate as a growth from
scratch, and its times are those of the whole growth) and prints a Markdown
table: wall time, CPU time (one core's cost; also right on a shared machine),
collisions, total steps, mean and median steps per collision, collisions that ran to max_time, mean particle-steps per second
(sum over collisions of N x steps / CPU time, or / wall time for files that
predate cpu_time_s).

Each run that gets a growth further appends a line to FILE.pieces.tsv (N at
its stop, the growth's CPU time so far, when, the binary and the host; the
file starts with where the growth started), from which
`scripts/growth_pieces.py FILE` tables the cost of a growth run in pieces.
With `--session-log LOG` the run also appends to LOG a header line (when,
the binary, the host, the note, N at its start and stop) and what dustagg
grow wrote to stderr, less its minute-by-minute "in progress" lines: the
work log of a growth run in pieces, one block per run. SIGTERM, Ctrl-C or a
hang-up (SIGHUP, not under nohup) to this script stops its dustagg grow as one to dustagg does (inside the
collision, kept; scripts/stop_forwarding.py), with the piece recorded and
exit status 3. Killed outright (SIGKILL), it records nothing, but its
dustagg grow still stops the same way (on Linux).

Aggregates grown elsewhere (e.g. the aggregates of a fragment library, which
are grown the same way) are summarised with `--files A.txt B.txt ...`.

Example (the recorded benchmark, results/growth_benchmark.md):
  scripts/growth_benchmark.py --sizes 30 100 300 --out /tmp/gbench
  scripts/growth_benchmark.py --files lib/aggregate_001.txt
"""
import argparse
import datetime
import json
import os
import platform
import re
import shlex
import subprocess
import sys

import stop_forwarding


def finished(path):
    """Whether the growth into path is finished (its sidecar says complete)."""
    if not os.path.exists(path + ".json"):
        return False
    with open(path + ".json") as f:
        return bool(json.load(f).get("complete"))


def largest_finished_below(out, n, seed):
    """The finished growth N{m}_seed{seed}.txt in out with the largest m < n, or None."""
    sizes = [int(m.group(1)) for m in (re.fullmatch(rf"N(\d+)_seed{seed}\.txt", f) for f in os.listdir(out)) if m]
    below = [m for m in sizes if m < n and finished(os.path.join(out, f"N{m}_seed{seed}.txt"))]
    return os.path.join(out, f"N{max(below)}_seed{seed}.txt") if below else None


def sidecar(path):
    """The sidecar of the growth into path: its checkpoint's (path.partial.json) while it is under way, else
    path.json; None if neither exists."""
    return next((f for f in (path + ".partial.json", path + ".json") if os.path.exists(f)), None)


def growth_state(path):
    """(projectiles used, CPU time so far) of the growth into path: its checkpoint, or the finished file."""
    f = sidecar(path)
    if f is None:
        return None
    with open(f) as fh:
        j = json.load(fh)
    return j["projectiles_used"], j.get("cpu_time_s")


def host_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def run_description(started, binary, note):
    """When (from started to now, UTC), which binary, which host and the note: one run of a growth."""
    now = datetime.datetime.now(datetime.timezone.utc)
    when = f"{started:%Y-%m-%d %H:%M}-{now:%H:%M} UTC" if started.date() == now.date() else \
        f"{started:%Y-%m-%d %H:%M}-{now:%Y-%m-%d %H:%M} UTC"
    version = subprocess.run([binary, "--version"], capture_output=True, text=True).stdout.strip()
    return f"{when}, {version} ({os.path.abspath(binary)}), {host_name()}" + (f", {note}" if note else "")


def record_piece(path, start, end, what):
    """Append this run's piece (what: run_description) to path.pieces.tsv if it got the growth from start to a
    larger end (growth_state's), for growth_pieces.py."""
    if end is None or end[1] is None or start[1] is None or end[0] <= start[0]:
        return
    pieces = path + ".pieces.tsv"
    lines = []
    if not os.path.exists(pieces):
        lines += ["# The pieces of a growth, one line per run that got it further: N at its stop, the sidecar's\n",
                  "# cpu_time_s there [s] (CPU of the growth so far), and when and where it ran. The first line is\n",
                  "# where the growth started. Written by scripts/growth_benchmark.py, read by scripts/growth_pieces.py.\n",
                  "# N\tcpu_so_far_s\trun\n", f"{start[0]}\t{start[1]:.1f}\tstart\n"]
    lines.append(f"{end[0]}\t{end[1]:.1f}\t{what}\n")
    with open(pieces, "a") as f:
        f.writelines(lines)


def record_session_log(log, start, end, what, lines):
    """Append to log a header for this run (what: run_description; start, end: growth_state's) and the lines it
    wrote, less the "in progress" ones."""
    stop = f", stopped at N = {end[0]}" if end else ""
    with open(log, "a") as f:
        began = "resumed" if start[0] > 1 else "started"
        f.write(f"# session of {what}; {began} at N = {start[0]}{stop}\n")
        f.writelines(line for line in lines if not re.search(r" \d+/\d+ in progress( attempt \d+)?: ", line))


def run(cmd, lines, pass_stderr):
    """Run cmd (a signal to this script stops it: stop_forwarding), with its stderr, if pass_stderr, passed on line
    by line and kept in lines; its exit status, or 3 if a signal came before it started."""
    def passed_on(line):
        sys.stderr.write(line)
        sys.stderr.flush()
        lines.append(line)
    rc = stop_forwarding.run(cmd, passed_on if pass_stderr else None)
    return 3 if rc is None else rc


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[30, 100, 300])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--set", nargs="*", default=[], help="overrides (key=value) for dustagg grow --set")
    ap.add_argument("--out", help="directory for the grown aggregates")
    ap.add_argument("--files", nargs="*", default=[], help="summarise these grown aggregates instead (.txt; reads .txt.json)")
    ap.add_argument("--from-scratch", action="store_true",
                    help="grow every size from the first monomer, not by extending a smaller finished one")
    ap.add_argument("--stop-after", type=float, metavar="SECONDS",
                    help="pass to dustagg grow: stop after the first collision that ends past SECONDS of wall time, "
                         "checkpoint kept; this script then exits with status 3 (run it again to go on)")
    ap.add_argument("--stop-before", type=float, metavar="SECONDS",
                    help="pass to dustagg grow: stop before a collision that, run to the cap, would end past SECONDS "
                         "of wall time (the same exit)")
    ap.add_argument("--stop-at", type=float, metavar="SECONDS",
                    help="pass to dustagg grow: stop at SECONDS of wall time, inside a collision, keeping it "
                         "(FILE.partial.collision; the same exit); the next run goes on from that step. A piece "
                         "that ends inside a collision is counted with the next one (FILE.pieces.tsv holds stops "
                         "that got N further)")
    ap.add_argument("--piece-note", default="", help="added to this run's line in FILE.pieces.tsv (e.g. the build)")
    ap.add_argument("--session-log", metavar="LOG",
                    help="append this run's header and dustagg grow's stderr (less the in-progress lines) to LOG")
    ap.add_argument("--binary", default=os.path.join(os.path.dirname(__file__), "..", "build", "release", "dustagg"))
    args = ap.parse_args()
    if not args.files and not args.out:
        sys.exit("growth_benchmark: give --out DIR (to grow) or --files (to summarise)")
    rows = ["| N | wall [s] | wall [min] | CPU [s] | collisions | total steps | mean steps/collision "
            "| median steps/collision | ran to max_time | particle-steps/s |", "|---|---|---|---|---|---|---|---|---|---|"]
    paths = list(args.files)
    stop_forwarding.install()
    for n in ([] if args.files else args.sizes):
        os.makedirs(args.out, exist_ok=True)
        path = os.path.join(args.out, f"N{n}_seed{args.seed}.txt")
        paths.append(path)
        if not finished(path):
            cmd = [args.binary, "grow", "--N", str(n), "--seed", str(args.seed), "--out", path, "--resume"]
            for o in args.set:
                cmd += ["--set", o]
            smaller = None if args.from_scratch else largest_finished_below(args.out, n, args.seed)
            lines = []
            if smaller:
                lines.append(f"growth_benchmark: N = {n} goes on from {smaller} (--extend)\n")
                print(lines[-1], end="", file=sys.stderr)
                cmd += ["--extend", smaller]
            if args.stop_after is not None:
                cmd += ["--stop-after", repr(args.stop_after)]
            if args.stop_before is not None:
                cmd += ["--stop-before", repr(args.stop_before)]
            if args.stop_at is not None:
                cmd += ["--stop-at", repr(args.stop_at)]
            start = growth_state(path) or (growth_state(smaller) if smaller else None) or (1, 0.0)
            started = datetime.datetime.now(datetime.timezone.utc)
            try:
                rc = run(cmd, lines, bool(args.session_log))
            finally:  # also on an error here: what the checkpoint holds is this run's piece
                end, what = growth_state(path), run_description(started, args.binary, args.piece_note)
                record_piece(path, start, end, what)
                if args.session_log:
                    record_session_log(args.session_log, start, end, what, lines)
            if rc == 3:  # stopped by --stop-after, --stop-before, --stop-at or a signal, checkpoint kept
                print(f"growth_benchmark: N = {n} stopped (a time limit or a signal); run the same command "
                      "again to go on",
                      file=sys.stderr)
                sys.exit(3)
            if rc != 0:
                sys.exit(f"growth_benchmark: dustagg grow failed (exit status {rc}): {shlex.join(cmd)}")
    for path in paths:
        with open(path + ".json") as f:
            j = json.load(f)
        cs = j["collisions"]
        steps = sorted(c["steps"] for c in cs)
        total = sum(steps)
        median = steps[len(steps) // 2] if len(steps) % 2 else 0.5 * (steps[len(steps) // 2 - 1] + steps[len(steps) // 2])
        # each collision k runs k + 1 spheres (monomer growth; k from 1)
        psteps = sum((c["index"] + 1) * j["M"] * c["steps"] for c in cs)
        unsettled = sum(1 for c in cs if not c["settled"])
        wall = j["wall_time_s"]
        cpu = j.get("cpu_time_s")  # absent in files of builds before it was recorded
        cpu_s = f"{cpu:.0f}" if cpu is not None else "-"
        # a checkpoint (.txt.partial) holds the size reached so far, not the target
        n = j["N"] if j.get("complete") else f'{j["projectiles_used"] * j["M"]} of {j["N"]} (checkpoint)'
        rows.append(f"| {n} | {wall:.0f} | {wall / 60:.1f} | {cpu_s} | {len(cs)} | {total:.3g} | {total / len(cs):.3g} | "
                    f"{median:.3g} | {unsettled} | {psteps / (cpu or wall):.3g} |")
    print(f"Command: `{shlex.join(sys.argv)}`\n")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
