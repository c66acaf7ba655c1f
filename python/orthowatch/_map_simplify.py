"""read_map(simplify=s): staircase steps shorter than s removed from a map's polygon, staying
inside the free space."""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import List, Optional, Tuple

import numpy as np

from ._grid import GridPolygon, from_occupancy_grid


# ---------------------------------------------------------------------------------------------
# simplify=s: remove staircase steps shorter than s, inside the free space.
# ---------------------------------------------------------------------------------------------

# Edges shorter than the step length are cut off with a rectangle of free cells:
#   a step (a turn to the interior, then one away from it, or the reverse): the outer of the
#     two parallel neighbouring edges moves inwards onto the line of the inner one;
#   a tab (two turns to the interior) narrower than s and less than s deep: cut off.
# A cut is made only if its rectangle is free cells that the start does not lie in, none of
# them s or more (Chebyshev, in cells) from every cell outside the unsimplified polygon, and
# removing them keeps the topology of the free cells and of their complement (the simple-set
# test on the rectangle's frame): no piece splits off, no hole opens or closes, no ring comes
# to touch another or itself. Every cut removes cells, so the result is a subset of the
# unsimplified polygon, on the same grid, within s of its boundary, and from_occupancy_grid
# turns it into a valid polygon with the same holes. Rounds of cuts run until none can be made
# (cuts that would change an edge another cut of the round changed wait for the next round,
# when the rings are rebuilt).


@dataclass(frozen=True)
class _Rings:
    """All rings of a polygon at once, in integer grid-line units, interior of P on the left
    (outer ring counter-clockwise, holes clockwise): vertex g, the vertex after it and the one
    before it in its ring; edge g runs from vertex g to vertex ``after[g]``."""

    xy: np.ndarray  # (n, 2) int64
    after: np.ndarray
    before: np.ndarray


def _rings(polygon: GridPolygon, origin: Tuple[float, float], resolution: float) -> _Rings:
    raw = [np.asarray(ring, dtype=np.float64) for ring in [polygon.vertices, *polygon.holes]]
    sizes = np.array([len(ring) for ring in raw])
    first = np.cumsum(sizes) - sizes
    starts = np.repeat(first, sizes)
    local = np.arange(int(sizes.sum())) - starts
    size = np.repeat(sizes, sizes)
    after, before = starts + (local + 1) % size, starts + (local - 1) % size
    xy = np.rint((np.concatenate(raw) - np.asarray(origin)) / resolution).astype(np.int64)
    cross = xy[:, 0] * xy[after, 1] - xy[after, 0] * xy[:, 1]
    twice_area = np.add.reduceat(cross, first)
    wrong = np.flatnonzero((twice_area < 0) == (np.arange(len(raw)) == 0))
    if len(wrong):  # from_occupancy_grid gives these orientations; turn any other round
        order = np.arange(len(xy))
        for k in wrong:
            order[first[k]:first[k] + sizes[k]] = order[first[k]:first[k] + sizes[k]][::-1]
        xy = xy[order]
    return _Rings(xy, after, before)


@dataclass(frozen=True)
class _Cut:
    area: int
    rows: Tuple[int, int]  # cells [r0, r1)
    cols: Tuple[int, int]  # cells [c0, c1)
    edges: Tuple[int, ...]  # the edges it changes (global indices)


def _cuts(rings: _Rings, limit: int) -> List[_Cut]:
    """Every cut that removes one edge shorter than ``limit`` cells (see above), smallest
    first."""
    xy, after, before = rings.xy, rings.after, rings.before
    edge = xy[after] - xy
    length = np.abs(edge).sum(axis=1)
    incoming = edge[before]
    turn = np.sign(incoming[:, 0] * edge[:, 1] - incoming[:, 1] * edge[:, 0])  # + left
    short = length < limit
    turn_end = turn[after]
    # A step whose previous edge is the outer one moves it by the edge: the rectangle spanned
    # by the vertices before and after. The reverse step moves the next edge back by the edge:
    # spanned by the edge's start and the vertex two on. A tab is cut to its shorter side's
    # depth, if that is short too.
    step_back = np.flatnonzero(short & (turn > 0) & (turn_end < 0))
    step_on = np.flatnonzero(short & (turn < 0) & (turn_end > 0))
    depth = np.minimum(length[before], length[after])
    tab = np.flatnonzero(short & (turn > 0) & (turn_end > 0) & (depth < limit))
    inward = -np.sign(incoming[tab])
    groups = [
        (step_back, xy[before[step_back]], xy[after[step_back]],
         [before[before[step_back]], before[step_back], step_back, after[step_back]]),
        (step_on, xy[step_on], xy[after[after[step_on]]],
         [before[step_on], step_on, after[step_on], after[after[step_on]]]),
        (tab, xy[tab], xy[after[tab]] + depth[tab, None] * inward,
         [before[before[tab]], before[tab], tab, after[tab], after[after[tab]]]),
    ]
    cuts = []
    for _, p, q, changed in groups:
        low, high = np.minimum(p, q), np.maximum(p, q)
        area = np.prod(high - low, axis=1)
        for m in range(len(p)):
            cuts.append(_Cut(int(area[m]), (int(low[m, 1]), int(high[m, 1])),
                             (int(low[m, 0]), int(high[m, 0])),
                             tuple(int(e[m]) for e in changed)))
    cuts.sort(key=lambda cut: cut.area)
    return cuts


def _frame(mask: np.ndarray, rows: Tuple[int, int],
           cols: Tuple[int, int]) -> Tuple[np.ndarray, np.ndarray]:
    """The cells around a rectangle of cells (``mask`` is padded by one cell, so the
    rectangle's cell (r, c) is mask[r + 1, c + 1]) in cyclic order: free, and is a corner."""
    (r0, r1), (c0, c1) = rows, cols
    bottom, top, left, right = r0, r1 + 1, c0, c1 + 1  # the frame's rows and columns
    free = np.concatenate([mask[bottom, left:right + 1], mask[bottom + 1:top + 1, right],
                           mask[top, left:right][::-1], mask[top - 1:bottom:-1, left]])
    corner = np.zeros(len(free), dtype=bool)
    width, height = right - left, top - bottom
    corner[[0, width, width + height, 2 * width + height]] = True
    return free, corner


def _keeps_topology(free: np.ndarray, corner: np.ndarray) -> bool:
    """The simple-set test of digital topology (free cells 4-connected, the others
    8-connected), on the rectangle's frame: removing the rectangle keeps every piece of free
    cells and every hole iff some frame cell is not free and the free frame cells that touch the
    rectangle by a side form exactly one run around the frame. (A free corner cell alone touches
    the rectangle only diagonally, and the cells either side of it touch each other diagonally,
    so it neither joins nor splits anything.) A removal that would join two holes, or a hole and
    the outside, diagonally fails the test too: so no ring comes to touch another or itself, and
    no two free cells come to meet only at a corner."""
    blocked = np.flatnonzero(~free)
    if len(blocked) == 0:
        return False  # the rectangle would become a hole
    shift = -int(blocked[0])  # start the walk at a blocked cell: no run wraps around
    free, corner = np.roll(free, shift), np.roll(corner, shift)
    run = np.cumsum(free & ~np.concatenate([[False], free[:-1]]))  # run number of each cell
    return len(np.unique(run[free & ~corner])) == 1


def _protected(start_cell: Optional[Tuple[float, float]], shape: Tuple[int, int]) -> np.ndarray:
    keep = np.zeros(shape, dtype=bool)
    if start_cell is not None:
        u, v = start_cell  # in cell units: every cell whose closed square holds the start
        for r in {math.floor(v), math.ceil(v) - 1}:
            for c in {math.floor(u), math.ceil(u) - 1}:
                if 0 <= r < shape[0] and 0 <= c < shape[1]:
                    keep[r, c] = True
    return keep


def _eroded(cells: np.ndarray, radius: int) -> np.ndarray:
    """The cells whose (2 radius + 1)-square of cells is all in ``cells`` (off the grid is
    not): an erosion by a square, one axis at a time."""
    out = cells
    for axis in (0, 1):
        n = out.shape[axis]
        padded = np.pad(out, [(radius, radius) if a == axis else (0, 0) for a in (0, 1)])
        acc = out.copy()
        for k in range(2 * radius + 1):
            acc &= padded[k:k + n] if axis == 0 else padded[:, k:k + n]
        out = acc
    return out


def _deep_cells(cells: np.ndarray, limit: int) -> np.ndarray:
    """Prefix sums (with a zero row and column first) of the cells at least ``limit`` cells
    from every cell outside (Chebyshev distance): no cut may take one of them."""
    deep = _eroded(cells, limit - 1)
    return np.pad(np.cumsum(np.cumsum(deep, axis=0, dtype=np.int64), axis=1), ((1, 0), (1, 0)))


def _has_deep(prefix: np.ndarray, rows: Tuple[int, int], cols: Tuple[int, int]) -> bool:
    (r0, r1), (c0, c1) = rows, cols
    return bool(prefix[r1, c1] - prefix[r0, c1] - prefix[r1, c0] + prefix[r0, c0] > 0)


def _cut_round(polygon: GridPolygon, mask: np.ndarray, keep: np.ndarray, deep: np.ndarray,
               origin: Tuple[float, float], resolution: float, limit: int) -> int:
    """One round of cuts on the rings of ``polygon`` (the cells of ``mask``, padded by one);
    returns the number of cuts made. ``keep``: cells no cut may take (the start's). Cuts that
    change an edge another cut of this round changed wait for the next round, when the rings
    are rebuilt."""
    rings = _rings(polygon, origin, resolution)
    used = np.zeros(len(rings.xy), dtype=bool)
    height, width = keep.shape
    made = 0
    for cut in _cuts(rings, limit):
        (r0, r1), (c0, c1) = cut.rows, cut.cols
        edges = list(cut.edges)
        if used[edges].any() or not (0 <= r0 < r1 <= height and 0 <= c0 < c1 <= width):
            continue
        inner = mask[r0 + 1:r1 + 1, c0 + 1:c1 + 1]
        if (not inner.all() or keep[r0:r1, c0:c1].any() or _has_deep(deep, cut.rows, cut.cols)
                or not _keeps_topology(*_frame(mask, cut.rows, cut.cols))):
            continue
        inner[...] = False
        used[edges] = True
        made += 1
    return made


def _polygon_cells(polygon: GridPolygon, shape: Tuple[int, int], origin: Tuple[float, float],
                   resolution: float) -> np.ndarray:
    """The cells inside the polygon, exactly (even-odd: a vertical edge from row y0 to y1 at
    grid line x toggles the cells right of it in those rows)."""
    rings = _rings(polygon, origin, resolution)
    a, b = rings.xy, rings.xy[rings.after]
    vertical = (a[:, 0] == b[:, 0])
    x = a[vertical, 0]
    ends = np.concatenate([a[vertical, 1], b[vertical, 1]])
    toggles = np.zeros((shape[0] + 1, shape[1] + 1), dtype=np.uint8)
    np.bitwise_xor.at(toggles, (ends, np.concatenate([x, x])), 1)
    inside = np.bitwise_xor.accumulate(np.bitwise_xor.accumulate(toggles, axis=0), axis=1)
    cells: np.ndarray = inside[:shape[0], :shape[1]] == 1
    return cells


def _simplified(polygon: GridPolygon, shape: Tuple[int, int], origin: Tuple[float, float],
                resolution: float, length: float, start: Optional[Tuple[float, float]],
                max_rounds: int = 64) -> GridPolygon:
    """Cuts rounds of short edges until none is left that can be cut (or a round does not
    lower the vertex count): the polygon with the fewest vertices seen."""
    # An edge of k cells is shorter than s iff k < s / resolution, compared exactly.
    limit = math.ceil(Fraction(length) / Fraction(resolution))
    if limit <= 1:
        return polygon
    cells = _polygon_cells(polygon, shape, origin, resolution)
    deep = _deep_cells(cells, limit)
    mask = np.pad(cells, 1)
    start_cell = None if start is None else ((start[0] - origin[0]) / resolution,
                                             (start[1] - origin[1]) / resolution)
    keep = _protected(start_cell, shape)
    best, best_count = polygon, _vertex_count(polygon)
    for _ in range(max_rounds):
        if _cut_round(best, mask, keep, deep, origin, resolution, limit) == 0:
            break
        candidate = from_occupancy_grid(mask[1:-1, 1:-1], resolution, origin, start=start)
        count = _vertex_count(candidate)
        if count >= best_count:
            break
        best, best_count = candidate, count
    return best


def _vertex_count(polygon: GridPolygon) -> int:
    return len(polygon.vertices) + sum(len(hole) for hole in polygon.holes)
