"""orthowatch._core.vertical_decomposition against two brute-force constructions from unit cells.

The vertical decomposition (cpp/include/orthowatch/decomposition.hpp) cuts P along the extension
of the vertical edge at every reflex vertex, into the interior until the boundary. Two independent
constructions on a polyomino (a union of unit cells; every polygon here is one after rank
compression of its coordinates):

A. Columns. Every cell of the decomposition is a rectangle whose top and bottom lie on the
   boundary (a boundary vertex inside its top or bottom would carry a vertical edge, which bounds
   the cell if the vertex is convex and is extended into a cut if it is reflex), so its part in a
   unit column is a maximal vertical run of unit cells. Two horizontally adjacent runs with
   different (bottom, top) cannot be in one rectangle. Two with the same (bottom, top) are always in
   one cell: on the line x between them, inside (bottom, top), P lies on both sides, so there is
   no vertical edge there (an edge has P on one side only) and no vertex; a cut would have to
   enter the span through (x, bottom) or (x, top), where a vertex would meet the boundary running
   straight along y = bottom (or top) on both sides of x plus a vertical edge: three edges at one
   vertex, impossible; and a cut through a non-vertex point continues only inside P, while just
   below (x, bottom) both columns are outside. So: cells = maximal horizontal chains of column
   runs with equal (bottom, top).
B. Cuts, literally. For every reflex vertex of the clean ring, walk from the vertex along the
   continuation of its vertical edge, unit step by unit step, while the unit segment has P on both
   sides; mark those unit segments as cuts. Join unit cells across every unit side that is neither
   a polygon edge nor a cut (union-find); each component must be a full rectangle: a cell.
Both are checked on hand cases first, then against each other and against orthowatch.
"""

from __future__ import annotations

import random
from fractions import Fraction as Fr

import numpy as np
import pytest

import orthowatch
from orthowatch import InvalidPolygonError
from orthowatch import _core, _verify

from tests.oracles.polyominoes import (
    cells_of_ring, random_polyomino, snake, trace, valid_polyomino)

# ------------------------------------------------------------------------------ brute forces


def cells_by_columns(cells):
    """Construction A: {(x_left, x_right, y_bottom, y_top)} in unit coordinates."""
    runs = {}  # column i -> list of (bottom, top)
    for i in sorted({c[0] for c in cells}):
        js = sorted(j for ii, j in cells if ii == i)
        col, start = [], js[0]
        for a, b in zip(js, js[1:] + [None]):
            if b != a + 1:
                col.append((start, a + 1))
                start = b
        runs[i] = col
    out = set()
    for i, col in runs.items():
        for run in col:
            if run in runs.get(i - 1, []):
                continue  # not the leftmost run of its chain
            k = i
            while run in runs.get(k + 1, []):
                k += 1
            out.add((i, k + 1, run[0], run[1]))
    return out


def clean_ring(ring):
    ring = list(ring)
    changed = True
    while changed:
        changed = False
        for k in range(len(ring)):
            a, b, c = ring[k - 1], ring[k], ring[(k + 1) % len(ring)]
            if a[0] == b[0] == c[0] or a[1] == b[1] == c[1]:
                del ring[k]
                changed = True
                break
    return ring


def sign(v):
    return (v > 0) - (v < 0)


def cells_by_cuts(cells, ring):
    """Construction B: {(x_left, x_right, y_bottom, y_top)} in unit coordinates; `ring` is the
    counter-clockwise boundary of the polyomino `cells`."""
    ring = clean_ring(ring)
    n = len(ring)

    def both_sides(x, y):  # the unit segment x, [y, y+1] has P on both sides
        return (x - 1, y) in cells and (x, y) in cells

    cuts = set()  # (x, y): unit segment on line x from y to y + 1
    for k in range(n):
        u, v, w = ring[k - 1], ring[k], ring[(k + 1) % n]
        cross = (v[0] - u[0]) * (w[1] - v[1]) - (v[1] - u[1]) * (w[0] - v[0])
        if cross >= 0:
            continue  # convex (counter-clockwise ring: reflex vertices turn right)
        d = sign(v[1] - u[1]) if u[0] == v[0] else -sign(w[1] - v[1])  # continue the vertical edge
        x, y = v
        while True:
            lo = y if d > 0 else y - 1
            if not both_sides(x, lo):
                break
            cuts.add((x, lo))
            y += d
        assert y != v[1], ("a reflex vertex's extension must enter P", v)
    parent = {c: c for c in cells}

    def find(c):
        while parent[c] != c:
            parent[c] = parent[parent[c]]
            c = parent[c]
        return c

    for i, j in cells:
        if (i, j + 1) in cells:  # a horizontal unit side between two cells of P: never an edge
            parent[find((i, j))] = find((i, j + 1))
        if (i + 1, j) in cells and (i + 1, j) not in cuts:
            parent[find((i, j))] = find((i + 1, j))
    groups = {}
    for c in cells:
        groups.setdefault(find(c), []).append(c)
    out = set()
    for g in groups.values():
        x0, x1 = min(c[0] for c in g), max(c[0] for c in g) + 1
        y0, y1 = min(c[1] for c in g), max(c[1] for c in g) + 1
        assert len(g) == (x1 - x0) * (y1 - y0), ("a component is not a rectangle", g)
        out.add((x0, x1, y0, y1))
    return out


def neighbours(cell_list):
    """Pairs (a, b): b across the right side of a, sharing a part of positive length."""
    out = set()
    for a, ca in enumerate(cell_list):
        for b, cb in enumerate(cell_list):
            if ca[1] == cb[0] and max(ca[2], cb[2]) < min(ca[3], cb[3]):
                out.add((a, b))
    return out


# --------------------------------------------------------------------------------- helpers


def decompose(vertices):
    cells, right, _path, _why = _core.vertical_decomposition(np.ascontiguousarray(vertices, dtype=np.float64))
    assert cells.dtype == np.float64 and cells.ndim == 2 and cells.shape[1] == 4
    assert len(right) == len(cells)
    return [tuple(map(float, c)) for c in cells], [list(r) for r in right]


def shoelace(ring):
    pts = [(Fr(x), Fr(y)) for x, y in ring]
    return sum((x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1])), Fr(0)) / 2


def check_structure(vertices, cell_list, right):
    """Areas, disjointness, neighbour lists."""
    for x0, x1, y0, y1 in cell_list:
        assert x0 < x1 and y0 < y1
    total = sum((Fr(x1) - Fr(x0)) * (Fr(y1) - Fr(y0)) for x0, x1, y0, y1 in cell_list)
    assert total == abs(shoelace(vertices))
    for a in range(len(cell_list)):
        for b in range(a):
            A, B = cell_list[a], cell_list[b]
            assert not (max(A[0], B[0]) < min(A[1], B[1]) and max(A[2], B[2]) < min(A[3], B[3]))
    assert {(a, b) for a, r in enumerate(right) for b in r} == neighbours(cell_list)
    for r in right:
        assert len(set(r)) == len(r)
        assert [cell_list[b][2] for b in r] == sorted(cell_list[b][2] for b in r), "sorted by y"


def mapped(unit_cells, fx, fy):
    out = set()
    for x0, x1, y0, y1 in unit_cells:
        a, b = sorted((fx[x0], fx[x1]))
        c, d = sorted((fy[y0], fy[y1]))
        out.add((a, b, c, d))
    return out


def coordinate_map(rng, n):
    kind = rng.random()
    if kind < 0.3:
        vals = [float(i) for i in range(n + 1)]
    elif kind < 0.5:
        off = rng.randint(-5, 5)
        vals = [off + i / 2 for i in range(n + 1)]
    else:
        v = Fr(rng.randint(-9, 9), rng.choice([1, 2, 3, 7]))
        off = rng.choice([0, 0, 10**6, -(2**33), Fr(1, 3)])
        vals = []
        for _ in range(n + 1):
            vals.append(float(v + off))
            v += Fr(rng.randint(1, 9), rng.choice([1, 2, 3, 7, 1024]))
    if rng.random() < 0.3:
        vals = [-v for v in vals]
    if not (all(a < b for a, b in zip(vals, vals[1:])) or all(a > b for a, b in zip(vals, vals[1:]))):
        return coordinate_map(rng, n)
    return vals


def ccw(ring):
    return ring if shoelace(ring) > 0 else ring[::-1]


# ------------------------------------------------------------------------------- hand cases

U_POLY = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
HAND = {
    "rectangle": ([(0, 0), (3, 0), (3, 1), (0, 1)], {(0, 3, 0, 1)}),
    # Reflex vertices (1,1) and (2,1): the notch walls extend down to the floor.
    "U": (U_POLY, {(0, 1, 0, 3), (1, 2, 0, 1), (2, 3, 0, 3)}),
    # L: reflex (1,1), its edge (1,1)-(1,2) extends down to y = 0.
    "L": ([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)], {(0, 1, 0, 2), (1, 2, 0, 1)}),
    # Open to the right: the wall (1,1)-(1,2) extends down from (1,1) and up from (1,2).
    "C": ([(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (3, 2), (3, 3), (0, 3)],
          {(0, 1, 0, 3), (1, 3, 0, 1), (1, 3, 2, 3)}),
    # Z: reflex (2,2) (edge (2,0)-(2,2) extends up to 3) and (1,1) (edge (1,3)-(1,1) down to 0).
    "Z": ([(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)],
          {(0, 1, 0, 1), (1, 2, 0, 3), (2, 3, 2, 3)}),
    "plus": ([(1, 0), (2, 0), (2, 1), (3, 1), (3, 2), (2, 2), (2, 3), (1, 3), (1, 2), (0, 2),
              (0, 1), (1, 1)], {(0, 1, 1, 2), (1, 2, 0, 3), (2, 3, 1, 2)}),
    "comb": ([(0, 0), (7, 0), (7, 3), (6, 3), (6, 1), (5, 1), (5, 3), (4, 3), (4, 1), (3, 1),
              (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)],
             {(0, 1, 0, 3), (1, 2, 0, 1), (2, 3, 0, 3), (3, 4, 0, 1), (4, 5, 0, 3), (5, 6, 0, 1),
              (6, 7, 0, 3)}),
    # Horizontal H: bars [0,1] and [2,3] x [0,3], joined by [1,2] x [1,2].
    "H": ([(0, 0), (1, 0), (1, 1), (2, 1), (2, 0), (3, 0), (3, 3), (2, 3), (2, 2), (1, 2),
           (1, 3), (0, 3)], {(0, 1, 0, 3), (1, 2, 1, 2), (2, 3, 0, 3)}),
    # Steps up to the right: columns [i, i+1] x [0, i+1] all differ: one cell each.
    "stairs": ([(0, 0), (3, 0), (3, 3), (2, 3), (2, 2), (1, 2), (1, 1), (0, 1)],
               {(0, 1, 0, 1), (1, 2, 0, 2), (2, 3, 0, 3)}),
    # A wide T upside down: the stem [1,2] x [0,1] under the bar [0,3] x [1,2]; the reflex corners
    # (1,1) and (2,1) extend the stem's walls up through the bar.
    "T": ([(1, 0), (2, 0), (2, 1), (3, 1), (3, 2), (0, 2), (0, 1), (1, 1)],
          {(0, 1, 1, 2), (1, 2, 0, 2), (2, 3, 1, 2)}),
}


@pytest.mark.parametrize("name", sorted(HAND))
def test_hand_cases(name):
    ring, expected = HAND[name]
    ring = ccw(ring)
    cells, rr, X, Y = cells_of_ring(ring)  # unit cells on the rank grid, mapped back by X, Y
    assert mapped(cells_by_columns(cells), X, Y) == expected
    assert mapped(cells_by_cuts(cells, trace(cells)), X, Y) == expected
    assert mapped(cells_by_cuts(cells, rr), X, Y) == expected
    for r in (ring, ring[::-1], ring[2:] + ring[:2]):
        got, right = decompose(r)
        assert set(got) == {tuple(map(float, c)) for c in expected}, (name, got)
        check_structure(r, got, right)


def test_hand_neighbours():
    got, right = decompose(HAND["C"][0])
    i = {c: k for k, c in enumerate(got)}
    assert right[i[(0.0, 1.0, 0.0, 3.0)]] == [i[(1.0, 3.0, 0.0, 1.0)], i[(1.0, 3.0, 2.0, 3.0)]]
    assert right[i[(1.0, 3.0, 0.0, 1.0)]] == [] and right[i[(1.0, 3.0, 2.0, 3.0)]] == []
    got, right = decompose(HAND["Z"][0])
    i = {c: k for k, c in enumerate(got)}
    assert right[i[(0.0, 1.0, 0.0, 1.0)]] == [i[(1.0, 2.0, 0.0, 3.0)]]
    assert right[i[(1.0, 2.0, 0.0, 3.0)]] == [i[(2.0, 3.0, 2.0, 3.0)]]


# ------------------------------------------------------------------------------------ random


def grow(rng):
    """Random growth on a grid of up to 8 x 8 (bigger than the shared polyominoes)."""
    W, H = rng.randint(3, 8), rng.randint(3, 8)
    cells = {(rng.randrange(W), rng.randrange(H))}
    for _ in range(rng.randint(W, W * H)):
        i, j = rng.choice(sorted(cells))
        di, dj = rng.choice([(1, 0), (-1, 0), (0, 1), (0, -1)])
        if 0 <= i + di < W and 0 <= j + dj < H:
            cells.add((i + di, j + dj))
    return cells


def bars(rng):
    """Up to 12 columns, each a random interval overlapping the previous one: x-monotone with many
    cells; transposed (by the caller, half the time) many rows, rarely x-monotone."""
    H = rng.randint(3, 8)
    cells, prev = set(), None
    for i in range(rng.randint(4, 12)):
        while True:
            j0, j1 = sorted(rng.sample(range(H + 1), 2))
            if prev is None or max(j0, prev[0]) < min(j1, prev[1]):
                break
        cells |= {(i, j) for j in range(j0, j1)}
        prev = (j0, j1)
    return cells


def random_cells(rng):
    while True:
        kind = rng.random()
        if kind < 0.35:
            cells = random_polyomino(rng)
        elif kind < 0.5:
            cells = grow(rng)
        elif kind < 0.65:
            cells = bars(rng)
        elif kind < 0.85:
            cells = snake(rng)
        else:
            verts = orthowatch.generate(slabs=rng.randint(1, 7), seed=rng.randrange(10**6))
            cells = cells_of_ring([tuple(map(int, p)) for p in verts])[0]
        if rng.random() < 0.5:
            cells = {(j, i) for i, j in cells}
        if valid_polyomino(cells):
            lo_i = min(i for i, _ in cells)
            lo_j = min(j for _, j in cells)
            return {(i - lo_i, j - lo_j) for i, j in cells}


def test_random_polyominoes():
    rng = random.Random(4242)
    stats = {"polygons": 0, "mapped": 0, "cells": 0, "max_cells": 0, "not_x_monotone": 0}
    while stats["polygons"] < 2500:
        cells = random_cells(rng)
        ring = trace(cells)
        expected = cells_by_columns(cells)
        assert cells_by_cuts(cells, ring) == expected, cells
        W = max(i for i, _ in cells) + 1
        H = max(j for _, j in cells) + 1
        if rng.random() < 0.3:
            fx, fy = list(range(W + 1)), list(range(H + 1))
        else:
            fx, fy = coordinate_map(rng, W), coordinate_map(rng, H)
            stats["mapped"] += 1
        r = ring if rng.random() < 0.5 else clean_ring(ring)
        if rng.random() < 0.5:
            r = r[::-1]
        s = rng.randrange(len(r))
        r = r[s:] + r[:s]
        vertices = [(float(fx[x]), float(fy[y])) for x, y in r]
        got, right = decompose(vertices)
        assert set(got) == mapped(expected, fx, fy), (vertices, got)
        assert len(got) == len(expected)
        check_structure(vertices, got, right)
        try:
            _core.validate(np.array(vertices), True)
        except orthowatch.NotMonotoneError:
            stats["not_x_monotone"] += 1
        stats["polygons"] += 1
        stats["cells"] += len(got)
        stats["max_cells"] = max(stats["max_cells"], len(got))
    print("vertical decomposition:", stats)
    assert stats["mapped"] >= 1000 and stats["not_x_monotone"] >= 300, stats
    assert stats["max_cells"] >= 15, stats


# ------------------------------------------------------------------------------- non-simple

NOT_SIMPLE = [
    [(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (1, 2), (1, 1), (0, 1)],  # pinch at (1, 1)
    [(0, 0), (2, 0), (2, 2), (1, 2), (1, -1), (0, -1)],  # crossing
    [(0, 0), (3, 0), (3, 3), (0, 3), (0, 2), (3, 2), (3, 1), (0, 1)],  # overlapping walls
    [(0, 0), (3, 0), (3, 1), (4, 1), (3, 1), (0, 1)],  # spike
]


@pytest.mark.parametrize("ring", NOT_SIMPLE)
def test_not_simple_raises(ring):
    with pytest.raises(InvalidPolygonError) as info:
        decompose(ring)
    assert info.value.defect in ("self_intersection", "spike")


def test_random_not_simple_raise():
    # One edge of a valid polygon moved by one or two units perpendicular to itself: whenever
    # CGAL says the result is not simple, the decomposition must refuse it; when it is still
    # simple, the decomposition must be a valid one.
    rng = random.Random(99)
    refused = 0
    while refused < 200:
        ring = clean_ring(trace(random_cells(rng)))
        k = rng.randrange(len(ring))
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % len(ring)]
        d = rng.choice([-2, -1, 1, 2])
        moved = list(ring)
        if x0 == x1:
            moved[k], moved[(k + 1) % len(ring)] = (x0 + d, y0), (x1 + d, y1)
        else:
            moved[k], moved[(k + 1) % len(ring)] = (x0, y0 + d), (x1, y1 + d)
        dedup = [p for i, p in enumerate(moved) if p != moved[i - 1]]
        if len(dedup) < 4 or any(a[0] != b[0] and a[1] != b[1]
                                 for a, b in zip(dedup, dedup[1:] + dedup[:1])):  # fmt: skip
            continue
        if _verify.cgal_is_simple(np.array(dedup, dtype=np.float64)):
            got, right = decompose(moved)  # still simple: a valid decomposition
            check_structure(dedup, got, right)
            continue
        with pytest.raises(InvalidPolygonError):
            decompose(moved)
        refused += 1
