"""Occupancy grids drawn in cells, and exact checks of the polygons made from them.

A grid is an int8 array in the nav_msgs/OccupancyGrid convention: ``FREE`` 0, ``OCCUPIED`` 100,
``UNKNOWN`` -1; ``grid[i, j]`` is the cell in row i (y) and column j (x), row 0 at the origin.
The builders (``room``, ``building``, ``add_pillars``, ``add_noise``) return new arrays and are
seeded, so a test draws the same map every time.

The checks never call orthowatch: ``free_cells`` reads a grid as the docs say, ``separated`` drops
corner contacts by the documented rule, ``components`` labels pieces by flood fill,
``enclosed`` finds the obstacles a piece encloses, and ``rasterise`` turns a polygon back into
cells by an even-odd count at the cell centres, in grid indices (each vertex is looked up among
the cell boundaries ``origin + k * resolution``, which it must equal exactly).
"""

from __future__ import annotations

from collections import deque
from typing import List, Optional, Sequence, Tuple

import numpy as np

FREE, OCCUPIED, UNKNOWN = 0, 100, -1


def room(height: int, width: int, wall: int = 1) -> np.ndarray:
    """A free room of (height - 2 wall) x (width - 2 wall) cells inside walls ``wall`` thick."""
    grid = np.full((height, width), OCCUPIED, dtype=np.int8)
    grid[wall:height - wall, wall:width - wall] = FREE
    return grid


def building(rooms_y: int, rooms_x: int, room_cells: int = 12, *, wall: int = 2, door: int = 3,
             margin: int = 2, seed: int = 0) -> np.ndarray:
    """Rooms of room_cells x room_cells on a grid, walls ``wall`` thick, a door ``door`` wide at
    a random place in every wall between two neighbouring rooms (so every room is reachable),
    and ``margin`` unknown cells all round. A wall crossing whose four arms all have doors is a
    free-standing obstacle: a hole."""
    rng = np.random.default_rng(seed)
    step = room_cells + wall
    height, width = rooms_y * step + wall, rooms_x * step + wall
    grid = np.full((height + 2 * margin, width + 2 * margin), UNKNOWN, dtype=np.int8)
    inner = np.full((height, width), OCCUPIED, dtype=np.int8)
    for ry in range(rooms_y):
        for rx in range(rooms_x):
            y0, x0 = wall + ry * step, wall + rx * step
            inner[y0:y0 + room_cells, x0:x0 + room_cells] = FREE
            if rx + 1 < rooms_x:  # a door east, through the wall at x0 + room_cells
                d = int(rng.integers(0, room_cells - door + 1))
                inner[y0 + d:y0 + d + door, x0 + room_cells:x0 + step] = FREE
            if ry + 1 < rooms_y:  # a door north
                d = int(rng.integers(0, room_cells - door + 1))
                inner[y0 + room_cells:y0 + step, x0 + d:x0 + d + door] = FREE
    grid[margin:margin + height, margin:margin + width] = inner
    return grid


def add_pillars(grid: np.ndarray, count: int, size: int = 2, *, seed: int = 0) -> np.ndarray:
    """``count`` square pillars of size x size cells, each placed where it and a ring of one cell
    round it are free (so it is a hole of its room, touching nothing)."""
    rng = np.random.default_rng(seed)
    out = grid.copy()
    placed = 0
    for _ in range(50 * count):
        if placed == count:
            break
        i = int(rng.integers(1, grid.shape[0] - size - 1))
        j = int(rng.integers(1, grid.shape[1] - size - 1))
        if np.all(out[i - 1:i + size + 1, j - 1:j + size + 1] == FREE):
            out[i:i + size, j:j + size] = OCCUPIED
            placed += 1
    return out


def add_noise(grid: np.ndarray, specks: int, *, seed: int = 0) -> np.ndarray:
    """Laser noise: ``specks`` random cells flipped between free and occupied (free ones get a
    low occupancy, 0 to 20, occupied ones a high one, 65 to 100), unknown cells left alone. It
    makes one-cell holes, free specks in walls and corner contacts."""
    rng = np.random.default_rng(seed)
    out = grid.copy()
    cells = rng.integers(0, [grid.shape[0], grid.shape[1]], size=(specks, 2))
    for i, j in cells:
        if out[i, j] == UNKNOWN:
            continue
        if out[i, j] <= 25:
            out[i, j] = int(rng.integers(65, 101))
        else:
            out[i, j] = int(rng.integers(0, 21))
    return out


def checkerboard(height: int, width: int) -> np.ndarray:
    """Free where i + j is even: every free cell meets its free neighbours only at corners."""
    i, j = np.indices((height, width))
    return np.where((i + j) % 2 == 0, FREE, OCCUPIED).astype(np.int8)


# --- independent checks ------------------------------------------------------------------------

def free_cells(grid: np.ndarray, free_threshold: float = 25) -> np.ndarray:
    """The documented reading: True where 0 <= value <= free_threshold (booleans as they are)."""
    if grid.dtype == bool:
        return grid.copy()
    return (grid >= 0) & (grid <= free_threshold)


def separated(free: np.ndarray) -> Tuple[np.ndarray, int]:
    """The free cells after the documented contact rule, and how many went: columns are settled
    left to right, and where a cell of column k and one of column k + 1 meet only at a corner,
    the one of column k + 1 goes."""
    f = free.copy()
    removed = 0
    for k in range(f.shape[1] - 1):
        left, right = f[:, k], f[:, k + 1]
        below, above = left[:-1], left[1:]  # cells b - 1 and b of column k
        right_below, right_above = right[:-1], right[1:]
        rising = below & ~above & right_above & ~right_below  # (k, b-1) and (k+1, b)
        falling = above & ~below & right_below & ~right_above  # (k, b) and (k+1, b-1)
        gone = np.zeros(f.shape[0], dtype=bool)
        gone[1:] |= rising
        gone[:-1] |= falling
        removed += int(np.count_nonzero(gone))
        right[gone] = False
    return f, removed


def has_corner_contact(free: np.ndarray) -> bool:
    a, b, c, d = free[:-1, :-1], free[:-1, 1:], free[1:, :-1], free[1:, 1:]
    return bool(np.any((a & d & ~b & ~c) | (b & c & ~a & ~d)))


def components(mask: np.ndarray) -> Tuple[np.ndarray, List[int]]:
    """Labels 0, 1, ... of the 4-connected pieces of mask (-1 elsewhere), numbered by their
    lowest column, then row, and each piece's size."""
    labels = np.full(mask.shape, -1, dtype=np.int64)
    sizes: List[int] = []
    height, width = mask.shape
    for j in range(width):
        for i in range(height):
            if not mask[i, j] or labels[i, j] >= 0:
                continue
            label = len(sizes)
            labels[i, j] = label
            todo, size = deque([(i, j)]), 0
            while todo:
                y, x = todo.popleft()
                size += 1
                for v, u in ((y + 1, x), (y - 1, x), (y, x + 1), (y, x - 1)):
                    if 0 <= v < height and 0 <= u < width and mask[v, u] and labels[v, u] < 0:
                        labels[v, u] = label
                        todo.append((v, u))
            sizes.append(size)
    return labels, sizes


def enclosed(piece: np.ndarray) -> List[np.ndarray]:
    """The obstacles a piece encloses: the 4-connected pieces of the cells outside it that do not
    reach the grid's border, each as a mask (everything inside a hole, islands included)."""
    padded = np.pad(~piece, 1, constant_values=True)
    labels, sizes = components(padded)
    outside = labels[0, 0]
    return [labels[1:-1, 1:-1] == k for k in range(len(sizes)) if k != outside]


def boundaries(origin: float, resolution: float, cells: int) -> np.ndarray:
    """origin + k * resolution for k = 0..cells, each computed once, as the docs promise."""
    return origin + np.arange(cells + 1, dtype=np.float64) * resolution


def _indices(values: np.ndarray, bounds: np.ndarray) -> np.ndarray:
    k = np.searchsorted(bounds, values)
    assert np.all(k < len(bounds)), "a vertex lies beyond the grid"
    assert np.array_equal(bounds[k], values), "a vertex is not exactly a cell boundary"
    return k


def rasterise(rings: Sequence[np.ndarray], shape: Tuple[int, int], resolution: float,
              origin: Tuple[float, float]) -> np.ndarray:
    """The cells whose centres the polygon (outer ring and holes) holds, by even-odd: a ray from
    the centre of cell (i, j) to +x crosses the vertical edge at column boundary k from row
    boundary a to b iff k > j and a <= i < b. Centres and edges lie on different lines, so the
    count is exact."""
    xs = boundaries(origin[0], resolution, shape[1])
    ys = boundaries(origin[1], resolution, shape[0])
    marks = np.zeros((shape[0], shape[1] + 1), dtype=np.int64)
    for ring in rings:
        k = _indices(ring[:, 0], xs)
        r = _indices(ring[:, 1], ys)
        k_next, r_next = np.roll(k, -1), np.roll(r, -1)
        assert np.all((k == k_next) ^ (r == r_next)), "an edge is not axis-parallel, or zero"
        for column, a, b in zip(k[k == k_next], r[k == k_next], r_next[k == k_next]):
            marks[min(a, b):max(a, b), column] += 1
    # crossings right of cell j: marks in columns j + 1 ... width
    right = np.cumsum(marks[:, ::-1], axis=1)[:, ::-1][:, 1:]
    return right % 2 == 1


def expected_piece(free: np.ndarray, *, start_cell: Optional[Tuple[int, int]] = None,
                   min_cells: int = 0, fill_below: int = 0) -> Tuple[np.ndarray, int, int]:
    """What from_occupancy_grid must keep, worked out independently: the free cells separated,
    the piece holding start_cell (row, column) or the largest one with at least min_cells
    (ties: the lowest column, then row), plus every obstacle it encloses of fewer than
    fill_below cells. Returns (cells, number of pieces, cells dropped at corner contacts)."""
    cells, dropped = separated(free)
    labels, sizes = components(cells)
    if start_cell is not None:
        label = int(labels[start_cell])
        assert label >= 0 and sizes[label] >= min_cells
    else:
        label = max(range(len(sizes)), key=lambda k: (sizes[k], -k))
        assert sizes[label] >= min_cells
    kept = labels == label
    for obstacle in enclosed(kept):
        if np.count_nonzero(obstacle) < fill_below:
            kept |= obstacle
    return kept, len(sizes), dropped
