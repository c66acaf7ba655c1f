"""Shared pieces of the generated-polygon sweeps: case lists, start points, comparisons.

The sweeps are sized by the environment variable ORTHOWATCH_SWEEP: "sample" (default, what CI
runs) or "full" (the documented full run; see README). Helpers here never call the solver's
internals: they compare the public C++ route (orthowatch.solve) with the independent reference
(orthowatch.reference), and check coverage with both exact checkers: orthowatch.verify (CGAL) and
the brute force (brute_coverage).
"""

from __future__ import annotations

import os
from fractions import Fraction
from typing import List, Sequence, Tuple

import numpy as np

import orthowatch
from orthowatch import reference

from tests.oracles import brute_coverage

FULL = os.environ.get("ORTHOWATCH_SWEEP", "sample") == "full"
MODELS = ("rect", "axis")


def seeds(sample: int, full: int) -> range:
    return range(full if FULL else sample)


def examples(sample: int) -> int:
    """max_examples of a Hypothesis property: ``sample`` in CI, 20 times that in the full run."""
    return sample * 20 if FULL else sample


def small_polygon(seed: int, max_slabs: int = 8) -> np.ndarray:
    """A varied x-monotone polygon with 1..max_slabs slabs, deterministic in the seed."""
    slabs = 1 + seed % max_slabs
    return orthowatch.generate(slabs=slabs, seed=seed)


def boundary_starts(vertices: np.ndarray, seed: int, count: int = 4) -> List[Tuple[float, float]]:
    """Start points on the boundary: two vertices, an edge midpoint and a point a quarter along
    another edge (all exactly representable as doubles for integer vertices)."""
    rng = np.random.default_rng(seed)
    n = len(vertices)
    picks = rng.integers(0, n, size=count)
    starts = []
    for j, i in enumerate(picks):
        a, b = vertices[i], vertices[(i + 1) % n]
        t = (0.0, 0.0, 0.5, 0.25)[j % 4]
        starts.append((float(a[0] + t * (b[0] - a[0])), float(a[1] + t * (b[1] - a[1]))))
    return starts


def remapped(vertices: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """The polygon with each axis remapped by a random increasing map with non-integer steps
    (0.1 to 3.0 between consecutive values): the same shape in non-integer coordinates."""
    maps = []
    for axis in (0, 1):
        values = np.unique(vertices[:, axis])
        maps.append(dict(zip(values, np.cumsum(rng.uniform(0.1, 3.0, len(values))))))
    return np.array([[maps[0][a], maps[1][b]] for a, b in vertices])


def exact_length(points: Sequence[Sequence[float]]) -> Fraction:
    total = Fraction(0)
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        total += abs(Fraction(x1) - Fraction(x0)) + abs(Fraction(y1) - Fraction(y0))
    return total


def assert_same_as_reference(vertices, visibility: str, start=None) -> orthowatch.Route:
    """The C++ route equals the reference route exactly (points, bends, length)."""
    got = orthowatch.solve(vertices, visibility=visibility, start=start, algorithm="paper")
    want = reference.solve(vertices, visibility=visibility, start=start)
    assert got.points.tolist() == [list(p) for p in want.points], (vertices.tolist(), start)
    assert got.bends == want.bends
    assert Fraction(got.length) == want.length  # integer inputs: the length is exact
    return got


def assert_covers(vertices, route: orthowatch.Route) -> None:
    """Both exact checkers accept the route: the CGAL verifier (orthowatch.verify) and the
    brute force, which shares no code with the solver."""
    points = route.points.tolist()
    coverage = orthowatch.verify(vertices, route, visibility=route.visibility)
    assert coverage.covers, (vertices.tolist(), points, route.visibility, coverage.witness)
    witness = brute_coverage.uncovered_witness(vertices.tolist(), points, route.visibility)
    assert witness is None, (vertices.tolist(), points, route.visibility, witness)
    if route.bends or len(points) > 1:
        assert route.bends == max(len(points) - 2, 0)
    assert Fraction(route.length) == exact_length(points)
