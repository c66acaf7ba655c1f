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
from tests.support import holed_shapes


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


def _holed_answer(polygon, route, visibility, cells_per_strip):
    rings = [np.ascontiguousarray(r, dtype=np.float64) for r in holed_shapes.rings_of(polygon)]
    covers, pieces, area, witness = _verify.verify(rings[0], route, visibility, cells_per_strip,
                                                   rings[1:])
    return covers, Fraction(area), witness, sorted(
        sorted(map(tuple, ring.tolist())) for piece in pieces for ring in piece)


def test_strips_glue_back_around_holes_and_at_corner_contacts():
    """With holes, the uncovered parts of neighbouring strips meet along the cuts in every way;
    glued back they are the one-strip answer, ring by ring, and every ring is simple. The routes
    are single lattice points of P, whose unseen parts are the most broken up; among them are
    rings that meet at a corner, the case that needs the most care."""
    contacts = 0
    for seed in range(30):
        rng = random.Random(seed)
        polygon = holed_shapes.holed_polygon(rng)
        xs = sorted({x for ring in holed_shapes.rings_of(polygon) for x, _ in ring})
        ys = sorted({y for ring in holed_shapes.rings_of(polygon) for _, y in ring})
        points = [(x, y) for x in xs for y in ys if holed_shapes.in_polygon((x, y), polygon)]
        for point in rng.sample(points, min(6, len(points))):
            route = np.array([point], dtype=np.float64)
            for visibility in ("rect", "axis"):
                whole = _holed_answer(polygon, route, visibility, 10**9)
                rings = whole[3]
                assert all(len(set(r)) == len(r) for r in rings)  # simple: no vertex twice
                vertices = [v for r in rings for v in r]
                contacts += len(vertices) - len(set(vertices))
                for cells_per_strip in (1, 2):
                    assert _holed_answer(polygon, route, visibility, cells_per_strip) == whole
    assert contacts > 0
