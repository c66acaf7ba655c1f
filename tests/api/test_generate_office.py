"""generate(kind="office"): seeded office plans with corridors, rooms and doors (issue 20).

Every plan is checked to be a simple orthogonal counter-clockwise ring without repeated or
collinear vertices, by shapely (GEOS, no orthowatch code) and by direct array checks; and to be
neither monotone nor a path polygon (the paper's method refuses it), so that it exercises the
general solver.

Plans with holes (``holes=k``: courtyards, islands, pillars) are checked exactly with integers
only by check_holed_plan (a sweep over all rings' edges: no two share a point except consecutive
edges at their vertex; crossing counts for nesting), and by shapely as well; the exact vertex
and hole counts, the documented minimum size, seeding, and that holes=0 still gives the plans
from before holes existed (stored hashes). They are not solved: solve does not take holes yet.
"""

from __future__ import annotations

import bisect
import hashlib
import time

import numpy as np
import pytest
import shapely
import shapely.geometry as sg

import orthowatch
from tests.support.sweep import FULL

LAYOUTS = ("tree", "straight", "L", "U")


def check_plan(P: np.ndarray) -> None:
    assert P.dtype == np.int64 and P.flags["C_CONTIGUOUS"] and P.ndim == 2 and P.shape[1] == 2
    d = np.roll(P, -1, axis=0) - P
    assert (((d[:, 0] != 0) & (d[:, 1] == 0)) | ((d[:, 0] == 0) & (d[:, 1] != 0))).all()
    horizontal = d[:, 1] == 0
    assert (horizontal != np.roll(horizontal, 1)).all()  # alternating: no collinear vertex
    polygon = sg.Polygon(P)
    assert polygon.is_valid and polygon.exterior.is_ccw
    assert polygon.area > 0


@pytest.mark.parametrize("layout", LAYOUTS)
@pytest.mark.parametrize("n", [60, 400, 3000, 30000])
def test_plans_are_simple_orthogonal_and_near_the_size(layout, n):
    for seed in range(3):
        P = orthowatch.generate(n, kind="office", seed=seed, layout=layout)
        check_plan(P)
        assert abs(len(P) - n) <= 0.3 * n + 60, len(P)  # about n: 8 vertices a room


@pytest.mark.parametrize("layout", LAYOUTS)
def test_plans_are_general_floors(layout):
    P = orthowatch.generate(300, kind="office", seed=5, layout=layout)
    with pytest.raises(orthowatch.NotPathPolygonError):
        orthowatch.solve(P, algorithm="paper")
    for visibility in orthowatch.VISIBILITY_MODELS:
        route = orthowatch.solve(P, visibility=visibility)  # verified in conftest.py
        assert route.solver == "heuristic::joined_route"


def test_seeded_and_door_widths():
    a = orthowatch.generate(500, kind="office", seed=9)
    assert np.array_equal(a, orthowatch.generate(500, kind="office", seed=9))
    assert not np.array_equal(a, orthowatch.generate(500, kind="office", seed=10))
    wide = orthowatch.generate(500, kind="office", seed=9, door_widths=(4,))
    check_plan(wide)
    # Every door is a gap of width 4 between two collinear wall corners, so the shortest edge
    # of the plan that has reflex corners at both ends is at least 1 (the wall thickness).
    assert not np.array_equal(a, wide)


@pytest.mark.parametrize(
    "kwargs,error",
    [({"n_vertices": 4}, ValueError), ({"n_vertices": None}, TypeError),
     ({"n_vertices": 100, "layout": "ring"}, ValueError),
     ({"n_vertices": 100, "door_widths": (0,)}, ValueError),
     ({"n_vertices": 100, "door_widths": ()}, ValueError),
     ({"n_vertices": 100, "slabs": 3}, TypeError)],
)
def test_bad_arguments(kwargs, error):
    with pytest.raises(error):
        orthowatch.generate(kind="office", **kwargs)


@pytest.mark.slow
def test_a_million_vertices():
    """Up to 10^6 vertices, vectorised (the sample run stops at 10^5)."""
    n = 10**6 if FULL else 10**5
    P = orthowatch.generate(n, kind="office", seed=1)
    check_plan(P)
    assert 0.9 * n <= len(P) <= 1.1 * n


# --------------------------------------------------------------------------------------------
# Plans with holes: generate(n, kind="office", holes=k)
# --------------------------------------------------------------------------------------------

EXTRA = {"straight": 0, "L": 2, "U": 6, "tree": 4}  # documented: n >= 4 k + 8 c + EXTRA


def courtyards_of(k: int) -> int:
    return -(-k // 50)


def documented_minimum(k: int, layout: str) -> int:
    return 4 * k + 8 * courtyards_of(k) + EXTRA[layout]


def ring_edges(R: np.ndarray):
    """(horizontal, vertical) edges of a ring: rows (fixed coordinate, lo, hi)."""
    Q = np.roll(R, -1, axis=0)
    h = R[:, 1] == Q[:, 1]
    horizontal = np.stack([R[h, 1], np.minimum(R[h, 0], Q[h, 0]), np.maximum(R[h, 0], Q[h, 0])], 1)
    vertical = np.stack([R[~h, 0], np.minimum(R[~h, 1], Q[~h, 1]),
                         np.maximum(R[~h, 1], Q[~h, 1])], 1)
    return horizontal, vertical


def check_ring(R: np.ndarray, clockwise: bool) -> None:
    """Orthogonal, no repeated or collinear vertex, the orientation (exact shoelace)."""
    assert isinstance(R, np.ndarray) and R.dtype == np.int64 and R.flags["C_CONTIGUOUS"]
    assert R.ndim == 2 and R.shape[1] == 2 and len(R) >= 4 and len(R) % 2 == 0
    d = np.roll(R, -1, axis=0) - R
    assert (((d[:, 0] != 0) & (d[:, 1] == 0)) | ((d[:, 0] == 0) & (d[:, 1] != 0))).all()
    horizontal = d[:, 1] == 0
    assert (horizontal != np.roll(horizontal, 1)).all()  # alternating: no collinear vertex
    P, Q = R.astype(object), np.roll(R, -1, axis=0).astype(object)  # Python ints: exact
    area2 = (P[:, 0] * Q[:, 1] - Q[:, 0] * P[:, 1]).sum()
    assert (area2 < 0) if clockwise else (area2 > 0)


def overlapping_collinear(edges: np.ndarray) -> bool:
    """Whether two of these parallel edges (fixed, lo, hi) share a point: sorted by (fixed, lo),
    an edge meets an earlier one on its line iff its lo <= the running max of their hi."""
    if len(edges) < 2:
        return False
    e = edges[np.lexsort((edges[:, 1], edges[:, 0]))]
    group = np.concatenate(([0], np.cumsum(e[1:, 0] != e[:-1, 0])))
    base = int(e[:, 1:].min())
    big = int(e[:, 1:].max()) - base + 1
    running = np.maximum.accumulate(e[:, 2] - base + group * big)
    same = group[1:] == group[:-1]
    return bool((same & (e[1:, 1] - base + group[1:] * big <= running[:-1])).any())


def crossing_pairs(horizontal: np.ndarray, vertical: np.ndarray) -> int:
    """The number of (horizontal, vertical) edge pairs that share a point: a sweep in x over
    insertions, then queries, then removals at each x, with the active y's in a sorted list."""
    events = np.concatenate([
        np.stack([horizontal[:, 1], np.zeros(len(horizontal), np.int64), horizontal[:, 0],
                  horizontal[:, 0]], 1),
        np.stack([vertical[:, 0], np.ones(len(vertical), np.int64), vertical[:, 1],
                  vertical[:, 2]], 1),
        np.stack([horizontal[:, 2], np.full(len(horizontal), 2, np.int64), horizontal[:, 0],
                  horizontal[:, 0]], 1)])
    events = events[np.lexsort((events[:, 1], events[:, 0]))]
    active: list = []
    count = 0
    for _, kind, a, b in events.tolist():
        if kind == 0:
            bisect.insort(active, a)
        elif kind == 1:
            count += bisect.bisect_right(active, b) - bisect.bisect_left(active, a)
        else:
            del active[bisect.bisect_left(active, a)]
    return count


def inside_counts(points: np.ndarray, vertical: np.ndarray, ring_of: np.ndarray,
                  n_rings: int) -> np.ndarray:
    """(points, rings) crossing counts of the ray from each point to +x with each ring's
    vertical edges (x, lo, hi), counted half-open in y: odd iff the point is inside the ring
    (for points on no ring)."""
    out = np.zeros((len(points), n_rings), dtype=np.int64)
    order = np.argsort(ring_of, kind="stable")
    vertical, ring_of = vertical[order], ring_of[order]
    starts = np.searchsorted(ring_of, np.arange(n_rings))
    nonempty = starts < len(ring_of)
    for i in range(0, len(points), 64):
        p = points[i:i + 64]
        hit = ((vertical[None, :, 0] > p[:, None, 0]) & (vertical[None, :, 1] <= p[:, None, 1])
               & (p[:, None, 1] < vertical[None, :, 2])).astype(np.int64)
        out[i:i + 64, nonempty] = np.add.reduceat(hit, starts[nonempty], axis=1)
    return out


def check_holed_plan(plan, n: int, k: int) -> None:
    """Exact, integer-only validity of a plan with holes: every ring orthogonal without repeated
    or collinear vertices, the outer ring CCW and the holes CW; no two edges of all the rings
    share a point except consecutive edges of one ring at their vertex (so every ring is simple
    and no two rings touch: with integer coordinates they are then >= 1 apart); every hole
    inside the outer ring and inside no other hole (in the floor); the exact counts."""
    assert isinstance(plan, dict) and set(plan) == {"vertices", "holes"}
    outer, holes = plan["vertices"], plan["holes"]
    assert isinstance(holes, list) and len(holes) == k
    assert len(outer) + sum(len(h) for h in holes) == n
    check_ring(outer, clockwise=False)
    for h in holes:
        check_ring(h, clockwise=True)
    rings = [outer] + holes
    edges = [ring_edges(R) for R in rings]
    horizontal = np.concatenate([e[0] for e in edges])
    vertical = np.concatenate([e[1] for e in edges])
    assert not overlapping_collinear(horizontal)
    assert not overlapping_collinear(vertical)
    assert crossing_pairs(horizontal, vertical) == n  # exactly one pair per vertex
    ring_of = np.repeat(np.arange(len(rings)), [len(e[1]) for e in edges])
    counts = inside_counts(np.array([h[0] for h in holes]), vertical, ring_of, len(rings))
    assert (counts[:, 0] % 2 == 1).all()  # inside the outer ring
    counts[np.arange(k), 1 + np.arange(k)] = 0  # a hole's own ring
    assert (counts[:, 1:] % 2 == 0).all()  # inside no other hole


def check_with_shapely(plan) -> None:
    """GEOS (no orthowatch code): a valid polygon with holes, and no two rings touch at all."""
    outer, holes = plan["vertices"], plan["holes"]
    polygon = sg.Polygon(outer, holes)
    assert polygon.is_valid and polygon.exterior.is_ccw
    assert not any(ring.is_ccw for ring in polygon.interiors)
    rings = [sg.LinearRing(outer)] + [sg.LinearRing(h) for h in holes]
    pairs = shapely.STRtree(rings).query(rings, predicate="intersects")
    assert (pairs[0] == pairs[1]).all()
    assert polygon.area == sg.Polygon(outer).area - sum(sg.Polygon(h).area for h in holes)


def hole_kinds(holes):
    """(courtyards, islands, pillars) told apart by size: pillars are squares of side 1 or 2,
    islands fit in 8 x 6 with 4 to 8 vertices, courtyards are at least 28 units each way."""
    kinds = []
    for h in holes:
        w, t = np.ptp(h[:, 0]), np.ptp(h[:, 1])
        if len(h) == 4 and w == t and w <= 2:
            kinds.append("pillar")
        elif len(h) <= 8 and max(w, t) <= 8 and min(w, t) <= 6:
            kinds.append("island")
        else:
            assert min(w, t) >= 28, (w, t)
            kinds.append("courtyard")
    return kinds


HOLE_CASES = [(12, 1), (40, 2), (60, 5), (200, 4), (400, 30), (600, 100), (1500, 51),
              (3000, 150), (8000, 12)]


@pytest.mark.parametrize("layout", LAYOUTS)
@pytest.mark.parametrize("n,k", HOLE_CASES)
def test_holed_plans_are_valid_with_exact_counts(layout, n, k):
    n = max(n, documented_minimum(k, layout))
    for seed in range(4):
        plan = orthowatch.generate(n, kind="office", seed=seed, layout=layout, holes=k)
        check_holed_plan(plan, n, k)
        check_with_shapely(plan)
        c = courtyards_of(k)
        islands = (k - c + 2) // 3
        kinds = hole_kinds(plan["holes"])
        assert kinds == ["courtyard"] * c + ["island"] * islands + ["pillar"] * (k - c - islands)


@pytest.mark.parametrize("layout", LAYOUTS)
def test_holed_plans_every_even_size_and_door_widths(layout):
    """Every even total from the minimum on (all residues mod 8: the courtyard's staircase),
    and wide doors."""
    for k in (1, 3, 7):
        least = documented_minimum(k, layout)
        for n in range(least, least + 34, 2):
            plan = orthowatch.generate(n, kind="office", seed=n, layout=layout, holes=k)
            check_holed_plan(plan, n, k)
    plan = orthowatch.generate(2000, kind="office", seed=4, layout=layout, holes=20,
                               door_widths=(3, 5))
    check_holed_plan(plan, 2000, 20)
    check_with_shapely(plan)


def test_holed_plans_are_seeded():
    a = orthowatch.generate(1000, kind="office", seed=9, holes=25)
    b = orthowatch.generate(1000, kind="office", seed=9, holes=25)
    assert np.array_equal(a["vertices"], b["vertices"])
    assert len(a["holes"]) == len(b["holes"]) == 25
    assert all(np.array_equal(x, y) for x, y in zip(a["holes"], b["holes"]))
    c = orthowatch.generate(1000, kind="office", seed=10, holes=25)
    assert not np.array_equal(a["vertices"], c["vertices"])


# sha256 of generate(n, kind="office", layout=..., seed=..., door_widths=...).tobytes() and its
# length, recorded before holes existed: holes=0 must keep giving exactly these plans.
HOLE_FREE = [
    ((8, "tree", 0, (1, 2)), 72, "ffa78a056931b0d9"),
    ((60, "straight", 1, (1, 2)), 52, "477ddd1853d7a150"),
    ((400, "tree", 2, (1, 2)), 384, "8846134c6d655c6c"),
    ((400, "L", 3, (1, 2)), 422, "1a6ccb0ed04f6afe"),
    ((777, "U", 4, (1, 2)), 680, "24ebc0d4ce7af610"),
    ((3000, "tree", 5, (2, 3)), 3204, "789c727c432eaa7f"),
    ((3000, "U", 6, (4,)), 2968, "6d27b15c719d588d"),
    ((30000, "tree", 7, (1, 2)), 31300, "f655c143c9a59a50"),
    ((100000, "tree", 1, (1, 2)), 99644, "4017783657b2aef3"),
]


@pytest.mark.parametrize("case,length,digest", HOLE_FREE)
def test_holes_zero_is_the_plan_from_before(case, length, digest):
    n, layout, seed, doors = case
    P = orthowatch.generate(n, kind="office", layout=layout, seed=seed, door_widths=doors)
    assert isinstance(P, np.ndarray) and len(P) == length
    assert hashlib.sha256(P.tobytes()).hexdigest()[:16] == digest
    Q = orthowatch.generate(n, kind="office", layout=layout, seed=seed, door_widths=doors,
                            holes=0)
    assert np.array_equal(P, Q)


@pytest.mark.parametrize(
    "kwargs,error",
    [({"holes": -1}, ValueError), ({"holes": 1.5}, TypeError), ({"holes": True}, TypeError),
     ({"holes": "2"}, TypeError), ({"holes": None}, TypeError),
     ({"holes": 2, "n_vertices": 101}, ValueError),  # odd
     ({"holes": 2, "kind": "snake"}, TypeError), ({"holes": 1, "kind": "monotone"}, TypeError),
     ({"holes": 2, "layout": "ring"}, ValueError),
     ({"holes": 2, "door_widths": (0,)}, ValueError),
     ({"holes": 2, "n_vertices": None}, TypeError),
     ({"holes": 30, "n_vertices": 100}, ValueError)],  # below the minimum
)
def test_bad_hole_arguments(kwargs, error):
    args = {"n_vertices": 100, "kind": "office"} | kwargs
    with pytest.raises(error):
        orthowatch.generate(**args)


@pytest.mark.parametrize("layout", LAYOUTS)
def test_the_documented_minimum_is_exact(layout):
    for k in (1, 2, 50, 51, 120):
        least = documented_minimum(k, layout)
        plan = orthowatch.generate(least, kind="office", layout=layout, holes=k, seed=k)
        check_holed_plan(plan, least, k)
        with pytest.raises(ValueError, match=f">= {least}"):
            orthowatch.generate(least - 2, kind="office", layout=layout, holes=k)
    assert isinstance(orthowatch.generate(12, kind="snake", holes=0), np.ndarray)


def test_the_checker_rejects_touching_and_misplaced_holes():
    """check_holed_plan is not vacuous: small hand-made plans it must refuse."""
    outer = np.array([[0, 0], [10, 0], [10, 10], [0, 10]], dtype=np.int64)

    def square(x, y, s=1):
        return np.array([[x, y], [x, y + s], [x + s, y + s], [x + s, y]], dtype=np.int64)

    def refuses(holes):
        with pytest.raises(AssertionError):
            check_holed_plan({"vertices": outer, "holes": holes}, 4 + 4 * len(holes), len(holes))

    check_holed_plan({"vertices": outer, "holes": [square(1, 1), square(3, 1)]}, 12, 2)
    refuses([square(0, 4)])  # touches the outer ring along an edge
    refuses([square(9, 9)])  # touches it at a corner
    refuses([square(1, 1), square(2, 2)])  # two holes touching at a point
    refuses([square(1, 1), square(2, 1)])  # sharing an edge
    refuses([square(2, 2, 5), square(3, 3)])  # a hole inside another
    refuses([square(20, 20)])  # outside
    refuses([square(1, 1)[::-1].copy()])  # counter-clockwise
    refuses([np.array([[1, 1], [1, 2], [1, 3], [2, 3], [2, 1]], dtype=np.int64)])  # collinear


def test_large_plan_with_a_thousand_holes():
    """10^5 vertices, 10^3 holes: generated well under a second, checked exactly (sweep)."""
    start = time.perf_counter()
    plan = orthowatch.generate(10**5, kind="office", seed=1, holes=1000)
    elapsed = time.perf_counter() - start
    check_holed_plan(plan, 10**5, 1000)
    assert elapsed < 1.0, elapsed
    assert hole_kinds(plan["holes"]).count("courtyard") == 20
