"""Occupancy grids, a robot's map, to exact orthogonal polygons with holes.

A grid is what nav_msgs/OccupancyGrid holds (-1 unknown, 0 to 100 the occupancy probability in
percent) or a boolean mask (True = free). Row i of the array is the row of cells at
``origin_y + i * resolution``, column j at ``origin_x + j * resolution``: row 0 at the origin,
as in nav_msgs/OccupancyGrid (an image, whose first row is the top, is flipped first).

Every vertex of the polygon is a cell boundary ``origin + k * resolution``, computed once in
the C++ core (maps/occupancy_grid.hpp); no other arithmetic touches a coordinate, so the polygon
is exactly the union of the cells it holds. Cells that meet another only at a corner are dropped
first (region/cell_region.hpp says why), so the polygon never holds more than the free space,
unless ``min_obstacle_area`` fills small obstacles on purpose.
"""

from __future__ import annotations

import collections.abc
import math
from dataclasses import dataclass
from fractions import Fraction
from numbers import Real
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from . import _core
from ._errors import InvalidArgumentError, InvalidStartError

Point = Tuple[float, float]

# nav_msgs/OccupancyGrid's values: -1 unknown, 0 to 100 the occupancy probability in percent.
_UNKNOWN = -1
_CERTAINLY_OCCUPIED = 100


@dataclass(frozen=True, eq=False)
class GridPolygon:
    """The free space of an occupancy grid as an exact orthogonal polygon with holes.

    Pass it to :func:`solve`, :func:`verify` or :func:`as_rings` as it is (through
    ``__geo_interface__``), or as ``as_dict()``.

    Attributes
    ----------
    vertices : numpy.ndarray
        The outer ring, a read-only (n, 2) float64 array, counter-clockwise, no repeated or
        collinear vertices; every coordinate is a cell boundary ``origin + k * resolution``.
    holes : list of numpy.ndarray
        The holes (obstacles inside the free piece), read-only (m, 2) float64 arrays, clockwise.
    resolution : float
        Metres per cell.
    origin : (float, float)
        The corner of cell (0, 0) in world coordinates.
    cells : int
        The grid cells the polygon holds (the filled obstacles included).
    pieces : int
        How many free pieces the grid had (connected through cell sides, after corner contacts
        were separated), the kept one and the dropped specks included.
    dropped_cells : int
        Free cells removed because they met another free cell only at a corner.
    angle : float
        Degrees the map was rotated by to align its walls with the axes (0.0 here; the polygon
        is in the map's own frame). :meth:`to_map_frame` undoes the rotation.
    pivot : (float, float)
        The centre of that rotation.
    vertices_before_simplify : int or None
        The vertex count before a simplification, None when none ran.

    Examples
    --------
    >>> import numpy as np, orthowatch
    >>> grid = np.zeros((4, 4), dtype=np.int8)
    >>> grid[2, 1] = 100                      # an occupied cell
    >>> room = orthowatch.from_occupancy_grid(grid, resolution=0.5)
    >>> room.vertices.tolist(), [h.tolist() for h in room.holes], room.cells
    ([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], [[[0.5, 1.0], [0.5, 1.5], [1.0, 1.5], [1.0, 1.0]]], 15)
    >>> room.__geo_interface__["coordinates"][1]
    [(0.5, 1.0), (0.5, 1.5), (1.0, 1.5), (1.0, 1.0), (0.5, 1.0)]
    >>> len(orthowatch.as_rings(room)), len(orthowatch.as_rings(room.as_dict()))
    (2, 2)
    """

    vertices: np.ndarray
    holes: List[np.ndarray]
    resolution: float
    origin: Point
    cells: int
    pieces: int
    dropped_cells: int
    angle: float = 0.0
    pivot: Point = (0.0, 0.0)
    vertices_before_simplify: Optional[int] = None

    @property
    def __geo_interface__(self) -> Dict[str, Any]:
        """A GeoJSON Polygon: the outer ring, then the holes, each closed (first point last)."""
        return {"type": "Polygon",
                "coordinates": [_closed_ring(r) for r in [self.vertices, *self.holes]]}

    def as_dict(self) -> Dict[str, Any]:
        """``{"vertices": outer, "holes": [ring, ...]}``, the mapping :func:`solve` takes."""
        return {"vertices": self.vertices, "holes": list(self.holes)}

    def to_map_frame(self, points: Any) -> np.ndarray:
        """Points of the polygon's frame (a route's, say) in the map's frame: rotated by
        ``+angle`` degrees about ``pivot``. A float64 array of the same shape, (2,) or (k, 2);
        unchanged values when ``angle`` is 0.

        Examples
        --------
        >>> import dataclasses, numpy as np, orthowatch
        >>> room = orthowatch.from_occupancy_grid(np.ones((2, 2), dtype=bool), resolution=1.0)
        >>> room.to_map_frame([(1, 0)]).tolist()
        [[1.0, 0.0]]
        >>> dataclasses.replace(room, angle=90.0).to_map_frame([(1, 0)]).tolist()
        [[0.0, 1.0]]
        """
        return _rotated(points, self.angle, self.pivot)

    def from_map_frame(self, points: Any) -> np.ndarray:
        """Points of the map's frame (a start, say) in the polygon's frame: rotated by
        ``-angle`` degrees about ``pivot``; the inverse of :meth:`to_map_frame`."""
        return _rotated(points, -self.angle, self.pivot)

    def __repr__(self) -> str:
        return (f"GridPolygon(vertices={len(self.vertices)}, holes={len(self.holes)}, "
                f"cells={self.cells}, resolution={self.resolution!r}, origin={self.origin!r}, "
                f"pieces={self.pieces}, dropped_cells={self.dropped_cells}, "
                f"angle={self.angle!r})")


def _closed_ring(ring: np.ndarray) -> List[Tuple[float, float]]:
    coords = [(float(x), float(y)) for x, y in ring]
    return coords + coords[:1]


def _quarter_turn(angle: float) -> Optional[Tuple[float, float]]:
    """(cos, sin) of a multiple of 90 degrees, exactly; None for any other angle."""
    if angle % 90 != 0:
        return None
    return [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)][int(angle // 90) % 4]


def _rotated(points: Any, angle: float, pivot: Point) -> np.ndarray:
    try:
        p = np.array(points, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InvalidArgumentError(f"points must be an (k, 2) array of numbers: {exc}") from None
    if p.ndim not in (1, 2) or p.shape[-1] != 2:
        raise InvalidArgumentError(f"points must have shape (2,) or (k, 2), got {p.shape}")
    if angle == 0:
        return p
    cos_sin = _quarter_turn(angle)
    c, s = cos_sin if cos_sin else (math.cos(math.radians(angle)), math.sin(math.radians(angle)))
    dx, dy = p[..., 0] - pivot[0], p[..., 1] - pivot[1]
    return np.stack([pivot[0] + c * dx - s * dy, pivot[1] + s * dx + c * dy], axis=-1)


# --- checking the arguments --------------------------------------------------------------------

def _real(value: Any, what: str) -> float:
    """A finite real number (not a boolean) as a float, else InvalidArgumentError."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, Real):
        raise InvalidArgumentError(f"{what} must be a number, got {value!r}")
    try:
        number = float(value)
    except OverflowError:  # an int beyond the doubles
        number = math.inf
    if not math.isfinite(number):
        raise InvalidArgumentError(f"{what} must be finite, got {value!r}")
    return number


def _checked_resolution(resolution: Any) -> float:
    value = _real(resolution, "resolution (metres per cell)")
    if not value > 0:
        raise InvalidArgumentError(
            f"resolution (metres per cell) must be positive, got {resolution!r}")
    return value


def _pair(value: Any, what: str) -> Tuple[Any, Any]:
    # a sequence or a 1-D array of two; a mapping or a set has a length but no order
    is_pair = (isinstance(value, np.ndarray) and value.shape == (2,)) or (
        isinstance(value, collections.abc.Sequence) and not isinstance(value, (str, bytes))
        and len(value) == 2)
    if not is_pair:
        raise InvalidArgumentError(f"{what} must be a point (x, y), got {value!r}")
    return value[0], value[1]


def _checked_origin(origin: Any) -> Point:
    x, y = _pair(origin, "origin")
    return _real(x, "origin x"), _real(y, "origin y")


def _checked_start(start: Any) -> Optional[Point]:
    if start is None:
        return None
    try:
        x, y = _pair(start, "start")
        return _real(x, "start x"), _real(y, "start y")
    except InvalidArgumentError as exc:
        raise InvalidStartError(str(exc)) from None


def _checked_threshold(free_threshold: Any) -> float:
    value = _real(free_threshold, "free_threshold")
    if not 0 <= value <= _CERTAINLY_OCCUPIED:
        raise InvalidArgumentError(
            f"free_threshold must be between 0 and {_CERTAINLY_OCCUPIED} (an occupancy "
            f"probability in percent), got {free_threshold!r}")
    return value


def _cells_for_area(area: Any, name: str, resolution: float) -> int:
    """The fewest whole cells whose area is not smaller than ``area``, exactly: a piece of c
    cells is smaller than ``area`` iff c < this (cells x resolution^2, in exact fractions of the
    doubles given)."""
    value = _real(area, name)
    if value < 0:
        raise InvalidArgumentError(f"{name} must not be negative, got {area!r}")
    return math.ceil(Fraction(value) / Fraction(resolution) ** 2)


def _grid_array(grid: Any) -> np.ndarray:
    try:
        arr = grid if isinstance(grid, np.ndarray) else np.asarray(grid)
    except (TypeError, ValueError) as exc:
        raise InvalidArgumentError(f"cannot read the grid as an array: {exc}") from None
    if arr.ndim != 2:
        raise InvalidArgumentError(
            f"the grid must be a 2-D array (rows, columns), got shape {arr.shape}")
    if arr.size == 0:
        raise InvalidArgumentError(f"the grid is empty (shape {arr.shape})")
    if arr.dtype.kind not in "biuf":
        raise InvalidArgumentError(
            "the grid must hold occupancy values (integers or floats, -1 unknown, 0 to 100) or "
            f"booleans (True = free), got dtype {arr.dtype}")
    return arr


def _first_cell(bad: np.ndarray) -> Tuple[int, int]:
    row, column = np.argwhere(bad)[0]
    return int(row), int(column)


def _check_occupancy_values(arr: np.ndarray) -> None:
    """Every value is -1 (unknown) or an occupancy from 0 to 100; NaN is refused. The min and
    max decide it in two passes; only a bad grid is searched for the cell to name."""
    if arr.dtype.kind == "f" and np.isnan(arr).any():
        row, column = _first_cell(np.isnan(arr))
        raise InvalidArgumentError(f"the grid has NaN at row {row}, column {column}")
    lowest, highest = arr.min(), arr.max()
    fractional_unknown = arr.dtype.kind == "f" and lowest < 0
    if lowest >= _UNKNOWN and highest <= _CERTAINLY_OCCUPIED and not fractional_unknown:
        return
    bad = (arr > _CERTAINLY_OCCUPIED) | ((arr < 0) & (arr != _UNKNOWN))
    if bad.any():
        row, column = _first_cell(bad)
        raise InvalidArgumentError(
            f"grid value {arr[row, column].item()!r} at row {row}, column {column} is not an occupancy "
            f"(-1 unknown, or 0 to {_CERTAINLY_OCCUPIED})")


def _free_mask(arr: np.ndarray, free_threshold: float) -> np.ndarray:
    """A C-contiguous uint8 mask, 1 where the cell is free: True, or 0 <= value <= threshold
    (unknown, -1, never is)."""
    if arr.dtype.kind == "b":
        return np.ascontiguousarray(arr).view(np.uint8)
    _check_occupancy_values(arr)
    if arr.dtype.kind == "f":
        free = (arr >= 0) & (arr <= free_threshold)
    else:
        # Integers: v <= t iff v <= floor(t), and a Python int keeps numpy in the grid's dtype.
        limit = math.floor(free_threshold)
        if arr.dtype == np.int8:  # one pass: -1 reads as 255 as uint8, above every threshold
            free = arr.view(np.uint8) <= limit
        elif arr.dtype.kind == "u":
            free = arr <= limit
        else:
            free = (arr >= 0) & (arr <= limit)
    return np.ascontiguousarray(free).view(np.uint8)


def from_occupancy_grid(
    grid: Any,
    resolution: float,
    origin: Sequence[float] = (0.0, 0.0),
    *,
    free_threshold: float = 25,
    start: Optional[Sequence[float]] = None,
    min_free_area: float = 0.0,
    min_obstacle_area: float = 0.0,
) -> GridPolygon:
    """The free space of an occupancy grid as an exact orthogonal polygon with holes.

    The free cells are joined into pieces through their sides; cells that meet another free
    cell only at a corner are dropped first (a ring touching itself or another at a point is
    not a polygon), so the polygon is a subset of the free space and a route planned in it
    stays there. Then one piece is kept: the one that holds ``start``, else the largest.
    Its holes are the obstacles it encloses. Every vertex is a cell boundary
    ``origin + k * resolution``, computed once, so the polygon is exactly its cells.

    Parameters
    ----------
    grid : array_like
        A 2-D array: occupancy values as in nav_msgs/OccupancyGrid (integers or floats: -1
        unknown, 0 to 100 the occupancy probability in percent; free iff 0 <= value <=
        ``free_threshold``; unknown is never free), or booleans (True = free). Row i is the row
        of cells at ``origin_y + i * resolution`` (row 0 at the origin, as nav_msgs has it;
        flip an image whose first row is the top), column j at ``origin_x + j * resolution``.
    resolution : float
        Metres per cell, finite and positive.
    origin : (float, float)
        The world coordinates of the corner of cell (0, 0) (nav_msgs' origin position).
    free_threshold : float
        The highest occupancy that counts as free, from 0 to 100 (default 25). Ignored for
        boolean grids.
    start : (x, y), optional
        A point in world coordinates, the robot's position: keep the free piece that holds it
        (a closed piece: its boundary counts). Without it, the largest piece (ties: the one
        with the lowest column, then row).
    min_free_area : float
        Free pieces smaller than this area (cells x resolution^2, compared exactly) are specks,
        never kept.
    min_obstacle_area : float
        Holes of the kept piece smaller than this area (everything the hole's ring encloses,
        compared exactly) are filled, treated as free: laser noise, a chair leg. This is the
        one option that can make the polygon larger than the free space; a route planned in it
        may cross what was filled. Default 0: nothing is filled.

    Returns
    -------
    GridPolygon

    Raises
    ------
    InvalidArgumentError
        A grid that is not 2-D, is empty, is not numbers or booleans, holds NaN or a value that
        is not an occupancy; a resolution or origin that is not finite (and positive); cell
        boundaries that repeat (a resolution too small for the origin's magnitude); a bad
        option; a map with no free cell, or no free piece as large as ``min_free_area``.
    InvalidStartError
        ``start`` is not a finite point, or no kept free piece holds it (it is occupied,
        unknown, outside the grid, on a dropped speck or on a cell dropped at a corner
        contact).

    Examples
    --------
    >>> import numpy as np, orthowatch
    >>> grid = np.full((5, 6), 100, dtype=np.int8)   # walls all round
    >>> grid[1:4, 1:5] = 0                           # a room of 3 x 4 free cells
    >>> grid[2, 2] = 100                             # a pillar
    >>> grid[3, 4] = -1                              # a cell never seen
    >>> room = orthowatch.from_occupancy_grid(grid, 0.5, origin=(-1.0, 2.0))
    >>> room.vertices.tolist()
    [[-0.5, 2.5], [1.5, 2.5], [1.5, 3.5], [1.0, 3.5], [1.0, 4.0], [-0.5, 4.0]]
    >>> [h.tolist() for h in room.holes], room.cells, room.pieces, room.dropped_cells
    ([[[0.0, 3.0], [0.0, 3.5], [0.5, 3.5], [0.5, 3.0]]], 10, 1, 0)
    >>> orthowatch.from_occupancy_grid(grid, 0.5, origin=(-1.0, 2.0), min_obstacle_area=0.5).holes
    []
    >>> route = orthowatch.solve(room)
    >>> orthowatch.verify(room, route).covers
    True
    >>> orthowatch.from_occupancy_grid(grid, 0.5, start=(0.0, 0.0))
    Traceback (most recent call last):
    ...
    orthowatch._errors.InvalidStartError: start point (0.0, 0.0) is in no free piece of the map: it is occupied, unknown or outside the grid, or on a cell dropped because it met another free cell only at a corner
    """
    arr = _grid_array(grid)
    res = _checked_resolution(resolution)
    x0, y0 = _checked_origin(origin)
    threshold = _checked_threshold(free_threshold)
    point = _checked_start(start)
    min_piece_cells = _cells_for_area(min_free_area, "min_free_area", res)
    min_hole_cells = _cells_for_area(min_obstacle_area, "min_obstacle_area", res)
    kept, piece_cells, dropped = _core.occupancy_grid_pieces(_free_mask(arr, threshold), res,
                                                             x0, y0, point)
    if len(piece_cells) == 0:
        raise InvalidArgumentError("the map has no free cell")
    if kept is None:  # only with a start: without one, the largest piece is kept
        raise InvalidStartError(
            f"start point {point} is in no free piece of the map: it is occupied, unknown or "
            "outside the grid, or on a cell dropped because it met another free cell only at a "
            "corner")
    outer, holes, cells, hole_cells = kept
    if cells < min_piece_cells:
        if point is not None:
            raise InvalidStartError(
                f"start point {point} lies on a free piece of {cells} cells, smaller than "
                "min_free_area, which is dropped")
        raise InvalidArgumentError(  # the largest piece is too small, so is every other
            f"no free piece is as large as min_free_area = {min_free_area!r} (the largest has "
            f"{cells} cells, {cells * res * res!r} square metres)")
    kept_holes = [h for h, c in zip(holes, hole_cells) if c >= min_hole_cells]
    filled = sum(c for c in hole_cells if c < min_hole_cells)
    for ring in [outer, *kept_holes]:
        ring.setflags(write=False)
    return GridPolygon(vertices=outer, holes=kept_holes, resolution=res, origin=(x0, y0),
                       cells=int(cells) + int(filled), pieces=len(piece_cells),
                       dropped_cells=int(dropped))


__all__ = ["GridPolygon", "from_occupancy_grid"]
