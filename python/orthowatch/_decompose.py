"""orthowatch.decompose: the vertical decomposition of an orthogonal polygon (holes allowed),
its dual graph, and recognition of path polygons."""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np

from . import _core
from ._api import PolygonLike
from ._errors import NotPathPolygonError
from ._rings import as_rings


@dataclass(frozen=True)
class Decomposition:
    """The vertical decomposition of P: the vertical edge at every reflex vertex extended into
    the interior until it meets the boundary.

    Attributes
    ----------
    cells : numpy.ndarray
        Read-only (m, 4) float64 array of rectangles ``x_left, x_right, y_bottom, y_top``.
    right_neighbours, left_neighbours : list of list of int
        For each cell c, the cells sharing a positive-length part of c's right (left) side: the
        edges of the dual graph. Without holes the dual graph is a tree; each hole adds a
        cycle (it has cells - 1 + holes edges).
    is_path : bool
        The dual graph is a path: P is a *path polygon* (every x-monotone polygon is one; a
        polygon with holes never is).
    """

    cells: np.ndarray
    right_neighbours: List[List[int]]
    left_neighbours: List[List[int]]
    _path: Optional[List[int]]
    _why_not: Optional[Tuple[str, Optional[int]]]

    @property
    def is_path(self) -> bool:
        return self._path is not None

    def path(self) -> List[int]:
        """The cells in the order of the dual path; NotPathPolygonError (naming the rectangle
        with three or more neighbours and a vertex on its boundary, or the holes) if P is not a
        path polygon."""
        if self._path is None:
            assert self._why_not is not None
            message, vertex = self._why_not
            raise NotPathPolygonError(message, vertex=vertex)
        return list(self._path)


def decompose(polygon: PolygonLike) -> Decomposition:
    """The vertical decomposition of any orthogonal polygon, holes allowed, in O(n log n).

    Parameters
    ----------
    polygon : array_like or geometry
        An orthogonal polygon, with or without holes, in the forms :func:`solve` accepts.

    Returns
    -------
    Decomposition

    Raises
    ------
    InvalidPolygonError
        ``polygon`` is not a valid orthogonal polygon (``.defect``, ``.ring``, ``.vertex``).

    Examples
    --------
    >>> import orthowatch
    >>> d = orthowatch.decompose([(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)])
    >>> d.cells.tolist(), d.is_path, d.path()
    ([[0.0, 1.0, 0.0, 3.0], [1.0, 2.0, 0.0, 1.0], [2.0, 3.0, 0.0, 3.0]], True, [0, 1, 2])
    >>> square, pillar = [(0, 0), (3, 0), (3, 3), (0, 3)], [(1, 1), (2, 1), (2, 2), (1, 2)]
    >>> d = orthowatch.decompose({"vertices": square, "holes": [pillar]})
    >>> len(d.cells), sum(map(len, d.right_neighbours)), d.is_path
    (4, 4, False)
    """
    outer, *holes = as_rings(polygon)
    cells, right, path, why = _core.vertical_decomposition(outer, holes)
    cells.setflags(write=False)
    left: List[List[int]] = [[] for _ in range(len(cells))]
    for c, ns in enumerate(right):
        for n in ns:
            left[n].append(c)
    return Decomposition(cells, [list(ns) for ns in right], left, path, why)
