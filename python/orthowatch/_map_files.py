"""orthowatch.read_map: a ROS map_server map (a YAML file and its image) as an orthogonal
polygon with holes, optionally aligned with its dominant wall direction and simplified.

Reading follows ROS 1's map_server (``map_server/src/image_loader.cpp``, ``main.cpp``) and ROS 2's
nav2_map_server (``nav2_map_server/src/map_io.cpp``) value by value (``_map_image.py``);
where the two differ, a cell is free only if both call it free. The polygon is built by
:func:`orthowatch.from_occupancy_grid` (``_grid.py``) from the free cells, so its coordinates are
the grid's own. Everything that is not a map orthowatch can read raises InvalidArgumentError
naming the file and the defect (MissingDependencyError when only Pillow is missing); nothing
is guessed or skipped.

Frames. The map frame is the frame of the YAML's ``origin``: the lower-left corner of the image
is at (x, y) and the image is turned by ``yaw`` about it. orthowatch plans in the *planning
frame*, which is the grid's own axes turned by ``GridPolygon.angle`` degrees about
``GridPolygon.pivot`` = (x, y): ``to_map_frame`` maps planning-frame points (the polygon's
vertices, a route's points) into the map frame and ``from_map_frame`` back. With ``align=None``
the planning frame is the grid (angle = the YAML's yaw); ``align="auto"`` adds the dominant wall
direction to the angle and resamples the grid into it.
"""

from __future__ import annotations

import dataclasses
import math
import os
from typing import Literal, Optional, Sequence, Tuple

import numpy as np

from ._errors import InvalidArgumentError, shown
from ._grid import GridPolygon, from_occupancy_grid
from ._map_align import dominant_angle, _aligned_cells, _snapped
from ._map_image import read_free_cells
from ._map_simplify import _simplified, _vertex_count
from ._map_yaml import DEFAULT_MAX_BYTES, MapYaml, PathLike

__all__ = ["read_map"]

Align = Optional[Literal["auto"]]


# ---------------------------------------------------------------------------------------------
# read_map
# ---------------------------------------------------------------------------------------------


def _rotate(points: np.ndarray, degrees: float, pivot: Tuple[float, float]) -> np.ndarray:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    d = np.asarray(points, dtype=np.float64) - pivot
    return np.stack([pivot[0] + c * d[..., 0] - s * d[..., 1],
                     pivot[1] + s * d[..., 0] + c * d[..., 1]], axis=-1)


def _checked_length(simplify: Optional[float]) -> Optional[float]:
    if simplify is None:
        return None
    if isinstance(simplify, bool) or not isinstance(simplify, (int, float, np.integer,
                                                                 np.floating)):
        raise InvalidArgumentError(f"simplify must be a length in metres or None, got "
                                   f"{simplify!r}")
    try:
        length = float(simplify)
    except OverflowError:  # an int beyond the doubles
        length = math.inf
    if not (math.isfinite(length) and length > 0):
        raise InvalidArgumentError(f"simplify must be a finite positive length, got "
                                   f"{shown(simplify)}")
    return length


def _checked_start(start: Optional[Sequence[float]]) -> Optional[Tuple[float, float]]:
    if start is None:
        return None
    try:
        x, y = (float(v) for v in start)
    except (TypeError, ValueError):
        raise InvalidArgumentError(f"start must be a point (x, y), got {shown(start)}") from None
    except OverflowError:  # an int beyond the doubles
        raise InvalidArgumentError(f"start must be finite, got {shown(start)}") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InvalidArgumentError(f"start must be finite, got {shown(start)}")
    return x, y


def read_map(path: PathLike, *, align: Align = None, simplify: Optional[float] = None,
             start: Optional[Sequence[float]] = None, min_free_area: float = 0.0,
             min_obstacle_area: float = 0.0, max_bytes: int = DEFAULT_MAX_BYTES) -> GridPolygon:
    """A ROS map_server map (YAML file and image) as an exact orthogonal polygon with holes.

    The YAML file's ``image`` (relative to the YAML file's folder) is read: PGM (P5 with 8- or
    16-bit samples, P2) natively, PNG and the other formats through Pillow (``pip install
    orthowatch[maps]``). Each pixel is classified as ROS 1's map_server and nav2_map_server
    classify it (``negate``, ``occupied_thresh``, ``free_thresh``, ``mode``: colours and alpha
    averaged as they do, p = (255 - value) / 255 for ``negate: 0``, occupied if
    p > occupied_thresh, free if p < free_thresh, else unknown); a cell is free only if both
    call it free, and unknown is never free. The image's first row is the top of the map.
    The free cells become a polygon by :func:`orthowatch.from_occupancy_grid`: the piece that
    holds ``start``, else the largest.

    Parameters
    ----------
    path : str or os.PathLike
        The map_server YAML file.
    align : {None, "auto"}
        None (default): plan in the grid's own axes, so that this polygon and
        ``orthowatch solve map.yaml`` agree. ``"auto"``: find the dominant wall direction
        (modulo 90 degrees; within 0.11 degrees on the generated rotated offices, curved walls
        among them) and plan in a grid turned to it, resampled conservatively: a cell of the
        turned grid is free only if every map cell it overlaps is free (an overlap test in
        floating point, with a margin of 1e-9 cell, not an exact one), so the polygon stays
        inside the free space. When no direction stands out (curved walls only), or the
        walls are axis-parallel to within one cell across the map, the map's own axes are
        kept (``angle`` is then the yaw alone).
    simplify : float, optional
        A length s in metres: staircase steps (and free tabs) shorter than s are cut off the
        rings, inside: the result is a subset of the unsimplified polygon, on the same grid
        lines, every point it loses within s (max norm) of the unsimplified boundary, with the
        same holes, and a valid polygon (a cut that would split the free space or make rings
        touch is not made). ``vertices_before_simplify`` gives the count before. Steps shorter
        than s include the staircase of a slanted wall, so on a rotated map use it with
        ``align="auto"``: alone it cuts the staircase down to steps of at least s.
    start : (float, float), optional
        A point in the map frame (the robot's dock): the piece holding it is kept, and no cut
        of ``simplify`` removes it. ``result.from_map_frame([start])`` is the start to give
        :func:`orthowatch.solve`.
    min_free_area, min_obstacle_area : float
        Free specks and obstacles smaller than these areas (square metres) are dropped, as
        :func:`orthowatch.from_occupancy_grid` does.
    max_bytes : int
        The YAML file and the image are each refused past this size (default 2**30, 1 GiB), so
        that an image path such as /dev/zero cannot fill the memory. They are read in chunks.

    Returns
    -------
    GridPolygon
        The polygon in the planning frame: the grid's axes turned by ``angle`` degrees about
        ``pivot`` (the YAML's origin x, y). ``angle`` is the YAML's yaw, plus the found wall
        direction with ``align="auto"``; ``to_map_frame(points)`` maps a route's points into
        the map frame.

    Raises
    ------
    InvalidArgumentError
        Naming the file and the defect: a missing, empty or unreadable file, a YAML file that
        is not the flat map_server format, an unknown, missing or invalid key (non-positive
        resolution, thresholds outside [0, 1] or free_thresh > occupied_thresh, an unknown
        mode, raw with negate), a missing image, a file larger than ``max_bytes``, an image
        that is neither PGM nor readable by Pillow, a truncated or malformed PGM, a map with
        no free cell; a bad option.
    MissingDependencyError
        The image is not a PGM and Pillow is not installed (``pip install orthowatch[maps]``).
    InvalidStartError
        ``start`` lies in no kept free piece (occupied, unknown, off the map, or a dropped
        speck).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import orthowatch
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> rows = [[0, 0, 0, 0, 0],            # the top row of the image: a wall
    ...         [0, 254, 254, 254, 0],
    ...         [0, 254, 0, 254, 0],        # a pillar in the middle
    ...         [0, 254, 254, 254, 0],
    ...         [0, 0, 0, 0, 0]]
    >>> _ = (folder / "map.pgm").write_bytes(b"P5 5 5 255\\n" + bytes(sum(rows, [])))
    >>> _ = (folder / "map.yaml").write_text(
    ...     "image: map.pgm\\nresolution: 0.5\\norigin: [-1.0, 2.0, 0.0]\\n"
    ...     "negate: 0\\noccupied_thresh: 0.65\\nfree_thresh: 0.196\\n")
    >>> plan = orthowatch.read_map(folder / "map.yaml")
    >>> plan.vertices.tolist()
    [[-0.5, 2.5], [1.0, 2.5], [1.0, 4.0], [-0.5, 4.0]]
    >>> [hole.tolist() for hole in plan.holes]
    [[[0.0, 3.0], [0.0, 3.5], [0.5, 3.5], [0.5, 3.0]]]
    >>> route = orthowatch.solve(plan, start=(-0.5, 2.5))
    >>> orthowatch.verify(plan, route).covers, plan.angle
    (True, 0.0)
    """
    if not isinstance(path, (str, os.PathLike)):
        raise InvalidArgumentError(f"path must be a file name (str or os.PathLike), got "
                                   f"{type(path).__name__}")
    length = _checked_length(simplify)
    if align not in (None, "auto"):
        raise InvalidArgumentError(f"align must be None or 'auto', got {align!r}")
    map_start = _checked_start(start)
    if isinstance(max_bytes, bool) or not isinstance(max_bytes, int) or max_bytes < 0:
        raise InvalidArgumentError(f"max_bytes must be a whole number of bytes, got {max_bytes!r}")
    free, meta = read_free_cells(path, max_bytes)
    if not free.any():
        raise InvalidArgumentError(f"{meta.image}: the map has no free cell")
    free, origin, angle = _planning_grid(free, meta, align)
    pivot = (meta.origin[0], meta.origin[1])
    grid_start = None
    if map_start is not None:
        x, y = _rotate(np.array(map_start), -angle, pivot)
        grid_start = (float(x), float(y))
    polygon = from_occupancy_grid(free, meta.resolution, origin, start=grid_start,
                                  min_free_area=min_free_area,
                                  min_obstacle_area=min_obstacle_area)
    before = None
    if length is not None:
        before = _vertex_count(polygon)
        polygon = _simplified(polygon, free.shape, origin, meta.resolution, length, grid_start)
    return dataclasses.replace(polygon, angle=float(angle), pivot=pivot,
                               vertices_before_simplify=before)


def _planning_grid(free: np.ndarray, meta: MapYaml,
                   align: Align) -> Tuple[np.ndarray, Tuple[float, float], float]:
    """The free cells in the planning frame, that grid's origin, and the frame's angle in
    degrees (about the YAML's origin): the map's grid and its yaw, or with align="auto" the
    grid turned to the dominant wall direction."""
    x0, y0, yaw = meta.origin
    angle = math.degrees(yaw)
    if align != "auto":
        return free, (x0, y0), angle
    turn = _snapped(dominant_angle(free), free)
    if turn == 0.0:
        return free, (x0, y0), angle
    turned, i0, j0 = _aligned_cells(free, turn)
    if not turned.any():
        raise InvalidArgumentError(f"{meta.image}: no cell stays free in the grid turned to the "
                                   f"map's wall direction ({turn:.2f} degrees)")
    return turned, (x0 + j0 * meta.resolution, y0 + i0 * meta.resolution), angle + turn
