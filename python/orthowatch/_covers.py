"""orthowatch.covers: the exact coverage test of the MIT core, without CGAL, as a bool."""

from __future__ import annotations

from . import _core
from ._api import VISIBILITY_MODELS, PolygonLike, Visibility, _check_option
from ._rings import as_rings
from ._verify_api import RouteLike, as_route_array


def covers(polygon: PolygonLike, route: RouteLike, visibility: Visibility = "rect") -> bool:
    """Whether ``route`` covers ``polygon`` under ``visibility``: exact, and only the answer.

    The test the heuristic itself relies on (cpp/include/orthowatch/coverage/covers.hpp): the
    seen region as rectangles, swept against the cells of P, comparing input values only, so
    it is exact like :func:`verify`; but it runs in the MIT-licensed core, with no CGAL linked,
    and is much faster (about 10 to 50 times on generated plans of 100 to 400 vertices); it
    also works in the CGAL-free build, where :func:`verify` is not available. It returns only
    the verdict: use :func:`verify` for the unseen region, its area and a witness point. The
    two agree on every route (tests/api/test_covers_public.py).

    Parameters
    ----------
    polygon : array_like or geometry
        Any orthogonal polygon, with holes or without, in the forms :func:`solve` accepts.
    route : Route, array_like or geometry
        A :class:`Route` or any route form :func:`verify` accepts.
    visibility : {"rect", "axis"}
        The visibility model (docs/definitions.md).

    Returns
    -------
    bool

    Raises
    ------
    InvalidPolygonError
        The polygon is not a simple orthogonal polygon.
    InvalidRouteError
        The route is empty, has a diagonal segment or leaves P (``.index``).
    InvalidArgumentError
        A bad option or coordinate.

    Examples
    --------
    >>> import orthowatch
    >>> u = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    >>> orthowatch.covers(u, [(1, 0), (2, 0)]), orthowatch.covers(u, [(1.5, 1)])
    (True, False)
    >>> orthowatch.covers(u, [(0.5, 2), (2.5, 2)])
    Traceback (most recent call last):
    ...
    orthowatch._errors.InvalidRouteError: route leaves the polygon at point 1 (2.5, 2) or on the segment before it
    """
    _check_option("visibility", visibility, VISIBILITY_MODELS)
    outer, *holes = as_rings(polygon)
    points = as_route_array(route)
    return bool(_core.covers(outer, points, visibility, holes=holes))
