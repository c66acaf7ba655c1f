"""orthowatch.decompose: the vertical decomposition of a simple orthogonal polygon, its dual
graph, and recognition of path polygons."""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np

from . import _core
from ._api import PolygonLike, as_vertex_array
from ._errors import NotPathPolygonError


@dataclass(frozen=True)
class Decomposition:
    """The vertical decomposition of P: extend the vertical edge at every reflex vertex into the
    interior until it meets the boundary.

    ``cells``: read-only (m, 4) float64 array of rectangles ``x_left, x_right, y_bottom, y_top``.
    ``right_neighbours[c]`` / ``left_neighbours[c]``: the cells sharing a positive-length part of
    c's right / left side (the dual graph's edges). ``is_path``: the dual graph is a path (P is a
    *path polygon*; every x-monotone polygon is one).
    """

    cells: np.ndarray
    right_neighbours: List[List[int]]
    left_neighbours: List[List[int]]
    _path: Optional[List[int]]
    _why_not: Optional[Tuple[str, int]]

    @property
    def is_path(self) -> bool:
        return self._path is not None

    def path(self) -> List[int]:
        """The cells in the order of the dual path; NotPathPolygonError (naming the rectangle
        with three or more neighbours and a vertex on its boundary) if P is not a path polygon."""
        if self._path is None:
            assert self._why_not is not None
            message, vertex = self._why_not
            raise NotPathPolygonError(message, vertex=vertex)
        return list(self._path)


def decompose(polygon: PolygonLike) -> Decomposition:
    """The vertical decomposition of any simple orthogonal polygon, in O(n log n).

    Raises InvalidPolygonError (naming the defect and the vertex) if ``polygon`` is not a simple
    orthogonal polygon.
    """
    cells, right, path, why = _core.vertical_decomposition(as_vertex_array(polygon))
    cells.setflags(write=False)
    left: List[List[int]] = [[] for _ in range(len(cells))]
    for c, ns in enumerate(right):
        for n in ns:
            left[n].append(c)
    return Decomposition(cells, [list(ns) for ns in right], left, path, why)
