"""orthowatch.verify: exact coverage checking of any route in any simple orthogonal polygon."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Dict, List, Mapping, Optional, Tuple

import numpy as np

from . import _verify
from ._api import VISIBILITY_MODELS, PolygonLike, Route, _check_option, _checked_clearance
from ._rings import as_rings, exact_float64
from ._errors import InvalidArgumentError, InvalidRouteError

RouteLike = Any  # Route, (k, 2) array-like, (x, y), shapely LineString/Point, GeoJSON, {"route": ...}


@dataclass(frozen=True)
class Coverage:
    """The exact answer of :func:`verify`.

    Attributes
    ----------
    covers : bool
        Every point of P is seen by some point of the route.
    uncovered : list of dict
        P minus the seen region, as GeoJSON-like Polygon dicts (closed rings, outer
        counter-clockwise; feed them to ``shapely.geometry.shape``).
    uncovered_area : fractions.Fraction
        The exact area of ``uncovered``.
    witness : (Fraction, Fraction) or None
        A point of P that no point of the route sees, None when the route covers.
    visibility : str
        The model checked.
    clearance : float or None
        The robot half-width r checked (``verify(..., clearance=r)``), else None.
    keeps_clearance : bool or None
        With a clearance: the square [-r, r]^2 around every point of the route stays inside P
        (checked exactly, without the solver's erosion). None without one.
    clearance_violation : int or None
        The first route point i whose square, swept to point i + 1, leaves P; None when the
        route keeps its clearance (or none was checked).
    """

    covers: bool
    uncovered: List[Dict[str, Any]]
    uncovered_area: Fraction
    witness: Optional[Tuple[Fraction, Fraction]]
    visibility: str
    clearance: Optional[float] = None
    keeps_clearance: Optional[bool] = None
    clearance_violation: Optional[int] = None

    @property
    def __geo_interface__(self) -> Dict[str, Any]:
        return {"type": "MultiPolygon", "coordinates": [p["coordinates"] for p in self.uncovered]}


def _route_coordinates(route: RouteLike, depth: int = 0) -> Any:
    """The route's point list from any of the accepted forms."""
    if depth > 8:
        raise InvalidArgumentError("GeoJSON is nested too deeply (more than 8 levels)")
    if isinstance(route, Route):
        return route.points
    if hasattr(route, "__geo_interface__") and not isinstance(route, np.ndarray):
        route = route.__geo_interface__
    if isinstance(route, Mapping):
        if "route" in route:
            return route["route"]
        kind = route.get("type")
        if kind == "Feature" and isinstance(route.get("geometry"), Mapping):
            return _route_coordinates(route["geometry"], depth + 1)
        if kind == "LineString":
            return route.get("coordinates")
        if kind == "Point":
            return [route.get("coordinates")]
        raise InvalidArgumentError(
            f"expected a GeoJSON LineString/Point or a mapping with 'route'; got type {kind!r}"
        )
    return route


def as_route_array(route: RouteLike) -> np.ndarray:
    """The route's points as a C-contiguous (k, 2) float64 array.

    Accepts the route forms of :func:`verify`. Values a double cannot hold exactly are refused
    (InvalidArgumentError), never rounded, as in :func:`as_vertex_array`.

    Examples
    --------
    >>> import orthowatch
    >>> orthowatch.as_route_array({"route": [[0, 0], [2, 0]]}).tolist()
    [[0.0, 0.0], [2.0, 0.0]]
    """
    coords = _route_coordinates(route)
    try:
        arr = coords if isinstance(coords, np.ndarray) else np.asarray(coords, dtype=object)
    except (TypeError, ValueError) as exc:
        raise InvalidArgumentError(f"cannot read route points: {exc}") from None
    if arr.size == 0:
        raise InvalidRouteError("route has no points")
    if arr.ndim == 1 and arr.shape == (2,):
        arr = arr.reshape(1, 2)  # a single point (x, y)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise InvalidArgumentError(f"route points must have shape (k, 2), got {arr.shape}")
    return np.ascontiguousarray(exact_float64(arr))


def _geojson_polygon(rings: List[np.ndarray]) -> Dict[str, Any]:
    closed = [[*map(tuple, r.tolist()), tuple(r[0].tolist())] for r in rings]
    return {"type": "Polygon", "coordinates": closed}


def verify(polygon: PolygonLike, route: RouteLike, *, visibility: str = "rect",
           clearance: Optional[float] = None) -> Coverage:
    """Checks exactly whether ``route`` covers ``polygon`` under ``visibility``.

    The check is exact: CGAL's exact kernel joins the region the route sees and compares it with
    P (docs/theory/exact-verification.md). It shares no code with the solvers.

    Parameters
    ----------
    polygon : array_like or geometry
        Any simple orthogonal polygon (not only x-monotone), in the forms :func:`solve` accepts.
    route : Route, array_like or geometry
        A :class:`Route`, a (k, 2) array-like of points (consecutive points axis-parallel; one
        point is a route), a shapely LineString or Point, a GeoJSON LineString, Point or
        Feature, or ``{"route": [...]}`` (the output of ``orthowatch solve --json``).
    visibility : {"rect", "axis"}
        The visibility model (docs/definitions.md).
    clearance : float, optional
        Also check that a robot with a square footprint of half-width ``clearance``, its centre
        driving the route, stays inside P (``Coverage.keeps_clearance``). Coverage is still
        judged from the route's points, on P.

    Returns
    -------
    Coverage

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
    >>> orthowatch.verify(u, [(1, 0), (2, 0)]).covers
    True
    >>> c = orthowatch.verify(u, [(1.5, 1)])
    >>> c.covers, c.uncovered_area, c.witness is not None
    (False, Fraction(4, 1), True)
    """
    _check_option("visibility", visibility, VISIBILITY_MODELS)
    outer, *holes = as_rings(polygon)
    points = as_route_array(route)
    r = _checked_clearance(clearance)
    covers, pieces, area, witness = _verify.verify(outer, points, visibility, holes=holes)
    violation = None if r is None else _verify.clearance_violation(outer, points, r, holes=holes)
    return Coverage(
        covers=bool(covers),
        uncovered=[_geojson_polygon(rings) for rings in pieces],
        uncovered_area=Fraction(area),
        witness=None if witness is None else (Fraction(witness[0]), Fraction(witness[1])),
        visibility=visibility,
        clearance=r,
        keeps_clearance=None if r is None else violation is None,
        clearance_violation=violation,
    )
