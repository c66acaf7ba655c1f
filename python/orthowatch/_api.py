"""The Python face of orthowatch: plain functions, numpy in and out."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._errors import InvalidArgumentError, InvalidStartError
from ._rings import as_rings, exact_float64

VISIBILITY_MODELS = ("rect", "axis")
ALGORITHMS = ("auto", "paper", "heuristic", "optimal")
ORIENTATIONS = ("auto", "x", "y")

Visibility = Literal["rect", "axis"]
Algorithm = Literal["auto", "paper", "heuristic", "optimal"]
Orientation = Literal["auto", "x", "y"]

PolygonLike = Union[np.ndarray, Sequence[Sequence[float]], Mapping[str, Any], Any]


@dataclass(frozen=True)
class Route:
    """A route: an orthogonal polyline inside P (docs/definitions.md), as :func:`solve` found it.

    Attributes
    ----------
    points : numpy.ndarray
        Read-only (k, 2) float64 array with no repeated consecutive points and no
        straight-through middle points, so ``bends == max(k - 2, 0)``.
    bends : int
        The number of turns.
    length : float
        The length, summed exactly and rounded once.
    visibility : str
        The model it covers P under.
    algorithm : str
        The algorithm that found it: "paper", "heuristic" or "optimal" (never "auto").
    orientation : str
        The frame it was found in: "x" or "y" (never "auto").
    solver : str
        The row of the solver table that ran (:func:`solver_table`), e.g.
        ``"optimal::rect_without_start"``.
    proven_optimal : bool
        The route has the fewest bends, then the least length, of every route that covers P
        (from the same start, if one was given). False for best-effort routes.
    bends_lower_bound : int
        No route that covers P (same model, same start) has fewer bends: the route's own bends
        when it is proven optimal, else a proven bound (:func:`bends_lower_bound`, computed on
        first access). When it equals ``bends``, the bends are the fewest possible (the length
        may not be least).
    """

    points: np.ndarray
    bends: int
    length: float
    visibility: str
    algorithm: str
    orientation: str = "x"
    solver: str = ""
    proven_optimal: bool = False
    _polygon: Optional[List[np.ndarray]] = field(default=None, repr=False, compare=False)
    _start: Optional[Tuple[float, float]] = field(default=None, repr=False, compare=False)
    _lower: List[int] = field(default_factory=list, repr=False, compare=False)

    @property
    def bends_lower_bound(self) -> int:
        if self.proven_optimal:
            return self.bends
        if not self._lower:
            if self._polygon is None:
                raise InvalidArgumentError("this Route was built without its polygon")
            outer, *holes = self._polygon
            self._lower.append(int(_core.bends_lower_bound(outer, self._start, holes)))
        return self._lower[0]

    @property
    def __geo_interface__(self) -> Dict[str, Any]:
        coords = [tuple(map(float, p)) for p in self.points]
        if len(coords) == 1:
            return {"type": "Point", "coordinates": coords[0]}
        return {"type": "LineString", "coordinates": coords}

    def __repr__(self) -> str:
        return (
            f"Route(bends={self.bends}, length={self.length!r}, points={len(self.points)}, "
            f"visibility={self.visibility!r}, algorithm={self.algorithm!r}, "
            f"orientation={self.orientation!r}, solver={self.solver!r}, "
            f"proven_optimal={self.proven_optimal!r}, "
            f"bends_lower_bound={self.bends_lower_bound!r})"
        )


def as_vertex_array(polygon: PolygonLike) -> np.ndarray:
    """The vertices of a polygon without holes as a C-contiguous (n, 2) float64 array.

    Accepts an (n, 2) array-like, a shapely Polygon, any object with ``__geo_interface__``, or a
    GeoJSON-like mapping (Polygon, Feature, or ``{"vertices": ...}``). A C-contiguous float64
    array is returned as is, without a copy. Values that a double cannot hold exactly are
    refused (InvalidArgumentError), never rounded. A polygon with holes is refused too (one
    array cannot hold them): :func:`as_rings` returns every ring.

    Examples
    --------
    >>> import orthowatch
    >>> orthowatch.as_vertex_array({"vertices": [[0, 0], [2, 0], [2, 1], [0, 1]]}).tolist()
    [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]
    >>> orthowatch.as_vertex_array([(0, 0), (2**53 + 1, 0)])
    Traceback (most recent call last):
    ...
    orthowatch._errors.InvalidArgumentError: coordinate 9007199254740993 is not exactly representable as a double
    """
    rings = as_rings(polygon)
    if len(rings) > 1:
        raise InvalidArgumentError(
            f"polygon has {len(rings) - 1} hole(s), which one vertex array cannot hold; "
            "use orthowatch.as_rings")
    return rings[0]


def _check_option(name: str, value: str, allowed: Tuple[str, ...]) -> None:
    if value not in allowed:
        raise InvalidArgumentError(f"unknown {name} {value!r} (expected one of {allowed})")


def _start_tuple(start: Optional[Sequence[float]]) -> Optional[Tuple[float, float]]:
    if start is None:
        return None
    coords = exact_float64(np.asarray(start, dtype=object).reshape(-1))
    if coords.shape != (2,):
        raise InvalidStartError(f"start must be a point (x, y), got {start!r}")
    return float(coords[0]), float(coords[1])


# The largest step limit the core takes (its std::size_t on 64-bit platforms).
_MAX_STEP_LIMIT = 2**63 - 1


def _checked_max_steps(max_steps: Optional[int], algorithm: str) -> Optional[int]:
    if max_steps is None:
        return None
    if algorithm not in ("optimal", "auto"):
        raise InvalidArgumentError(
            f"max_steps limits algorithm 'optimal' (or 'auto') only, not {algorithm!r}")
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)):
        raise InvalidArgumentError(f"max_steps must be an integer, got {max_steps!r}")
    if not 1 <= int(max_steps) <= _MAX_STEP_LIMIT:
        raise InvalidArgumentError(
            f"max_steps must be between 1 and 2**63 - 1, got {int(max_steps)}")
    return int(max_steps)


def _checked_time_limit(time_limit: Optional[float], algorithm: str) -> Optional[float]:
    if time_limit is None:
        return None
    if algorithm not in ("optimal", "auto"):
        raise InvalidArgumentError(
            f"time_limit bounds algorithm 'optimal' (or 'auto') only, not {algorithm!r}")
    if isinstance(time_limit, bool) or not isinstance(time_limit, (int, float, np.integer,
                                                                  np.floating)):
        raise InvalidArgumentError(f"time_limit must be a number of seconds, got {time_limit!r}")
    seconds = float(time_limit)
    if not seconds > 0 or seconds != seconds:
        raise InvalidArgumentError(f"time_limit must be positive, got {time_limit!r}")
    return seconds


def solver_table() -> List[Dict[str, Any]]:
    """The solver table: which function solves which case, what it guarantees and costs.

    One dict per row, in dispatch order (within one algorithm and model the first row that takes
    the start wins), with the keys ``algorithm``, ``visibility``, ``start`` (``"none"``,
    ``"end box"``, ``"end wall"``, ``"anywhere"``, ``"any"`` or ``"any point"``), ``polygon``,
    ``function``, ``guarantee``, ``cost``, ``max_steps`` (the default step limit, or None),
    ``auto_max_steps`` (the step limit under ``algorithm="auto"``, or None), ``max_vertices``
    (the largest polygon it takes, or None), ``basis`` (the result it rests on) and ``doc``
    (where that is written down). ``Route.solver`` names the row that ran.

    Examples
    --------
    >>> import orthowatch
    >>> rows = orthowatch.solver_table()
    >>> [r["function"] for r in rows if r["algorithm"] == "optimal" and r["visibility"] == "rect"]
    ['optimal::rect_without_start', 'optimal::rect_start_in_end_box', 'optimal::rect_start_anywhere']
    """
    return [dict(row) for row in _core.solver_table()]


def solve(
    polygon: PolygonLike,
    *,
    visibility: Visibility = "rect",
    algorithm: Algorithm = "auto",
    start: Optional[Sequence[float]] = None,
    orientation: Orientation = "auto",
    max_steps: Optional[int] = None,
    time_limit: Optional[float] = None,
) -> Route:
    """A route that covers the polygon under the chosen visibility model.

    Which solver runs is the solver table (:func:`solver_table`, docs/reference/solvers.md);
    ``Route.solver`` names the row and ``Route.proven_optimal`` says what it guarantees.

    Parameters
    ----------
    polygon : array_like or geometry
        An (n, 2) array-like of vertices, a shapely Polygon, anything with
        ``__geo_interface__``, or a GeoJSON-like mapping (Polygon, Feature, ``{"vertices": ...}``).
        Any orthogonal polygon, with holes or without (docs/definitions.md): ``{"vertices":
        outer, "holes": [ring, ...]}``, a GeoJSON Polygon's interior rings or a shapely
        Polygon's interiors are its holes. A C-contiguous float64 array is not copied in
        Python; the core copies each ring once (16 bytes a vertex) before it releases the GIL,
        so that another thread writing to the array cannot change it under the solve.
    visibility : {"rect", "axis"}
        The visibility model (docs/definitions.md).
    algorithm : {"auto", "paper", "heuristic", "optimal"}
        ``"optimal"``: the fewest bends, then the least length, over every route: by exact
        programmes for x- or y-monotone polygons from the boundary, else by a search over every
        route (docs/theory/simple-polygon-search.md), exponential in the bends, so small
        polygons only (StepLimitError at the step limit). ``"paper"``: the seed paper's
        method, corrected so that it covers (x- or y-monotone polygons and path polygons).
        ``"heuristic"``: best effort for every simple orthogonal polygon: the paper's route
        simplified while an exact coverage test allows (at most 2000 vertices) where the
        paper's method applies, else the joined route (docs/theory/joined-route.md). ``"auto"`` (default): the monotone
        programmes where they apply and finish; else the heuristic's route, replaced by the
        search's optimum when the search finishes within 2**17 steps (a few tens of
        milliseconds); the paper's route for path polygons of more than 400 vertices. It
        always returns a route for a valid polygon and start.
    start : (x, y), optional
        The fixed variant: the point where the route must begin. ``"paper"`` takes a point on
        the boundary of P; ``"optimal"``, ``"heuristic"`` and ``"auto"`` any point of P.
    orientation : {"auto", "x", "y"}
        ``"x"`` solves the polygon as given, ``"y"`` with x and y swapped (the route swapped
        back), ``"auto"`` every frame that applies; ``Route.orientation`` says which won.
    max_steps : int, optional
        The step limit of the exact programmes and of the search (the step-limited rows of
        the solver table; ``algorithm="optimal"`` or ``"auto"`` only; under ``"auto"`` it
        replaces the search's 2**17 too). Time and memory grow about in proportion.
    time_limit : float, optional
        Seconds after which the exact programmes and the search stop as at their step limit
        (``algorithm="optimal"``: StepLimitError; ``"auto"``: its best covering route). Ctrl-C
        (KeyboardInterrupt) stops any call within a few tens of milliseconds, with or without
        it.

    Returns
    -------
    Route

    Raises
    ------
    InvalidPolygonError
        The polygon is not a simple orthogonal polygon (``.defect``, ``.vertex``); its kinds
        NotMonotoneError and NotPathPolygonError say which class ``"paper"`` misses.
    InvalidStartError
        ``start`` is outside P, or not on its boundary where the algorithm needs that.
    StepLimitError
        ``algorithm="optimal"`` reached its step limit or its time limit (a kind of
        InvalidArgumentError): on
        polygons monotone in neither direction and from interior starts, every polygon but
        small ones.
    InvalidArgumentError
        A bad option.

    Examples
    --------
    >>> import orthowatch
    >>> u = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    >>> r = orthowatch.solve(u)
    >>> r.points.tolist(), r.bends, r.length, r.solver, r.proven_optimal
    ([[1.0, 0.0], [2.0, 0.0]], 0, 1.0, 'optimal::rect_without_start', True)
    >>> r = orthowatch.solve(u, visibility="axis", start=(0, 0), algorithm="paper")
    >>> r.points.tolist(), r.algorithm, r.proven_optimal
    ([[0.0, 0.0], [0.0, 1.0], [3.0, 1.0]], 'paper', False)
    """
    _check_option("visibility", visibility, VISIBILITY_MODELS)
    _check_option("algorithm", algorithm, ALGORITHMS)
    _check_option("orientation", orientation, ORIENTATIONS)
    steps = _checked_max_steps(max_steps, algorithm)
    seconds = _checked_time_limit(time_limit, algorithm)
    outer, *holes = as_rings(polygon)
    start_point = _start_tuple(start)
    points, bends, length, frame, used, _, solver, proven = _core.solve(
        outer, visibility, algorithm, start_point, orientation, steps, holes, seconds
    )
    points.setflags(write=False)
    # A copy, so that the bound computed later is the bound of the polygon solved now.
    polygon_copy = None if proven else [np.array(r, dtype=np.float64, order="C")
                                        for r in (outer, *holes)]
    return Route(
        points, int(bends), float(length), visibility, used, frame, solver, bool(proven),
        polygon_copy, start_point,
    )


def bends_lower_bound(polygon: PolygonLike, start: Optional[Sequence[float]] = None) -> int:
    """A proven lower bound on the bends of every route that covers the polygon.

    It holds in both visibility models. The proof is docs/theory/chord-packing-bound.md:
    witness points no two of which one maximal chord of P sees, so that a covering route needs
    a segment for each, and the steps the route must take between them through crossing chords.

    Parameters
    ----------
    polygon : array_like or geometry
        Any simple orthogonal polygon, in any form :func:`solve` takes.
    start : (x, y), optional
        Bound the routes that begin at this point of P (the fixed variant) instead of all.

    Returns
    -------
    int

    Examples
    --------
    >>> import orthowatch
    >>> rooms = [(0, 0), (3, 0), (3, 1), (2, 1), (2, 3), (1, 3), (1, 2), (0, 2)]  # an L-ish
    >>> orthowatch.bends_lower_bound(rooms) <= orthowatch.solve(rooms).bends
    True
    """
    outer, *holes = as_rings(polygon)
    return int(_core.bends_lower_bound(outer, _start_tuple(start), holes))
