"""orthowatch.decompose: recognition of path polygons (the dual graph of the vertical
decomposition is a path) and the NotPathPolygonError that says which rectangle has three or more
neighbours and where it is."""

from __future__ import annotations

import random

import pytest

import orthowatch
from orthowatch import NotPathPolygonError

from tests.oracles.polyominoes import random_polyomino, snake, trace, valid_polyomino

U = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
# Two corridors [0,10]x[0,1] and [0,10]x[2,3] joined at the right by [9,10]x[1,2]: not x-monotone.
SNAKE = [(0, 0), (10, 0), (10, 3), (0, 3), (0, 2), (9, 2), (9, 1), (0, 1)]
# A spine [0,1]x[0,5] with three arms to the right: the spine has three neighbours.
E = [(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (3, 2), (3, 3), (1, 3), (1, 4), (3, 4), (3, 5),
     (0, 5)]


def test_x_monotone_polygons_are_path_polygons_in_slab_order():
    d = orthowatch.decompose(U)
    assert d.cells.tolist() == [[0, 1, 0, 3], [1, 2, 0, 1], [2, 3, 0, 3]]
    assert d.is_path and d.path() == [0, 1, 2]  # starts at the leftmost end


def test_a_snake_is_a_path_polygon_with_a_reflex_rectangle():
    d = orthowatch.decompose(SNAKE)
    cells = [tuple(c) for c in d.cells.tolist()]
    assert sorted(cells) == [(0, 9, 0, 1), (0, 9, 2, 3), (9, 10, 0, 3)]
    order = [cells[c] for c in d.path()]
    assert order == [(0, 9, 0, 1), (9, 10, 0, 3), (0, 9, 2, 3)]
    # The right cell is a reflex rectangle: both its neighbours are on its left.
    right = cells.index((9, 10, 0, 3))
    assert len(d.left_neighbours[right]) == 2 and d.right_neighbours[right] == []


def test_not_a_path_polygon_names_the_rectangle_and_a_vertex():
    d = orthowatch.decompose(E)
    assert not d.is_path
    with pytest.raises(NotPathPolygonError) as info:
        d.path()
    error = info.value
    assert isinstance(error, orthowatch.InvalidPolygonError)
    assert error.defect == "not_path_polygon"
    assert "[0, 1] x [0, 5]" in str(error) and "3 neighbours" in str(error)
    x, y = E[error.vertex]
    assert x in (0, 1) and 0 <= y <= 5  # on the spine's boundary


def _degrees(d):
    return [len(d.left_neighbours[c]) + len(d.right_neighbours[c]) for c in range(len(d.cells))]


def side_comb(rng):
    """A vertical spine (column 0) with 1..5 arms of random lengths to its right; the spine's cell
    has as many neighbours as arms, so three or more arms make it not a path polygon."""
    height = 2 * rng.randint(1, 5) + 1
    cells = {(0, j) for j in range(height)}
    for j in range(0, height, 2):
        cells |= {(i, j) for i in range(1, 1 + rng.randint(1, 4))}
    return cells


def test_random_polygons_path_iff_no_cell_has_three_neighbours():
    rng = random.Random(5)
    counts = {True: 0, False: 0}
    for _ in range(900):
        kind = rng.random()
        cells = (random_polyomino(rng) if kind < 0.35 else snake(rng, 14) if kind < 0.7
                 else side_comb(rng))
        if not valid_polyomino(cells):
            continue
        d = orthowatch.decompose(trace(cells))
        degrees = _degrees(d)
        # The dual graph of a simple polygon's decomposition is a tree: m - 1 edges.
        assert sum(degrees) == 2 * (len(d.cells) - 1)
        assert d.is_path == (max(degrees) <= 2)
        counts[d.is_path] += 1
        if d.is_path:
            order = d.path()
            assert sorted(order) == list(range(len(d.cells)))
            for a, b in zip(order, order[1:]):
                assert b in d.left_neighbours[a] + d.right_neighbours[a]
        else:
            with pytest.raises(NotPathPolygonError):
                d.path()
    assert counts[True] >= 100 and counts[False] >= 50, counts


def test_invalid_polygons_are_rejected():
    with pytest.raises(orthowatch.InvalidPolygonError) as info:
        orthowatch.decompose([(0, 0), (2, 0), (2, 2), (1, 2), (1, -1), (0, -1)])
    assert info.value.defect == "self_intersection"
