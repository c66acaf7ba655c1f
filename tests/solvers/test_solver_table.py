"""One conformance suite over the solver table: every row is reached by dispatch, and every
route a row returns keeps the row's promise, checked by the independent oracles.

- A row is reached: some case of the sweep below is answered by it (``Route.solver``).
- The row's tags hold for the case it answered: the algorithm and the model, the start kind (no
  start for "none"; a start on an end wall of the frame for "end wall"; the route begins at the
  start for every kind that takes one, an interior start only for "end box", "anywhere" and
  "any point"), the polygon
  class (an x-monotone row ran in a frame where P is monotone, a path-polygon row where it is
  not).
- Every route covers P (the brute-force checker, which shares no code with the solver; the
  CGAL verifier runs too, in conftest.py).
- A "proven optimal" row returns the brute-force optimum's bends and exactly its length; a
  "covering" row never has fewer bends than the optimum (it could not cover otherwise).
- ``Route.bends_lower_bound`` never exceeds the brute-force optimum, nor the route's bends.

Sized by ORTHOWATCH_SWEEP (tests/support/sweep.py): "sample" in CI, "full" by hand.
"""

from __future__ import annotations

from collections import defaultdict
from fractions import Fraction
from functools import lru_cache

import numpy as np
import pytest

import orthowatch
import random

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum
from tests.oracles.polyominoes import point_in_polygon
from tests.support.floor_shapes import general_floor
from tests.support.sweep import FULL

ROWS = orthowatch.solver_table()
POLYGONS = 240 if FULL else 48
FLOORS = 120 if FULL else 24
SPIRALS = (10, 12, 14, 16, 18, 20)
BRUTE_MAX_VERTICES = 24


def _row_id(row):
    words = (row["algorithm"], row["visibility"], row["start"], row["polygon"])
    return "-".join(w.replace(", ", "+").replace(" ", "_") for w in words)


def _models(row):
    return row["visibility"].split(", ")


def _monotone(vertices, axis):
    """Monotone along `axis` (0: x): exactly two edges across that axis are local extrema."""
    pts = [tuple(p) for p in vertices]
    n, extrema = len(pts), 0
    for i in range(n):
        a, b = pts[i], pts[(i + 1) % n]
        if a[axis] != b[axis]:
            continue
        before, after = pts[i - 1], pts[(i + 2) % n]
        if (before[axis] < a[axis]) != (after[axis] > b[axis]):
            extrema += 1
    return extrema == 2


def _interior_point(vertices):
    """A point inside P off the boundary: the centre of the first grid cell of P's coordinates
    that lies in P (exact for integer vertices)."""
    xs, ys = sorted(set(vertices[:, 0].tolist())), sorted(set(vertices[:, 1].tolist()))
    ring = [tuple(p) for p in vertices.tolist()]
    for x0, x1 in zip(xs, xs[1:]):
        for y0, y1 in zip(ys, ys[1:]):
            centre = ((x0 + x1) / 2, (y0 + y1) / 2)
            if point_in_polygon(centre, ring):
                return list(centre)
    raise AssertionError("no grid cell inside P")


def _starts(vertices):
    """No start, every vertex, every edge midpoint and one interior point."""
    n = len(vertices)
    mids = [((vertices[i] + vertices[(i + 1) % n]) / 2).tolist() for i in range(n)]
    return [None] + [v.tolist() for v in vertices] + mids + [_interior_point(vertices)]


def _on_boundary(vertices, start):
    n = len(vertices)
    return any(min(a[k], b[k]) <= start[k] <= max(a[k], b[k]) and a[1 - k] == b[1 - k] ==
               start[1 - k] for a, b in ((vertices[i], vertices[(i + 1) % n]) for i in range(n))
               for k in (0, 1))


def _polygons():
    for seed in range(POLYGONS):
        yield orthowatch.generate(slabs=1 + seed % 6, seed=seed)
    for n in SPIRALS:
        yield orthowatch.generate(n, seed=n, kind="spiral")
    rng = random.Random(20)
    for _ in range(FLOORS):  # T, plus, H, E, combs, rooms, corridor trees
        yield np.array(general_floor(rng)[1], dtype=np.float64)


@lru_cache(maxsize=None)
def _optimum(key, visibility, start):
    vertices = np.array(key).reshape(-1, 2)
    bends, length, _ = optimum(vertices.tolist(), visibility, start=start)
    return bends, length


def _answered():
    """Every case of the sweep, grouped by the row that answered it."""
    by_row = defaultdict(list)
    for vertices in _polygons():
        for algorithm in ("paper", "heuristic", "optimal"):
            for visibility in orthowatch.VISIBILITY_MODELS:
                for start in _starts(vertices):
                    try:
                        route = orthowatch.solve(vertices, visibility=visibility,
                                                 algorithm=algorithm, start=start)
                    except orthowatch.NotMonotoneError:
                        assert algorithm == "paper"
                        continue  # "paper" on a general floor
                    except orthowatch.StepLimitError:
                        assert algorithm == "optimal"
                        continue  # the search, on the larger spirals
                    except orthowatch.InvalidStartError:
                        assert algorithm == "paper" and not _on_boundary(vertices, start)
                        continue  # an interior start: the paper's method takes none
                    by_row[(algorithm, route.solver)].append((vertices, start, route))
    return by_row


ANSWERED = _answered()


def _cases(row):
    """The cases answered by this row's engine under this row's models."""
    return [case for case in ANSWERED[(row["algorithm"], row["function"])]
            if case[2].visibility in _models(row)]


def test_every_answer_names_a_row():
    names = {(r["algorithm"], r["function"]) for r in ROWS}
    assert set(ANSWERED) <= names
    # each answer is claimed by exactly one row: the engine's row for the answer's model
    for (algorithm, function), cases in ANSWERED.items():
        for _, _, route in cases:
            claims = [r for r in ROWS if (r["algorithm"], r["function"]) == (algorithm, function)
                      and route.visibility in _models(r)]
            assert len(claims) == 1, (algorithm, function, route.visibility)


@pytest.mark.parametrize("row", ROWS, ids=_row_id)
def test_row_is_reached(row):
    cases = _cases(row)
    assert len(cases) >= 4, (row, len(cases))
    assert {case[2].visibility for case in cases} == set(_models(row))


@pytest.mark.parametrize("row", ROWS, ids=_row_id)
def test_row_tags_hold(row):
    for vertices, start, route in _cases(row):
        assert route.algorithm == row["algorithm"] and route.visibility in _models(row)
        assert route.proven_optimal == (row["guarantee"] == "proven optimal")
        axis = 0 if route.orientation == "x" else 1
        if row["start"] == "none":
            assert start is None
        elif row["start"] in ("end box", "end wall", "anywhere"):
            assert start is not None and route.points[0].tolist() == list(start)
            assert row["start"] != "end wall" or _on_boundary(vertices, start)
        elif start is not None:  # "any" and "any point"
            assert route.points[0].tolist() == list(start)
            assert row["start"] == "any point" or _on_boundary(vertices, start)
        if row["start"] == "end wall":
            ends = (vertices[:, axis].min(), vertices[:, axis].max())
            assert start[axis] in ends, (vertices.tolist(), start, route.orientation)
        monotone = _monotone(vertices, axis)
        if row["polygon"] == "x-monotone":
            assert monotone, (vertices.tolist(), route.orientation)
        elif row["polygon"] == "path polygon":
            assert not monotone, (vertices.tolist(), route.orientation)


@pytest.mark.parametrize("row", ROWS, ids=_row_id)
def test_row_keeps_its_promise(row):
    for vertices, start, route in _cases(row):
        points = route.points.tolist()
        assert covers(vertices.tolist(), points, route.visibility), (vertices.tolist(), start)
        assert 0 <= route.bends_lower_bound <= route.bends
        if row["polygon"] == "path polygon" or len(vertices) > BRUTE_MAX_VERTICES:
            continue  # the brute force is for the small polygons, spirals aside
        key = tuple(vertices.reshape(-1).tolist())
        bends, length = _optimum(key, route.visibility, None if start is None else tuple(start))
        if row["guarantee"] == "proven optimal":
            assert (route.bends, Fraction(route.length)) == (bends, length), \
                (vertices.tolist(), start, points)
        else:
            assert route.bends >= bends
        assert route.bends_lower_bound <= bends, (vertices.tolist(), start)
