"""The Python face of orthowatch: plain functions, numpy in and out."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._errors import InvalidArgumentError, InvalidStartError, shown
from ._rings import as_rings, exact_float64

VISIBILITY_MODELS = ("rect", "axis")
ALGORITHMS = ("auto", "paper", "heuristic", "optimal")
ORIENTATIONS = ("auto", "x", "y")

Visibility = Literal["rect", "axis"]
Algorithm = Literal["auto", "paper", "heuristic", "optimal"]
Orientation = Literal["auto", "x", "y"]
Unseen = Literal["raise", "report"]
UNSEEN_POLICIES = ("raise", "report")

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
    clearance : float or None
        The half-width r of the robot's square footprint it was planned for (``solve(...,
        clearance=r)``), None without one. The route is then the robot's centre: every point of
        it keeps the square [-r, r]^2 around it inside P.
    reachable : dict or None
        With a clearance, where the centre may go: the robot's piece of the erosion of P by the
        square, as ``{"vertices": ..., "holes": [...]}`` (:func:`eroded`); None without one.
    unseen : tuple of dict
        The part of P the route leaves unseen, as GeoJSON-like Polygon dicts (rectangles with
        disjoint interiors): empty unless ``solve(..., unseen="report")`` let a clearance route
        come back that does not cover P.

    Methods
    -------
    to_pose_list(map_frame=None)
        The route as poses shaped like ROS's geometry_msgs/Pose, the yaw the heading of the
        next segment (:func:`to_pose_list`).
    """

    points: np.ndarray
    bends: int
    length: float
    visibility: str
    algorithm: str
    orientation: str = "x"
    solver: str = ""
    proven_optimal: bool = False
    clearance: Optional[float] = None
    reachable: Optional[Dict[str, Any]] = field(default=None, repr=False)
    unseen: Tuple[Dict[str, Any], ...] = field(default=(), repr=False)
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

    def to_pose_list(self, map_frame: Any = None) -> List[Dict[str, Dict[str, float]]]:
        """The route as poses shaped like ROS's geometry_msgs/Pose: :func:`to_pose_list` (with
        ``map_frame``, a turned map's plan, in the map's frame).

        Examples
        --------
        >>> import orthowatch
        >>> u = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
        >>> poses = orthowatch.solve(u, start=(0, 0)).to_pose_list()
        >>> [p["position"]["x"] for p in poses], poses[0]["orientation"]["w"]
        ([0.0, 2.0], 1.0)
        """
        from ._formats import to_pose_list  # here: _formats imports this module

        return to_pose_list(self, map_frame)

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
            f"bends_lower_bound={self.bends_lower_bound!r}"
            + (f", clearance={self.clearance!r}, unseen={len(self.unseen)}"
               if self.clearance is not None else "") + ")"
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
    try:
        seconds = float(time_limit)
    except OverflowError:  # an int beyond the doubles: as long as infinity (no limit), or < 0
        seconds = float("inf") if time_limit > 0 else float("-inf")
    if not seconds > 0 or seconds != seconds:
        raise InvalidArgumentError(f"time_limit must be positive, got {shown(time_limit)}")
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
    clearance: Optional[float] = None,
    unseen: Unseen = "raise",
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
    clearance : float, optional
        Plan for a robot whose square footprint of half-width r = ``clearance`` must stay
        inside P: the route is its centre's, inside the erosion of P by the square [-r, r]^2
        (exact; rounded inwards where x + r is not a double, docs/theory/clearance.md), in the
        piece of it that holds ``start`` (else the largest). Coverage is judged on P itself,
        seen from the centre, under ``visibility``, and checked exactly before the route is
        returned. The route is never called optimal (``proven_optimal`` is False); its
        ``bends_lower_bound`` is P's. ``Route.reachable`` is the robot's piece.
    unseen : {"raise", "report"}
        With a clearance, what happens when part of P stays unseen (a gap narrower than the
        robot, a room behind a door it cannot pass): ``"raise"`` (default) raises
        ClearanceError with an unseen point; ``"report"`` returns the route with the unseen
        region in ``Route.unseen``. Nothing is silent either way.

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
    ClearanceError
        With a clearance: the robot fits nowhere in P, or part of P stays unseen (and
        ``unseen="raise"``).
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

    A robot 1 wide (half-width 0.5) in a 5 x 4 room with a 1 x 1 pillar keeps 0.5 from every
    wall and from the pillar:

    >>> room = {"vertices": [(0, 0), (5, 0), (5, 4), (0, 4)],
    ...         "holes": [[(2, 1.5), (3, 1.5), (3, 2.5), (2, 2.5)]]}
    >>> r = orthowatch.solve(room, clearance=0.5)
    >>> r.points.tolist(), r.clearance, r.proven_optimal
    ([[1.5, 3.0], [3.5, 3.0], [3.5, 1.0]], 0.5, False)
    >>> c = orthowatch.verify(room, r, clearance=0.5)
    >>> c.covers, c.keeps_clearance
    (True, True)
    """
    _check_option("visibility", visibility, VISIBILITY_MODELS)
    _check_option("algorithm", algorithm, ALGORITHMS)
    _check_option("orientation", orientation, ORIENTATIONS)
    _check_option("unseen", unseen, UNSEEN_POLICIES)
    steps = _checked_max_steps(max_steps, algorithm)
    seconds = _checked_time_limit(time_limit, algorithm)
    outer, *holes = as_rings(polygon)
    start_point = _start_tuple(start)
    r = _checked_clearance(clearance)
    if r is not None:
        return _solve_with_clearance(outer, holes, r, unseen == "report", visibility, algorithm,
                                     start_point, orientation, steps, seconds)
    points, bends, length, frame, used, _, solver, proven = _core.solve(
        outer, visibility, algorithm, start_point, orientation, steps, holes, seconds
    )
    points.setflags(write=False)
    return Route(
        points, int(bends), float(length), visibility, used, frame, solver, bool(proven),
        _polygon=None if proven else _own_copy(outer, holes), _start=start_point,
    )


def _own_copy(outer: np.ndarray, holes: List[np.ndarray]) -> List[np.ndarray]:
    # A copy, so that the bound computed later is the bound of the polygon solved now.
    return [np.array(r, dtype=np.float64, order="C") for r in (outer, *holes)]


def _checked_clearance(clearance: Optional[float]) -> Optional[float]:
    if clearance is None:
        return None
    if isinstance(clearance, bool) or not isinstance(clearance, (int, float, np.integer,
                                                                np.floating)):
        raise InvalidArgumentError(f"clearance must be a number, got {clearance!r}")
    r = float(exact_float64(np.asarray([clearance], dtype=object))[0])
    if not (r > 0 and np.isfinite(r)):
        raise InvalidArgumentError(f"clearance must be finite and positive, got {clearance!r}")
    return r


def _rectangle_polygons(boxes: np.ndarray) -> Tuple[Dict[str, Any], ...]:
    polygons = []
    for x0, x1, y0, y1 in boxes.tolist():
        ring = [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)]
        polygons.append({"type": "Polygon", "coordinates": [ring]})
    return tuple(polygons)


def _solve_with_clearance(outer: np.ndarray, holes: List[np.ndarray], r: float, report: bool,
                          visibility: str, algorithm: str, start: Optional[Tuple[float, float]],
                          orientation: str, steps: Optional[int],
                          seconds: Optional[float]) -> Route:
    (points, bends, length, frame, used, _, solver, piece, _pieces, _detours,
     unseen_boxes) = _core.solve_with_clearance(outer, holes, r, report, visibility, algorithm,
                                                start, orientation, steps, seconds)
    points.setflags(write=False)
    piece_outer, *piece_holes = piece
    return Route(
        points, int(bends), float(length), visibility, used, frame, solver, False,
        clearance=r, reachable={"vertices": piece_outer, "holes": piece_holes},
        unseen=_rectangle_polygons(unseen_boxes), _polygon=_own_copy(outer, holes),
        _start=start,
    )


def eroded(polygon: PolygonLike, clearance: float) -> List[Dict[str, Any]]:
    """Where the centre of a robot with a square footprint of half-width ``clearance`` may go.

    The erosion of P by the square [-r, r]^2: the points c such that the square around c lies
    in P. It is computed exactly, and regularised (where it is only a segment or a point, such
    as a door exactly 2r wide, it counts as closed); where x + r is not a double, the side is
    moved inwards to the nearest double, so the region returned always lies inside the exact
    one (docs/theory/clearance.md). Where two parts would touch only at a corner, a small
    corner of one (a sixteenth of its grid cell's width and height) is removed so that every
    piece is a valid polygon.

    Parameters
    ----------
    polygon : array_like or geometry
        Any orthogonal polygon, with holes or without, in the forms :func:`solve` accepts.
    clearance : float
        The half-width r >= 0 of the robot's square footprint.

    Returns
    -------
    list of dict
        The pieces, largest first, each ``{"vertices": (n, 2) array, "holes": [(m, 2) array,
        ...]}`` (outer ring counter-clockwise, holes clockwise); empty when the robot fits
        nowhere.

    Examples
    --------
    >>> import orthowatch
    >>> two_rooms = [(0, 0), (4, 0), (4, 1), (5, 1), (5, 0), (9, 0), (9, 3), (0, 3)]
    >>> [p["vertices"].tolist() for p in orthowatch.eroded(two_rooms, 0.5)]
    [[[0.5, 0.5], [3.5, 0.5], [3.5, 1.5], [5.5, 1.5], [5.5, 0.5], [8.5, 0.5], [8.5, 2.5], [0.5, 2.5]]]
    >>> [p["vertices"].tolist() for p in orthowatch.eroded(two_rooms, 1.25)]  # the rooms split
    [[[1.25, 1.25], [2.75, 1.25], [2.75, 1.75], [1.25, 1.75]], [[6.25, 1.25], [7.75, 1.25], [7.75, 1.75], [6.25, 1.75]]]
    """
    outer, *holes = as_rings(polygon)
    if isinstance(clearance, bool) or not isinstance(clearance, (int, float, np.integer,
                                                                np.floating)):
        raise InvalidArgumentError(f"clearance must be a number, got {clearance!r}")
    # exactly, or refused (an int beyond the doubles, say); the core refuses < 0 and NaN
    r = float(exact_float64(np.asarray([clearance], dtype=object))[0])
    pieces = _core.eroded(outer, holes, r)
    return [{"vertices": rings[0], "holes": list(rings[1:])} for rings in pieces]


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
