"""Small random orthogonal polygons WITH HOLES, for the brute-force sweeps.

A polygon with holes is the mapping ``{"vertices": outer_ring, "holes": [ring, ...]}`` that the
brute forces (tests/oracles/brute_coverage.py, brute_optimal.py) accept.  The generator works on
unit cells (tests/oracles/polyominoes.py): the outer region is a random non-convex polyomino
(connected, no hole, no pinch; 8 to 16 corners) scaled by ``SCALE`` = 3, and each hole is a small
polyomino of scaled cells (a 1x1, 1x2, 2x2 ... rectangle, or an L, T, S or U of at most 8
corners) placed so that the hole together with its ring of 8-neighbour cells lies in the outer
region and avoids the other holes.  So every hole is strictly inside the outer ring, and the
closed holes are pairwise at distance >= 1 from each other and from the outer ring: nothing
touches, not even at a point.  Coordinates are small non-negative integers (at most 3 * 5).

``holed_polygon(rng, holes=None)`` draws one polygon (1 to 3 holes when ``holes`` is None);
``holed_cells`` also returns its unit cells (for slow sample-grid oracles); ``stretched`` maps
the integer grid onto non-integer, exactly representable doubles (hole-free rings too);
``rings_of`` and ``in_polygon`` are small helpers for tests.  Outer rings are
counter-clockwise, holes clockwise (the GeoJSON convention); the brute forces accept either.
"""

from __future__ import annotations

import random
from typing import Any, Dict, List, Optional, Sequence, Set, Tuple, Union

from tests.oracles.polyominoes import point_in_polygon, random_polyomino, trace, valid_polyomino

Cells = Set[Tuple[int, int]]
Ring = List[Tuple[int, int]]
Polygon = Dict[str, Any]

SCALE = 3
MIN_OUTER, MAX_OUTER = 8, 16  # corners of the outer ring
MAX_HOLE = 8  # corners of a hole


def corners(ring: Sequence[Tuple[int, int]]) -> Ring:
    """The ring without its collinear middle vertices (the trace has one per unit step)."""
    n = len(ring)
    return [(p[0], p[1]) for i, p in enumerate(ring)
            if not (ring[i - 1][0] == p[0] == ring[(i + 1) % n][0]
                    or ring[i - 1][1] == p[1] == ring[(i + 1) % n][1])]  # fmt: skip


def _outer_cells(rng: random.Random) -> Cells:
    """A valid, non-convex polyomino with MIN_OUTER..MAX_OUTER corners, scaled by SCALE."""
    while True:
        cells = random_polyomino(rng)
        if not valid_polyomino(cells):
            continue
        if MIN_OUTER <= len(corners(trace(cells))) <= MAX_OUTER:
            return {(SCALE * i + a, SCALE * j + b) for i, j in cells
                    for a in range(SCALE) for b in range(SCALE)}  # fmt: skip


def _hole_shape(rng: random.Random) -> Cells:
    """A small hole, as cells anchored at (0, 0): a rectangle or a polyomino of <= 8 corners."""
    if rng.random() < 0.5:
        w, h = rng.choice([(1, 1), (1, 1), (2, 1), (1, 2), (2, 2), (3, 1), (1, 3)])
        return {(i, j) for i in range(w) for j in range(h)}
    while True:
        w, h = rng.randint(2, 3), rng.randint(2, 3)
        box = [(i, j) for i in range(w) for j in range(h)]
        cells = set(rng.sample(box, rng.randint(3, len(box) - 1)))
        if valid_polyomino(cells) and len(corners(trace(cells))) <= MAX_HOLE:
            return cells


def _dilated(cells: Cells) -> Cells:
    return {(i + a, j + b) for i, j in cells for a in (-1, 0, 1) for b in (-1, 0, 1)}


def holed_cells(rng: random.Random, holes: Optional[int] = None) -> Tuple[Polygon, Cells]:
    """(polygon, cells): a random polygon with ``holes`` holes (None: 1 to 3) and the set of unit
    cells (i, j) -- the square [i, i+1] x [j, j+1] -- whose union is P."""
    want = rng.randint(1, 3) if holes is None else holes
    if not 0 <= want <= 3:
        raise ValueError(f"holes must be 0..3, not {want!r}")
    while True:
        outer = _outer_cells(rng)
        free = set(outer)  # cells that may still hold a hole: inside, away from other holes
        placed: List[Cells] = []
        for _ in range(8 * want):  # hole shapes to try
            if len(placed) == want:
                break
            shape = _hole_shape(rng)
            spots = sorted(outer)
            rng.shuffle(spots)
            for ai, aj in spots:
                hole = {(ai + i, aj + j) for i, j in shape}
                if _dilated(hole) <= free:
                    placed.append(hole)
                    free -= _dilated(hole)
                    break
        if len(placed) < want:
            continue
        polygon: Polygon = {
            "vertices": corners(trace(outer)),
            "holes": [corners(trace(h))[::-1] for h in placed],
        }
        cells = outer.difference(*placed)
        return polygon, cells


def holed_polygon(rng: random.Random, holes: Optional[int] = None) -> Polygon:
    """A random orthogonal polygon with holes: ``{"vertices": [...], "holes": [[...], ...]}``
    with small integer coordinates; ``holes`` holes (None: 1 to 3, uniformly)."""
    return holed_cells(rng, holes)[0]


def rings_of(polygon: Union[Polygon, Sequence]) -> List[list]:
    """[outer ring, hole, ...] of a polygon mapping, or [ring] of a hole-free vertex list."""
    if isinstance(polygon, dict):
        holes: Any = polygon.get("holes", [])
        return [list(polygon["vertices"])] + [list(h) for h in holes]
    return [list(polygon)]


def in_polygon(pt, polygon) -> bool:
    """Exact membership in the closed P: in the closed outer region and in no hole's open
    interior.  pt and the polygon in the same (integer or Fraction) coordinates."""
    outer, *holes = rings_of(polygon)
    if not point_in_polygon(pt, outer):
        return False
    for h in holes:
        n = len(h)
        on_edge = any(min(h[k][0], h[(k + 1) % n][0]) <= pt[0] <= max(h[k][0], h[(k + 1) % n][0])
                      and min(h[k][1], h[(k + 1) % n][1]) <= pt[1]
                      <= max(h[k][1], h[(k + 1) % n][1]) for k in range(n))  # fmt: skip
        if point_in_polygon(pt, h) and not on_edge:
            return False
    return True


def stretched(polygon, rng: random.Random):
    """The polygon with each axis's integer values mapped increasingly onto sums of random gaps
    that are not integers (0.1, 0.3, ... have no exact binary form; every value is a double and
    is used exactly): the same shape up to the order type, so the same routes, but lengths that
    a double sum could round.  One map per axis for all rings, so holes stay inside and apart.
    A hole-free vertex list gives a vertex list (as tests/support/floor_shapes.stretched), a
    mapping gives a mapping."""

    def axis_map(values):
        out, at = {}, rng.choice((-0.7, 0.0, 2.3))
        for v in sorted(set(values)):
            out[v] = at
            at += rng.choice((0.1, 0.3, 0.7, 1.1, 2.5))
        return out

    rings = rings_of(polygon)
    mx = axis_map(p[0] for r in rings for p in r)
    my = axis_map(p[1] for r in rings for p in r)
    mapped = [[(mx[x], my[y]) for x, y in r] for r in rings]
    if isinstance(polygon, dict):
        return {"vertices": mapped[0], "holes": mapped[1:]}
    return mapped[0]
