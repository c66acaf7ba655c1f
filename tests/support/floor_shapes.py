"""Small floor plans that are neither monotone nor path polygons, for the brute-force sweeps.

Each is a union of unit grid cells traced into one counter-clockwise ring (tests/oracles/
polyominoes.py): T, plus, H, E and comb shapes, corridors with rooms on both sides behind
doors, and trees of corridors, at random sizes and positions. ``general_floor(rng)`` draws one
of them; ``KINDS`` names them. Every shape is checked to be a valid polyomino (connected, no
hole, no pinch).
"""

from __future__ import annotations

import random
from typing import Callable, Dict, List, Set, Tuple

from tests.oracles.polyominoes import trace, valid_polyomino

Cells = Set[Tuple[int, int]]


def _box(i0: int, i1: int, j0: int, j1: int) -> Cells:
    """The cells [i0, i1) x [j0, j1)."""
    return {(i, j) for i in range(i0, i1) for j in range(j0, j1)}


def _t(rng: random.Random) -> Cells:
    w, stem = rng.randint(3, 6), rng.randint(2, 4)
    at = rng.randint(1, w - 2)
    return _box(0, w, stem, stem + rng.randint(1, 2)) | _box(at, at + 1, 0, stem)


def _plus(rng: random.Random) -> Cells:
    arm = [rng.randint(1, 3) for _ in range(4)]
    return _box(0, arm[0] + arm[1] + 1, arm[2], arm[2] + 1) | _box(arm[0], arm[0] + 1, 0,
                                                                    arm[2] + arm[3] + 1)


def _h(rng: random.Random) -> Cells:
    h, gap = rng.randint(3, 5), rng.randint(1, 3)
    bar = rng.randint(1, h - 2)
    return _box(0, 1, 0, h) | _box(1 + gap, 2 + gap, 0, h) | _box(1, 1 + gap, bar, bar + 1)


def _e(rng: random.Random) -> Cells:
    arms, length = rng.randint(3, 4), rng.randint(1, 3)
    cells = _box(0, 1, 0, 2 * arms - 1)
    for k in range(arms):
        cells |= _box(1, 1 + rng.randint(1, length), 2 * k, 2 * k + 1)
    return cells


def _comb(rng: random.Random) -> Cells:
    """A spine with teeth up and down, some teeth ending in a wider room (not monotone)."""
    teeth = rng.randint(2, 3)
    cells = _box(0, 2 * teeth + 1, 2, 3)
    for k in range(teeth):
        i = 2 * k + 1
        up = rng.random() < 0.5
        cells |= _box(i, i + 1, 3, 4) if up else _box(i, i + 1, 1, 2)
        if rng.random() < 0.6:
            cells |= _box(i - 1, i + 2, 4, 5) if up else _box(i - 1, i + 2, 0, 1)
    return cells


def _rooms_on_both_sides(rng: random.Random) -> Cells:
    """A corridor with rooms above and below, each behind a one-cell door."""
    slots = 2
    cells = _box(0, 3 * slots, 2, 3)
    for k in range(slots):
        for up in (True, False):
            if rng.random() < 0.35:
                continue
            door = 3 * k + rng.randint(0, 2)
            width = rng.randint(1, 3)
            left = max(3 * k, door - rng.randint(0, width - 1))
            right = min(3 * k + 3, max(door + 1, left + width))
            if up:
                cells |= _box(door, door + 1, 3, 4) | _box(left, right, 4, 5)
            else:
                cells |= _box(door, door + 1, 1, 2) | _box(left, right, 0, 1)
    return cells


def _corridor_tree(rng: random.Random) -> Cells:
    """A main corridor with branches up and down, each branch maybe with a side arm."""
    length = rng.randint(5, 8)
    cells = _box(0, length, 0, 1)
    for i in range(1, length - 1, 2):
        if rng.random() < 0.4:
            continue
        up = rng.random() < 0.5
        reach = rng.randint(2, 3)
        cells |= _box(i, i + 1, 1, 1 + reach) if up else _box(i, i + 1, -reach, 0)
        if rng.random() < 0.5:
            j = reach if up else -reach
            side = rng.choice((-1, 1))
            cells |= {(i + side, j)}
    return cells


def _with_end_rooms(shape: Callable[[random.Random], Cells]) -> Callable[[random.Random], Cells]:
    """The shape with a room, wider than the arm, across the end of some of its arms: the
    T, plus, H and E are monotone in one direction, and end rooms make them monotone in none."""

    def decorated(rng: random.Random) -> Cells:
        cells = shape(rng)
        ends = sorted(c for c in cells if len(_neighbours(c, cells)) == 1)
        for i, j in rng.sample(ends, k=min(len(ends), rng.randint(1, 2))):
            near = _neighbours((i, j), cells)
            if len(near) != 1:  # a room added before reached this end
                continue
            ni, nj = near[0]
            di, dj = i - ni, j - nj  # the arm's direction, outwards
            if di:
                cells |= {(i + di, j + k) for k in (-1, 0, 1)}
            else:
                cells |= {(i + k, j + dj) for k in (-1, 0, 1)}
        return cells

    return decorated


def _neighbours(c: Tuple[int, int], cells: Cells) -> List[Tuple[int, int]]:
    i, j = c
    return [n for n in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)) if n in cells]


KINDS: Dict[str, Callable[[random.Random], Cells]] = {
    "T": _with_end_rooms(_t),
    "plus": _with_end_rooms(_plus),
    "H": _with_end_rooms(_h),
    "E": _with_end_rooms(_e),
    "comb": _comb,
    "rooms": _rooms_on_both_sides,
    "tree": _corridor_tree,
}


def corners(ring: List[Tuple[int, int]]) -> List[Tuple[int, int]]:
    """The ring without its collinear middle vertices (the trace has one per unit step)."""
    n = len(ring)
    return [p for i, p in enumerate(ring)
            if not (ring[i - 1][0] == p[0] == ring[(i + 1) % n][0]
                    or ring[i - 1][1] == p[1] == ring[(i + 1) % n][1])]


def floor(kind: str, rng: random.Random) -> List[Tuple[int, int]]:
    """One valid shape of this kind, as a counter-clockwise ring of integer corner points."""
    while True:
        cells = KINDS[kind](rng)
        if valid_polyomino(cells):
            return corners(trace(cells))


def general_floor(rng: random.Random) -> Tuple[str, List[Tuple[int, int]]]:
    """A shape of a random kind, and its kind."""
    kind = rng.choice(sorted(KINDS))
    return kind, floor(kind, rng)


def monotone(ring: List[Tuple[float, float]], axis: int) -> bool:
    """Monotone along ``axis`` (0: x): exactly two of the edges across that axis are local
    extrema of the boundary (the edges at the two ends)."""
    n, extrema = len(ring), 0
    for i in range(n):
        a, b = ring[i], ring[(i + 1) % n]
        if a[axis] != b[axis]:
            continue
        before, after = ring[i - 1], ring[(i + 2) % n]
        if (before[axis] < a[axis]) != (after[axis] > b[axis]):
            extrema += 1
    return extrema == 2


def stretched(ring: List[Tuple[int, int]], rng: random.Random) -> List[Tuple[float, float]]:
    """The ring with each axis's integer values mapped increasingly onto sums of random gaps
    that are not integers (0.1, 0.3, ... have no exact binary form): the same shape up to the
    order type, so the same routes, but lengths that a double sum could round."""
    def axis_map(values):
        out, at = {}, rng.choice((-0.7, 0.0, 2.3))
        for v in sorted(set(values)):
            out[v] = at
            at += rng.choice((0.1, 0.3, 0.7, 1.1, 2.5))
        return out

    mx, my = axis_map(p[0] for p in ring), axis_map(p[1] for p in ring)
    return [(mx[x], my[y]) for x, y in ring]
