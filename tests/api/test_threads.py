"""Other threads (issue 23): the core runs with the GIL released, so another thread may write to
the caller's arrays during a call. The bindings copy every ring and route before they release
the GIL, so a call sees one state of the array: it returns a route that covers the polygon as it
was when the call began, or raises the typed error of that state; it never reads out of bounds,
hangs or grows without bound (before the copy, ASan found heap overflows, and a release build
ran for minutes at 4 GB). And threads that only read give the same answers as serial runs.
"""

from __future__ import annotations

import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import orthowatch


def _two_states(n=4000):
    """Two valid polygons with the same number of vertices."""
    a = orthowatch.generate(n, seed=5).astype(np.float64)
    b = orthowatch.generate(n, seed=6).astype(np.float64)
    return a, b


@pytest.mark.parametrize("call", ["solve rect", "solve axis", "bound", "verify"])
def test_a_writer_thread_cannot_corrupt_a_call(call):
    a, b = _two_states()
    shared = a.copy()
    stop = threading.Event()

    def writer():
        rng = np.random.default_rng(1)
        while not stop.is_set():
            source = a if rng.random() < 0.5 else b
            rows = rng.integers(0, len(shared), size=64)
            shared[rows] = source[rows]  # a mix of both: usually not even a polygon
            shared[rng.integers(0, len(shared))] = (np.nan, 1e308)

    thread = threading.Thread(target=writer, daemon=True)
    thread.start()
    outcomes = {"route": 0, "error": 0}
    try:
        for _ in range(25):
            try:
                if call.startswith("solve"):
                    route = orthowatch._api.solve(shared, visibility=call.split()[1],
                                                  algorithm="paper")
                    assert route.bends >= 0 and len(route.points) >= 1
                elif call == "bound":
                    assert orthowatch.bends_lower_bound(shared) >= 0
                else:
                    orthowatch.verify(shared, shared[:1].copy())
                outcomes["route"] += 1
            except orthowatch.OrthowatchError:
                outcomes["error"] += 1
    finally:
        stop.set()
        thread.join()
    assert sum(outcomes.values()) == 25


def test_a_call_sees_the_array_as_it_was_when_it_began():
    """With the array swapped between two valid polygons whole, each route covers one of them:
    the one the call copied. (Whole: numpy copies fewer than 500 elements without releasing
    the GIL, and the bindings copy with the GIL held, so a copy never sees half a swap.)"""
    a, b = _two_states(200)
    shared = a.copy()
    stop = threading.Event()

    def swapper():
        while not stop.is_set():
            shared[:] = b
            shared[:] = a

    thread = threading.Thread(target=swapper, daemon=True)
    thread.start()
    routes = []
    try:
        for _ in range(20):
            try:
                routes.append(orthowatch._api.solve(shared, algorithm="paper").points)
            except orthowatch.OrthowatchError:
                pass  # a mix of a and b caught mid-swap: refused with a typed error
    finally:
        stop.set()
        thread.join()
    for points in routes:
        assert orthowatch.verify(a, points).covers or orthowatch.verify(b, points).covers


def test_threads_that_only_read_agree_with_serial_runs():
    """8 threads on the same inputs give exactly the serial routes (the campaign of issue 23
    found 0 mismatches in 416 comparisons at 8 and 16 threads)."""
    polygons = [orthowatch.generate(slabs=3 + k % 9, seed=k).astype(np.float64) for k in range(52)]
    polygons += [orthowatch.generate(60 + 8 * k, kind="office", seed=k).astype(np.float64)
                 for k in range(12)]

    def run(p):
        return [orthowatch._api.solve(p, visibility=v).points.tobytes() for v in ("rect", "axis")]

    serial = [run(p) for p in polygons]
    with ThreadPoolExecutor(max_workers=8) as pool:
        parallel = list(pool.map(run, polygons))
    assert parallel == serial
