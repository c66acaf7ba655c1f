"""Bounded and interruptible calls (issue 23): ``time_limit=`` bounds the exact programmes as
the step limit does (StepLimitError; auto returns its best covering route), and Ctrl-C
(KeyboardInterrupt) stops a long solve or verify soon, in Python and on the command line (one
line, status 130). The bounds asserted are generous (the machines are noisy); what is asserted
is that the call stops long before it would have finished.
"""

from __future__ import annotations

import _thread
import contextlib
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import orthowatch
from orthowatch import InvalidArgumentError, StepLimitError

from tests.support.cli import write

# An office plan on which the search runs for minutes with an unlimited step budget.
PLAN = orthowatch.generate(200, kind="office", seed=3)
ENDLESS = 2**50


@contextlib.contextmanager
def _ctrl_c_after(seconds):
    """Ctrl-C to the main thread after `seconds`. Python's own SIGINT handler is installed for
    the duration: a runner that started the suite with SIGINT ignored (a background job of a
    shell) would otherwise make interrupt_main do nothing, and the call would run to its end."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(seconds, _thread.interrupt_main)
    timer.start()
    try:
        yield
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)


def test_the_time_limit_stops_the_search_with_the_step_limits_error():
    started = time.perf_counter()
    with pytest.raises(StepLimitError, match=r"time limit of 0.2 s"):
        orthowatch.solve(PLAN, algorithm="optimal", max_steps=ENDLESS, time_limit=0.2)
    assert time.perf_counter() - started < 5


def test_auto_returns_its_covering_route_at_the_time_limit():
    route = orthowatch.solve(PLAN, max_steps=ENDLESS, time_limit=0.05)  # verified in conftest
    assert route.solver == "heuristic::joined_route" and not route.proven_optimal


@pytest.mark.parametrize("bad", [0, -1.0, float("nan"), "1", True])
def test_bad_time_limits_are_refused(bad):
    with pytest.raises(InvalidArgumentError, match="time_limit"):
        orthowatch.solve(PLAN, time_limit=bad)
    with pytest.raises(InvalidArgumentError, match="time_limit"):
        orthowatch.solve(PLAN, algorithm="paper", time_limit=1.0)


def test_ctrl_c_stops_the_search():
    started = time.perf_counter()
    with _ctrl_c_after(0.3), pytest.raises(KeyboardInterrupt):
        # The time limit only keeps a broken interrupt from hanging the suite.
        orthowatch.solve(PLAN, algorithm="optimal", max_steps=ENDLESS, time_limit=60)
    assert time.perf_counter() - started < 3


def test_ctrl_c_stops_verify():
    polygon = orthowatch.generate(60_000, seed=1).astype(np.float64)  # about 5 s to verify
    started = time.perf_counter()
    with _ctrl_c_after(0.3), pytest.raises(KeyboardInterrupt):
        orthowatch.verify(polygon, polygon[:1])
    assert time.perf_counter() - started < 3


def test_other_threads_are_not_interrupted_and_still_finish():
    """Signals reach the main thread only: a solve on another thread runs to its end."""
    result = {}
    worker = threading.Thread(target=lambda: result.setdefault(
        "route", orthowatch.solve(PLAN, algorithm="heuristic")))
    worker.start()
    worker.join()
    assert result["route"].bends > 0


def test_the_cli_exits_130_on_ctrl_c(tmp_path):
    path = write(tmp_path, "plan.json", {"vertices": PLAN.tolist()})
    # SIGINT set back to its default in the child, for a runner that ignores it (see above);
    # the time limit keeps a broken interrupt from hanging the suite.
    proc = subprocess.Popen([sys.executable, "-m", "orthowatch", "solve", str(path),
                             "--algorithm", "optimal", "--max-steps", str(ENDLESS),
                             "--time-limit", "60"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(1.5)  # past the interpreter's start-up, inside the search
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=90)
    assert proc.returncode == 130, err
    assert out == "" and err.splitlines() == ["orthowatch: interrupted"]


def test_the_cli_takes_a_time_limit(tmp_path):
    path = write(tmp_path, "plan.json", {"vertices": PLAN.tolist()})
    proc = subprocess.run([sys.executable, "-m", "orthowatch", "solve", str(path), "--algorithm",
                           "optimal", "--max-steps", str(ENDLESS), "--time-limit", "0.2"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "time limit of 0.2 s" in proc.stderr
