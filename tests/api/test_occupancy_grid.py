"""orthowatch.from_occupancy_grid: occupancy grids to exact orthogonal polygons with holes.

Every polygon is checked exactly against the grid, independently of the C++ code
(tests/support/grids.py): it passes orthowatch's validation, every vertex is a cell boundary
origin + k * resolution, and its even-odd rasterisation onto the grid is the kept free piece
cell for cell (the documented contact rule applied, the filled obstacles added).
"""

from __future__ import annotations

import dataclasses
import math
import subprocess
import sys
from typing import Optional, Tuple

import numpy as np
import pytest

import orthowatch
from orthowatch import _core
from tests.support.grids import (
    FREE,
    OCCUPIED,
    UNKNOWN,
    add_noise,
    add_pillars,
    building,
    checkerboard,
    expected_piece,
    free_cells,
    has_corner_contact,
    rasterise,
    room,
    separated,
)

FRAMES = [(1.0, (0.0, 0.0)), (0.05, (-12.35, 3.7)), (0.1, (1000.0, -1999.7))]


def centre(cell: Tuple[int, int], resolution: float, origin: Tuple[float, float]):
    """World coordinates of the centre of cell (row, column)."""
    row, column = cell
    return origin[0] + (column + 0.5) * resolution, origin[1] + (row + 0.5) * resolution


def check_exact(result: orthowatch.GridPolygon, grid: np.ndarray, resolution: float,
                origin: Tuple[float, float], *, free_threshold: float = 25,
                start_cell: Optional[Tuple[int, int]] = None, min_cells: int = 0,
                fill_below: int = 0) -> np.ndarray:
    """The polygon is valid and is exactly the piece the docs say, cell for cell."""
    _core.validate(result.vertices, False, list(result.holes))
    free = free_cells(grid, free_threshold)
    kept, pieces, dropped = expected_piece(free, start_cell=start_cell, min_cells=min_cells,
                                           fill_below=fill_below)
    cells = rasterise([result.vertices, *result.holes], grid.shape, resolution, origin)
    assert np.array_equal(cells, kept)
    assert result.cells == np.count_nonzero(kept)
    assert (result.pieces, result.dropped_cells) == (pieces, dropped)
    assert (result.resolution, result.origin) == (resolution, origin)
    assert _signed_area(result.vertices) > 0 and all(_signed_area(h) < 0 for h in result.holes)
    return cells


def _signed_area(ring: np.ndarray) -> float:
    x, y = ring[:, 0], ring[:, 1]
    return float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) / 2)


# --- hand cases ----------------------------------------------------------------------------------

def test_room_with_a_pillar_is_exactly_its_cells():
    grid = room(5, 6)
    grid[2, 2] = OCCUPIED
    result = orthowatch.from_occupancy_grid(grid, 0.5, origin=(-1.0, 2.0))
    assert result.vertices.tolist() == [[-0.5, 2.5], [1.5, 2.5], [1.5, 4.0], [-0.5, 4.0]]
    assert [h.tolist() for h in result.holes] == [[[0.0, 3.0], [0.0, 3.5], [0.5, 3.5],
                                                   [0.5, 3.0]]]
    assert (result.cells, result.pieces, result.dropped_cells) == (11, 1, 0)
    assert (result.angle, result.pivot, result.vertices_before_simplify) == (0.0, (0.0, 0.0), None)
    check_exact(result, grid, 0.5, (-1.0, 2.0))


def test_row_zero_is_at_the_origin():
    grid = np.full((3, 2), OCCUPIED, dtype=np.int8)
    grid[0, 1] = FREE  # row 0, column 1: x in [1, 2], y in [10, 11]
    result = orthowatch.from_occupancy_grid(grid, 1.0, origin=(0.0, 10.0))
    assert result.vertices.tolist() == [[1.0, 10.0], [2.0, 10.0], [2.0, 11.0], [1.0, 11.0]]


def test_corner_contact_drops_the_right_cell():
    grid = np.full((4, 4), OCCUPIED, dtype=np.int8)
    grid[1, 1] = grid[2, 2] = FREE  # meet at one corner point
    result = orthowatch.from_occupancy_grid(grid, 1.0)
    assert result.dropped_cells == 1 and result.pieces == 1
    assert result.vertices.tolist() == [[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]]
    with pytest.raises(orthowatch.InvalidStartError, match=r"\(2\.5, 2\.5\).*corner"):
        orthowatch.from_occupancy_grid(grid, 1.0, start=(2.5, 2.5))
    # the shared corner point belongs to the kept cell
    assert orthowatch.from_occupancy_grid(grid, 1.0, start=(2.0, 2.0)).cells == 1


def test_a_piece_touching_itself_round_an_obstacle_is_opened():
    grid = room(5, 5)
    grid[2, 2] = OCCUPIED
    grid[3, 3] = OCCUPIED  # (row 3, column 2) and (row 2, column 3) now meet at a corner
    result = orthowatch.from_occupancy_grid(grid, 1.0)
    assert result.dropped_cells == 1 and result.holes == []
    check_exact(result, grid, 1.0, (0.0, 0.0))


def test_checkerboard_keeps_single_cells():
    grid = room(12, 12)
    grid[1:11, 1:11] = checkerboard(10, 10)
    result = orthowatch.from_occupancy_grid(grid, 0.05, origin=(-12.35, 3.7))
    assert result.cells == 1 and result.pieces > 20
    assert not has_corner_contact(separated(free_cells(grid))[0])
    check_exact(result, grid, 0.05, (-12.35, 3.7))


def test_nested_obstacle_and_island():
    # A frame round a hole that holds an island with its own one-cell hole.
    grid = np.full((9, 9), UNKNOWN, dtype=np.int8)
    grid[1:8, 1:8] = FREE
    grid[2:7, 2:7] = OCCUPIED
    grid[3:6, 3:6] = FREE
    grid[4, 4] = OCCUPIED
    result = orthowatch.from_occupancy_grid(grid, 1.0)
    assert (result.cells, len(result.holes), result.pieces) == (24, 1, 2)
    check_exact(result, grid, 1.0, (0.0, 0.0))
    island = orthowatch.from_occupancy_grid(grid, 1.0, start=(4.0, 3.5))
    assert (island.cells, len(island.holes)) == (8, 1)
    check_exact(island, grid, 1.0, (0.0, 0.0), start_cell=(3, 3))
    # Filling the big obstacle fills everything inside it, the island and its hole too.
    filled = orthowatch.from_occupancy_grid(grid, 1.0, min_obstacle_area=25.5)
    assert (filled.cells, filled.holes) == (49, [])
    assert filled.vertices.tolist() == [[1.0, 1.0], [8.0, 1.0], [8.0, 8.0], [1.0, 8.0]]
    check_exact(filled, grid, 1.0, (0.0, 0.0), fill_below=26)


# --- generated maps ------------------------------------------------------------------------------

def _maps():
    yield "room with pillars", add_pillars(room(20, 30), 5, seed=1)
    yield "building", add_pillars(building(3, 4, seed=1), 8, seed=2)
    yield "noisy building", add_noise(add_pillars(building(4, 4, seed=2), 6, seed=3), 400, seed=4)
    yield "many small rooms", building(6, 7, room_cells=5, wall=1, door=2, seed=5)
    yield "noise only", add_noise(room(40, 40), 600, seed=6)


MAPS = list(_maps())


@pytest.mark.parametrize("name,grid", MAPS, ids=[m[0] for m in MAPS])
@pytest.mark.parametrize("resolution,origin", FRAMES)
def test_generated_map_is_exactly_its_largest_piece(name, grid, resolution, origin):
    result = orthowatch.from_occupancy_grid(grid, resolution, origin)
    check_exact(result, grid, resolution, origin)
    assert len(result.vertices) >= 4


def test_the_generated_maps_are_not_trivial():
    results = [orthowatch.from_occupancy_grid(grid, 1.0) for _, grid in MAPS]
    assert sum(len(r.holes) for r in results) > 20
    assert sum(r.dropped_cells for r in results) > 10
    assert sum(r.pieces > 1 for r in results) >= 2


@pytest.mark.parametrize("resolution,origin", FRAMES)
def test_start_chooses_the_piece(resolution, origin):
    grid = building(1, 2, seed=0)
    grid[:, 16] = OCCUPIED  # close the door: two rooms
    grid[8:10, 8:10] = OCCUPIED  # a pillar makes the left room the smaller one
    left, right = (5, 8), (8, 20)
    kept = orthowatch.from_occupancy_grid(grid, resolution, origin,
                                          start=centre(left, resolution, origin))
    check_exact(kept, grid, resolution, origin, start_cell=left)
    largest = orthowatch.from_occupancy_grid(grid, resolution, origin)
    check_exact(largest, grid, resolution, origin)
    assert kept.cells < largest.cells and len(kept.holes) == 1
    assert largest.cells == orthowatch.from_occupancy_grid(
        grid, resolution, origin, start=centre(right, resolution, origin)).cells
    with pytest.raises(orthowatch.InvalidStartError, match="no free piece"):
        orthowatch.from_occupancy_grid(grid, resolution, origin,
                                       start=centre((8, 8), resolution, origin))  # the pillar
    with pytest.raises(orthowatch.InvalidStartError, match="no free piece"):
        orthowatch.from_occupancy_grid(grid, resolution, origin,
                                       start=centre((1, 1), resolution, origin))  # unknown


def test_min_free_area_drops_specks():
    grid = room(10, 10, wall=2)  # 6 x 6 free cells of 0.25 square metres
    grid[0, 0] = FREE  # a speck outside the wall
    speck = orthowatch.from_occupancy_grid(grid, 0.5, start=(0.25, 0.25))
    assert speck.cells == 1 and speck.pieces == 2
    check_exact(speck, grid, 0.5, (0.0, 0.0), start_cell=(0, 0))
    with pytest.raises(orthowatch.InvalidStartError, match="smaller than min_free_area"):
        orthowatch.from_occupancy_grid(grid, 0.5, start=(0.25, 0.25), min_free_area=0.3)
    kept = orthowatch.from_occupancy_grid(grid, 0.5, min_free_area=0.3)
    assert kept.cells == 36 and kept.pieces == 2
    check_exact(kept, grid, 0.5, (0.0, 0.0), min_cells=2)
    with pytest.raises(orthowatch.InvalidArgumentError, match="min_free_area"):
        orthowatch.from_occupancy_grid(grid, 0.5, min_free_area=9.1)
    # "smaller than" is exact: 36 cells of 0.25 square metres are not smaller than 9.
    assert orthowatch.from_occupancy_grid(grid, 0.5, min_free_area=9.0).cells == 36


def test_min_obstacle_area_fills_small_obstacles_only():
    grid = add_noise(add_pillars(room(30, 30), 4, size=2, seed=7), 150, seed=8)
    result = orthowatch.from_occupancy_grid(grid, 0.1, (2.0, 3.0))
    filled = orthowatch.from_occupancy_grid(grid, 0.1, (2.0, 3.0), min_obstacle_area=0.015)
    cells = check_exact(filled, grid, 0.1, (2.0, 3.0), fill_below=2)
    assert len(filled.holes) < len(result.holes) and filled.cells > result.cells
    free = separated(free_cells(grid))[0]
    assert np.count_nonzero(cells & ~free) > 0  # larger than the free space, as documented
    assert all(abs(_signed_area(h)) >= 0.015 for h in filled.holes)


def test_obstacle_area_is_compared_exactly():
    grid = room(6, 6)
    grid[2:4, 2:4] = OCCUPIED  # four cells of 0.25: exactly 1.0 square metre
    assert len(orthowatch.from_occupancy_grid(grid, 0.5, min_obstacle_area=1.0).holes) == 1
    assert orthowatch.from_occupancy_grid(grid, 0.5,
                                          min_obstacle_area=math.nextafter(1.0, 2.0)).holes == []


def test_route_on_a_generated_map_is_verified():
    grid = add_pillars(building(2, 3, room_cells=6, wall=1, door=2, seed=11), 2, size=1, seed=12)
    origin = (-3.0, 1.5)
    plan = orthowatch.from_occupancy_grid(grid, 0.5, origin)
    check_exact(plan, grid, 0.5, origin)
    assert plan.holes
    start = centre((4, 4), 0.5, origin)
    route = orthowatch.solve(plan, start=start)
    assert route.points[0].tolist() == list(start)
    assert orthowatch.verify(plan, route).covers
    assert orthowatch.verify(plan.as_dict(), route, visibility="rect").covers


# --- input forms ---------------------------------------------------------------------------------

def test_every_grid_form_gives_the_same_polygon():
    grid = add_noise(building(2, 2, seed=3), 80, seed=9)
    want = orthowatch.from_occupancy_grid(grid, 0.25, (1.0, 2.0))
    free = free_cells(grid)
    forms = [grid.astype(np.int16), grid.astype(np.int64), grid.astype(np.float32),
             grid.astype(np.float64), free, np.asfortranarray(grid),
             np.where(grid < 0, OCCUPIED, grid).astype(np.uint8), grid.tolist()]
    for form in forms:
        got = orthowatch.from_occupancy_grid(form, 0.25, (1.0, 2.0))
        assert np.array_equal(got.vertices, want.vertices)
        assert len(got.holes) == len(want.holes)
        assert all(np.array_equal(a, b) for a, b in zip(got.holes, want.holes))
    strided = np.repeat(grid, 2, axis=1)[:, ::2]  # a view that is not C-contiguous
    assert np.array_equal(orthowatch.from_occupancy_grid(strided, 0.25, (1.0, 2.0)).vertices,
                          want.vertices)


def test_free_threshold_and_unknown():
    grid = np.full((3, 5), OCCUPIED, dtype=np.int8)
    grid[1, 1], grid[1, 2], grid[1, 3] = 25, 26, -1
    assert orthowatch.from_occupancy_grid(grid, 1.0).cells == 1
    assert orthowatch.from_occupancy_grid(grid, 1.0, free_threshold=26).cells == 2
    assert orthowatch.from_occupancy_grid(grid, 1.0, free_threshold=25.9).cells == 1
    assert orthowatch.from_occupancy_grid(grid, 1.0, free_threshold=100).cells == 15 - 1
    floats = grid.astype(np.float64)
    floats[1, 2] = 25.5
    assert orthowatch.from_occupancy_grid(floats, 1.0, free_threshold=25.5).cells == 2
    assert orthowatch.from_occupancy_grid(floats, 1.0).cells == 1


def test_the_result_is_a_polygon_everywhere():
    grid = add_pillars(room(10, 12), 2, seed=4)
    plan = orthowatch.from_occupancy_grid(grid, 0.5, (-2.0, -1.0))
    rings = orthowatch.as_rings(plan.as_dict())
    assert len(rings) == 1 + len(plan.holes)
    assert all(np.array_equal(r, p) for r, p in zip(rings, [plan.vertices, *plan.holes]))
    closed = orthowatch.as_rings(plan)  # through __geo_interface__: closed rings
    assert all(np.array_equal(c[:-1], r) and np.array_equal(c[-1], c[0])
               for c, r in zip(closed, rings)) and len(closed) == len(rings)
    geo = plan.__geo_interface__
    assert geo["type"] == "Polygon" and len(geo["coordinates"]) == len(rings)
    for ring, coords in zip(rings, geo["coordinates"]):
        assert coords[0] == coords[-1] and [list(p) for p in coords[:-1]] == ring.tolist()
    assert not plan.vertices.flags.writeable and not any(h.flags.writeable for h in plan.holes)
    with pytest.raises(dataclasses.FrozenInstanceError):
        plan.cells = 0  # type: ignore[misc]
    assert "GridPolygon(" in repr(plan)


def test_map_frame_rotation():
    plan = orthowatch.from_occupancy_grid(room(4, 4), 1.0)
    pts = np.array([[1.0, 2.0], [3.5, -1.0]])
    same = plan.to_map_frame(pts)
    assert same.dtype == np.float64 and np.array_equal(same, pts)
    assert np.array_equal(plan.from_map_frame(pts), pts)
    turned = dataclasses.replace(plan, angle=90.0, pivot=(1.0, 1.0))
    assert turned.to_map_frame(pts).tolist() == [[0.0, 1.0], [3.0, 3.5]]
    assert turned.from_map_frame(turned.to_map_frame(pts)).tolist() == pts.tolist()
    assert turned.to_map_frame((1.0, 2.0)).tolist() == [0.0, 1.0]
    tilted = dataclasses.replace(plan, angle=30.0, pivot=(0.5, -0.5))
    back = tilted.from_map_frame(tilted.to_map_frame(pts))
    assert np.allclose(back, pts, rtol=0, atol=1e-12)
    assert np.allclose(tilted.to_map_frame([0.5 + 2.0, -0.5]), [0.5 + math.sqrt(3), 0.5],
                       rtol=0, atol=1e-12)
    with pytest.raises(orthowatch.InvalidArgumentError, match="shape"):
        plan.to_map_frame([[1.0, 2.0, 3.0]])


# --- hostile input -------------------------------------------------------------------------------

GOOD = room(4, 4)

BAD_GRIDS = [
    (np.zeros(5, dtype=np.int8), "2-D"),
    (np.zeros((2, 2, 2), dtype=np.int8), "2-D"),
    (np.zeros((0, 4), dtype=np.int8), "empty"),
    (np.array([["a", "b"]]), "dtype"),
    (np.zeros((2, 2), dtype=complex), "dtype"),
    (np.array([[0.0, float("nan")]]), r"NaN at row 0, column 1"),
    (np.array([[0, 101]]), r"value 101 at row 0, column 1"),
    (np.array([[0, -2]]), r"value -2 at row 0, column 1"),
    (np.array([[0.0, -0.5]]), r"value -0.5 at row 0, column 1"),
    (np.array([[0.0, float("inf")]]), "not an occupancy"),
    (np.full((3, 3), OCCUPIED, dtype=np.int8), "the map has no free cell"),
    (np.full((3, 3), UNKNOWN, dtype=np.int8), "the map has no free cell"),
    (np.zeros((3, 3), dtype=bool), "the map has no free cell"),
    ([[0, 0], [0]], "cannot read the grid"),
]


@pytest.mark.parametrize("grid,message", BAD_GRIDS)
def test_bad_grid_is_a_typed_error(grid, message):
    with pytest.raises(orthowatch.InvalidArgumentError, match=message):
        orthowatch.from_occupancy_grid(grid, 1.0)


BAD_ARGUMENTS = [
    ({"resolution": 0.0}, "resolution .* must be positive"),
    ({"resolution": -0.05}, "must be positive"),
    ({"resolution": float("nan")}, "resolution .* must be finite"),
    ({"resolution": float("inf")}, "must be finite"),
    ({"resolution": "0.05"}, "must be a number"),
    ({"resolution": True}, "must be a number"),
    ({"resolution": 10**400}, "must be finite"),
    ({"origin": (0.0, float("nan"))}, "origin y must be finite"),
    ({"origin": (0.0,)}, r"origin must be a point \(x, y\)"),
    ({"origin": "xy"}, "origin must be a point"),
    ({"origin": (1e20, 0.0)}, "not strictly increasing"),
    ({"resolution": 1e308, "origin": (1e308, 0.0)}, "not finite"),
    ({"free_threshold": 101}, "free_threshold must be between 0 and 100"),
    ({"free_threshold": -1}, "free_threshold"),
    ({"free_threshold": float("nan")}, "free_threshold must be finite"),
    ({"min_free_area": -1.0}, "min_free_area must not be negative"),
    ({"min_obstacle_area": float("inf")}, "min_obstacle_area must be finite"),
]


@pytest.mark.parametrize("options,message", BAD_ARGUMENTS)
def test_bad_argument_is_a_typed_error(options, message):
    arguments = {"resolution": 1.0, **options}
    with pytest.raises(orthowatch.InvalidArgumentError, match=message):
        orthowatch.from_occupancy_grid(GOOD, **arguments)


@pytest.mark.parametrize("start", [(1.0,), (float("nan"), 1.0), "ab", (10.0, 10.0)])
def test_bad_start_is_an_invalid_start_error(start):
    with pytest.raises(orthowatch.InvalidStartError, match="start"):
        orthowatch.from_occupancy_grid(GOOD, 1.0, start=start)


def test_errors_are_rooted_at_orthowatch_error():
    for grid, _ in BAD_GRIDS:
        with pytest.raises(orthowatch.OrthowatchError):
            orthowatch.from_occupancy_grid(grid, 1.0)


def test_core_refuses_a_mask_that_is_not_2d():
    with pytest.raises(orthowatch.InvalidArgumentError, match="2-D"):
        _core.occupancy_grid_pieces(np.ones(4, dtype=np.uint8), 1.0, 0.0, 0.0)


# --- the benchmark -------------------------------------------------------------------------------

def test_bench_grid_prints_a_row_per_size():
    out = subprocess.run(
        [sys.executable, "-m", "orthowatch.bench", "--grid", "--sizes", "200", "400",
         "--repeat", "1"],
        check=True, capture_output=True, text=True,
    ).stdout.splitlines()
    rows = [line.split() for line in out[2:]]
    assert [int(r[0]) for r in rows] == [200, 400]
    for row in rows:
        assert len(row) == 9
        ms, core_ms, sum_ms, ratio, vertices = (float(v) for v in row[1:6])
        # (ms and core ms come from separate runs: on a loaded machine either may be larger)
        assert ms > 0 and core_ms > 0 and sum_ms > 0 and ratio > 0 and vertices >= 4
        assert all(int(v) >= 0 for v in row[6:])
