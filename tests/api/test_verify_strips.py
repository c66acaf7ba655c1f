"""verify splits its work into vertical strips of the decomposition; the answer must not depend
on the strip size. Compares strips of 1 and 3 cells with one strip for the whole polygon."""

from __future__ import annotations

import random
from fractions import Fraction

import numpy as np
import pytest

import orthowatch
from orthowatch import _verify

from tests.oracles import brute_coverage


def _answer(polygon, route, visibility, cells_per_strip):
    covers, pieces, area, witness = _verify.verify(polygon, route, visibility, cells_per_strip)
    return covers, Fraction(area), witness, sorted(
        sorted(map(tuple, ring.tolist())) for piece in pieces for ring in piece)


def _routes(rng, vertices):
    """The paper's routes, truncated ones, and single points, all inside P."""
    for visibility in ("rect", "axis"):
        points = orthowatch.solve(vertices, visibility=visibility).points.tolist()
        yield points
        if len(points) > 2:
            yield points[: rng.randint(1, len(points) - 1)]
    yield [vertices[rng.randrange(len(vertices))].tolist()]


@pytest.mark.parametrize("seed", range(40))
def test_strip_size_does_not_change_the_answer(seed):
    rng = random.Random(seed)
    vertices = orthowatch.generate(slabs=4 + seed % 20, seed=seed).astype(np.float64)
    for route in _routes(rng, vertices):
        route_array = np.ascontiguousarray(route, dtype=np.float64)
        for visibility in ("rect", "axis"):
            whole = _answer(vertices, route_array, visibility, 10**9)
            assert whole[0] == brute_coverage.covers(vertices.tolist(), route, visibility)
            for cells_per_strip in (1, 3):
                assert _answer(vertices, route_array, visibility, cells_per_strip) == whole
