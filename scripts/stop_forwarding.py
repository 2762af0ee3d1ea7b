"""A signal to a study script stops the dustagg runs it started, as it stops a run started alone.

dustagg grow stops at SIGTERM or SIGINT (and SIGHUP, SIGPIPE) inside its collision, keeping it (exit status 3), and a second signal of the
same kind ends it at once, losing the collision in progress. A batch system's SIGTERM at its limit, and a terminal's
Ctrl-C, reach a script and its runs both; `kill PID` reaches the script alone, whose runs would go on without it.
So after `install()` a SIGTERM or SIGINT to the script sets `STOPPED` (no run starts after it) and, if a run it
started with `run()` is still going FORWARD_AFTER_S later (the signal did not reach it), sends it SIGTERM. A
second signal to the script ends the script at once (the default action). A hang-up (SIGHUP: the terminal or ssh
session of the script has gone) does the same, so that the script still records what its runs did, unless SIGHUP was
ignored when the script started (`nohup`): then it stays ignored, as it does in the runs.

A script killed outright (SIGKILL, the OOM killer), which has no chance to forward anything, still stops its runs: on
Linux each run is started with SIGTERM as its parent-death signal (prctl PR_SET_PDEATHSIG), so that it stops as at a
SIGTERM, inside its collision, when the thread of the script that waits for it ends. The kernel then hands the run to
the script's next living thread and sends the signal again as each one ends, all from the script's pid within
microseconds; dustagg takes those as one request (the same signal from the same process within 0.5 s), not as the
second signal that would end it. (Elsewhere such runs go on.)

Used by scripts/ensemble_compare.py and scripts/growth_benchmark.py.
"""
import ctypes
import os
import signal
import subprocess
import sys
import threading

STOPPED = threading.Event()  # a signal came (or the script's own reason to stop): no run starts after it
FORWARD_AFTER_S = 5.0  # a run still going this long after a signal to the script is sent SIGTERM
_running = set()  # the runs going now (in run())
_lock = threading.Lock()
PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def _libc_prctl():
    """libc's prctl, looked up once here (not in the forked child), or None off Linux."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        prctl = ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None
    prctl.argtypes = [ctypes.c_int, ctypes.c_ulong, ctypes.c_ulong, ctypes.c_ulong, ctypes.c_ulong]
    prctl.restype = ctypes.c_int
    return prctl


_PRCTL = _libc_prctl()


def _stop_with_parent(parent):
    """For Popen's preexec_fn (in the child, before exec): SIGTERM to the run once the thread that started it ends.
    Nothing but a call of the function looked up before the fork, and the check that the parent (pid parent) had not
    gone already, whose SIGTERM would then never come: the child ends before its exec."""
    def preexec():
        _PRCTL(PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
        if os.getppid() != parent:
            os._exit(1)
    return preexec


def _forward():
    with _lock:
        for proc in _running:
            if proc.poll() is None:
                proc.send_signal(signal.SIGTERM)


_handled = []  # the signals install() handles


def _on_signal(sig, frame):
    STOPPED.set()
    for s in _handled:
        signal.signal(s, signal.SIG_DFL)
    timer = threading.Timer(FORWARD_AFTER_S, _forward)
    timer.daemon = True  # the script need not wait for it once its runs have stopped
    timer.start()


def install():
    """Handle SIGTERM, SIGINT and SIGHUP (unless it is ignored: nohup) to this script as the module says (call from
    the main thread)."""
    _handled[:] = [signal.SIGTERM, signal.SIGINT]
    if hasattr(signal, "SIGHUP") and signal.getsignal(signal.SIGHUP) != signal.SIG_IGN:
        _handled.append(signal.SIGHUP)
    for s in _handled:
        signal.signal(s, _on_signal)


def run(cmd, stderr_line=None):
    """Run cmd to its end, a run that a signal to this script stops; its exit status, or None (nothing started) once
    STOPPED is set. With stderr_line, the run's stderr is read line by line and each line handed to it."""
    popen_args = {"stderr": subprocess.PIPE, "text": True, "bufsize": 1} if stderr_line else {}
    if _PRCTL is not None:
        popen_args["preexec_fn"] = _stop_with_parent(os.getpid())
    with _lock:
        if STOPPED.is_set():
            return None
        proc = subprocess.Popen(cmd, **popen_args)
        _running.add(proc)
    try:
        if stderr_line:
            for line in proc.stderr:
                stderr_line(line)
        return proc.wait()
    finally:
        with _lock:
            _running.discard(proc)
