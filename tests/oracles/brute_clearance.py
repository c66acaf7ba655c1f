"""Brute force for clearance: where a square robot's centre may go in a union of unit cells.

Independent of orthowatch. P is the union of the closed unit cells [i, i+1] x [j, j+1] of a set.
For a centre c whose square [c - r, c + r]^2 has no side on a grid line, the closed square lies
in P iff every unit cell it overlaps with positive area is in the set (a cell it only touches
along a line would need a side on a grid line). Sample centres sit on a fine grid of step
1/STEPS, offset by half a step, and r is a multiple of 1/4 that is not a multiple of the step
offset, so no square side is on a grid line and no sample is on the boundary of the erosion
(whose sides are integers plus or minus r).
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Iterator, Set, Tuple

Cell = Tuple[int, int]
STEPS = 8  # samples per unit length


def square_fits(cells: Set[Cell], cx: Fraction, cy: Fraction, r: Fraction) -> bool:
    """Whether the closed square of half-width r around (cx, cy) lies in the union of cells."""
    i0, i1 = math.floor(cx - r), math.ceil(cx + r)
    j0, j1 = math.floor(cy - r), math.ceil(cy + r)
    return all((i, j) in cells for i in range(i0, i1) for j in range(j0, j1))


def sample_centres(cells: Set[Cell]) -> Iterator[Tuple[Fraction, Fraction]]:
    """Centres on the fine grid over the cells' bounding box (half a step off every line)."""
    xs = [i for i, _ in cells]
    ys = [j for _, j in cells]
    half = Fraction(1, 2 * STEPS)
    for a in range(min(xs) * STEPS, (max(xs) + 1) * STEPS):
        for b in range(min(ys) * STEPS, (max(ys) + 1) * STEPS):
            yield Fraction(a, STEPS) + half, Fraction(b, STEPS) + half


def fine_erosion(cells: Set[Cell], r: Fraction) -> Set[Tuple[int, int]]:
    """The fine-grid squares (a, b) whose centre's robot square fits."""
    half = Fraction(1, 2 * STEPS)
    out = set()
    for cx, cy in sample_centres(cells):
        if square_fits(cells, cx, cy, r):
            out.add((int((cx - half) * STEPS), int((cy - half) * STEPS)))
    return out


def has_corner_contact(fine: Set[Tuple[int, int]]) -> bool:
    """Two fine squares of the region meeting only at a corner (the region pinches there)."""
    for a, b in fine:
        for da in (-1, 1):
            if (a + da, b + 1) in fine and (a + da, b) not in fine and (a, b + 1) not in fine:
                return True
    return False
