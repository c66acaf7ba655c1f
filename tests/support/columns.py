"""Random x-monotone polygons built column by column, for the sweeps against the brute force.

``orthowatch.generate(slabs=...)`` draws its coordinates from a small range. This generator draws
each column's interval from a height range of its own (4 to 30 here), with widths 1-3, so long
corridors, narrow necks and interleaved end intervals are common. It found a counterexample to
Conjecture 4 of docs/theory/ that 3,000 generated polygons had not shown (see
tests/theory/test_float_axis_tails.py). Standard library only; deterministic in the ``random.Random``
it is given.
"""

from __future__ import annotations

import random
from typing import List, Tuple

Column = Tuple[int, int]
Point = Tuple[int, int]


def random_columns(rng: random.Random, count: int, height: int) -> Tuple[List[int], List[Column]]:
    """Column boundaries x_0 < ... < x_count and one interval [lo, hi] per column, each in
    [0, height], consecutive ones overlapping in more than a point and never equal (so every
    boundary is a slab boundary)."""
    xs = [0]
    for _ in range(count):
        xs.append(xs[-1] + rng.randint(1, 3))
    cols: List[Column] = []
    while len(cols) < count:
        lo, hi = sorted(rng.sample(range(height + 1), 2))
        if cols:
            plo, phi = cols[-1]
            if max(lo, plo) >= min(hi, phi) or (lo, hi) == (plo, phi):
                continue
        cols.append((lo, hi))
    return xs, cols


def ring_from_columns(xs: List[int], cols: List[Column]) -> List[Point]:
    """The counter-clockwise boundary of the union of the columns [x_j, x_j+1] x [lo_j, hi_j]:
    the lower chain left to right, then the upper chain right to left, without repeated or
    collinear vertices."""
    pts: List[Point] = []
    for j, (lo, _) in enumerate(cols):
        pts += [(xs[j], lo), (xs[j + 1], lo)]
    for j in range(len(cols) - 1, -1, -1):
        hi = cols[j][1]
        pts += [(xs[j + 1], hi), (xs[j], hi)]
    ring: List[Point] = []
    for p in pts:
        if not ring or ring[-1] != p:
            ring.append(p)
    if ring[0] == ring[-1]:
        ring.pop()
    changed = True
    while changed:
        changed = False
        for i in range(len(ring)):
            a, b, c = ring[i - 1], ring[i], ring[(i + 1) % len(ring)]
            if a[0] == b[0] == c[0] or a[1] == b[1] == c[1]:
                del ring[i]
                changed = True
                break
    return ring


def column_polygon(seed: int, max_columns: int = 14) -> List[Point]:
    """One polygon of 1..max_columns columns, deterministic in the seed."""
    rng = random.Random(seed)
    count = rng.randint(1, max_columns)
    return ring_from_columns(*random_columns(rng, count, rng.choice([4, 8, 16, 30])))


def _nest_one_end(rng: random.Random, xs: List[int], cols: List[Column], left: bool) -> None:
    """Adds 1-3 columns at one end, each inside its neighbour, so that the end nests."""
    for _ in range(rng.randint(1, 3)):
        lo, hi = cols[0] if left else cols[-1]
        if hi - lo < 3:
            return
        new_lo = rng.randint(lo, lo + (hi - lo) // 2 - 1) if rng.random() < 0.7 else lo + 1
        new_hi = rng.randint(max(new_lo + 1, hi - (hi - lo) // 2 + 1), hi)
        if (new_lo, new_hi) == (lo, hi):
            new_lo = lo + 1
        width = rng.randint(1, 3)
        if left:
            cols.insert(0, (new_lo, new_hi))
            xs.insert(0, xs[0] - width)
        else:
            cols.append((new_lo, new_hi))
            xs.append(xs[-1] + width)


def two_sided_polygon(seed: int) -> List[Point]:
    """A corridor of 2-7 random columns (heights up to 8-24) with 1-3 nested columns added at
    each end, so that routes must watch both ends from inside (docs/theory/, Conjecture 4')."""
    rng = random.Random(seed)
    xs, cols = random_columns(rng, rng.randint(2, 7), rng.randint(8, 24))
    _nest_one_end(rng, xs, cols, left=True)
    _nest_one_end(rng, xs, cols, left=False)
    return ring_from_columns(xs, cols)
