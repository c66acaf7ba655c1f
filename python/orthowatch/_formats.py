"""Routes and polygons in the formats that robots and GIS tools read: GeoJSON, CSV waypoints,
WKT (written and read), and poses shaped like ROS messages.

Numbers are the CLI's (docs/reference/cli.md): a coordinate is the input's own double, written
as an integer when it is integral and below 2^53, else in the shortest form that reads back as
the same double (Python's ``repr``); an exact value (a length summed exactly from the route's
points, an area, a witness) is an integer when it is one, however large, else the nearest
double, and the string "p/q" holding it exactly when that double would not be finite. Nothing is
rounded on the way out, and WKT read back gives the same doubles.

A heading is the direction of the route's next segment, in radians counter-clockwise from the
x axis: 0, pi/2, pi or -pi/2 (ROS's yaw). The last point repeats the heading before it; a
one-point route heads 0.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._api import PolygonLike, Route
from ._errors import InvalidArgumentError, InvalidPolygonError, InvalidRouteError
from ._grid import GridPolygon
from ._rings import as_rings
from ._verify_api import Coverage, RouteLike, as_route_array


JsonNumber = Union[int, float, str]
Point = Tuple[float, float]
Ring = List[Point]

# The largest magnitude below which every integer is a double (and prints as an integer).
_EXACT_INT_LIMIT = 2**53

EAST, NORTH, WEST, SOUTH = 0.0, math.pi / 2, math.pi, -math.pi / 2
# The yaw quaternion (z, w) = (sin(yaw / 2), cos(yaw / 2)) of each axis heading, written out so
# that west is (1, 0) and not (1, 6.1e-17) as cos(pi / 2) would give.
_HALF_TURN_SIN = math.sqrt(0.5)
_YAW_QUATERNION = {EAST: (0.0, 1.0), NORTH: (_HALF_TURN_SIN, _HALF_TURN_SIN),
                   WEST: (1.0, 0.0), SOUTH: (-_HALF_TURN_SIN, _HALF_TURN_SIN)}


# ---------------------------------------------------------------------------------------------
# Numbers
# ---------------------------------------------------------------------------------------------


def coordinate_number(v: float) -> Union[int, float]:
    """A coordinate for JSON: an int when integral and below 2^53, else the double itself."""
    v = float(v)
    return int(v) if v.is_integer() and abs(v) < _EXACT_INT_LIMIT else v


def coordinate_text(v: float) -> str:
    """A coordinate for text formats (CSV, WKT): the JSON form, which reads back exactly."""
    return repr(coordinate_number(v))


def exact_number(v: Fraction) -> JsonNumber:
    """An exact rational for JSON: an int when integral, else the nearest double; the string
    "p/q" when that double would not be finite."""
    if v.denominator == 1:
        return int(v)
    try:
        return float(v)
    except OverflowError:
        return f"{v.numerator}/{v.denominator}"


def exact_length(points: np.ndarray) -> Fraction:
    """The length of a route summed exactly from its points (Route.length is it rounded)."""
    pts = [(Fraction(float(x)), Fraction(float(y))) for x, y in points]
    return sum((abs(b[0] - a[0]) + abs(b[1] - a[1]) for a, b in zip(pts, pts[1:])), Fraction(0))


def _point_text(p: Sequence[float]) -> str:
    return f"({coordinate_text(p[0])}, {coordinate_text(p[1])})"


# ---------------------------------------------------------------------------------------------
# Routes: points, directions, headings
# ---------------------------------------------------------------------------------------------


def route_points(route: RouteLike) -> np.ndarray:
    """The route's (k, 2) float64 points from every form :func:`verify` takes, checked to be a
    route apart from lying in P (that needs the polygon): finite points, axis-parallel
    segments. A :class:`Route` is one already."""
    if isinstance(route, Route):
        return route.points
    points = as_route_array(route)
    finite = np.isfinite(points).all(axis=1)
    if not finite.all():
        i = int(np.argmin(finite))
        err = InvalidRouteError(f"route point {i} has a non-finite coordinate")
        err.index = i
        raise err
    headings(points)  # raises on a diagonal segment
    return points


def _segment_heading(points: np.ndarray, i: int, j: int) -> float:
    """The heading from point i to the distinct point j (the points between equal point i)."""
    (ax, ay), (bx, by) = points[i], points[j]
    if ay == by:
        return EAST if bx > ax else WEST
    if ax == bx:
        return NORTH if by > ay else SOUTH
    err = InvalidRouteError(f"route segment from point {j - 1} {_point_text(points[j - 1])} to "
                            f"point {j} {_point_text(points[j])} is not axis-parallel")
    err.index = j
    raise err


def headings(points: np.ndarray) -> List[float]:
    """Each point's heading: that of the next segment of positive length; a point after the
    last move repeats the heading before it; a route that never moves heads east (0)."""
    out: List[float] = []
    current, k, j = EAST, len(points), 0
    for i in range(k):
        j = max(j, i + 1)
        while j < k and points[j][0] == points[i][0] and points[j][1] == points[i][1]:
            j += 1  # a repeated point is no segment: look past it
        if j < k:
            current = _segment_heading(points, i, j)
        out.append(current)
    return out


def bend_indices(points: np.ndarray) -> List[int]:
    """The indices of the points where the route changes direction (a U-turn counts), skipping
    repeated points; for a returned Route these are its middle points."""
    heads = headings(points)
    bends: List[int] = []
    for i in range(1, len(points)):
        moved = points[i][0] != points[i - 1][0] or points[i][1] != points[i - 1][1]
        if moved and i + 1 < len(points) and heads[i] != heads[i - 1]:
            bends.append(i)
    return bends


# ---------------------------------------------------------------------------------------------
# Polygons: checked rings, oriented as RFC 7946 asks
# ---------------------------------------------------------------------------------------------


def polygon_rings(polygon: PolygonLike) -> List[np.ndarray]:
    """The rings of a polygon in every form :func:`solve` takes, checked as solve checks them
    (the same typed errors)."""
    outer, *holes = as_rings(polygon)
    _core.validate(outer, False, holes=holes)
    return [outer, *holes]


def _is_counter_clockwise(ring: np.ndarray) -> bool:
    """Exact for a valid ring: its lowest-leftmost vertex is a corner whose boundary leaves
    eastwards (counter-clockwise) or northwards (clockwise); repeated vertices are skipped."""
    order = np.lexsort((ring[:, 1], ring[:, 0]))
    i, n = int(order[0]), len(ring)
    for step in range(1, n):
        nxt = ring[(i + step) % n]
        if nxt[0] != ring[i][0] or nxt[1] != ring[i][1]:
            return bool(nxt[1] == ring[i][1])
    return True


def closed_ring(ring: Any, counter_clockwise: bool) -> Ring:
    """The ring as closed (x, y) float tuples (first point repeated at the end), in the given
    orientation; the values are the input's, only their order may be reversed."""
    arr = np.asarray(ring, dtype=np.float64)
    pts = [(float(x), float(y)) for x, y in arr]
    if pts[0] != pts[-1]:
        pts.append(pts[0])
    if _is_counter_clockwise(arr) != counter_clockwise:
        pts.reverse()  # closed, so the ring still starts at the caller's first vertex
    return pts


def oriented_rings(rings: Sequence[Any]) -> List[Ring]:
    """Closed rings, the outer one counter-clockwise and the holes clockwise (RFC 7946)."""
    return [closed_ring(r, k == 0) for k, r in enumerate(rings)]


def checked_coverage(coverage: Any) -> Coverage:
    if not isinstance(coverage, Coverage):
        raise InvalidArgumentError(
            f"coverage must be an orthowatch.Coverage (from orthowatch.verify), got "
            f"{type(coverage).__name__}")
    return coverage


def uncovered_rings(coverage: Coverage) -> List[List[Ring]]:
    """The rings of each piece of the unseen region of a :class:`Coverage`, oriented."""
    checked_coverage(coverage)
    return [oriented_rings(piece["coordinates"]) for piece in coverage.uncovered]


# ---------------------------------------------------------------------------------------------
# GeoJSON
# ---------------------------------------------------------------------------------------------


def _json_ring(ring: Ring) -> List[List[Union[int, float]]]:
    return [[coordinate_number(x), coordinate_number(y)] for x, y in ring]


def _feature(geometry: Dict[str, Any], properties: Dict[str, Any]) -> Dict[str, Any]:
    return {"type": "Feature", "geometry": geometry, "properties": properties}


def _route_geometry(points: np.ndarray) -> Dict[str, Any]:
    coords = [[coordinate_number(x), coordinate_number(y)] for x, y in points]
    if len(coords) == 1:
        return {"type": "Point", "coordinates": coords[0]}
    return {"type": "LineString", "coordinates": coords}


def _route_properties(route: RouteLike, points: np.ndarray) -> Dict[str, Any]:
    props: Dict[str, Any] = {"role": "route", "bends": len(bend_indices(points)),
                             "length": exact_number(exact_length(points))}
    if isinstance(route, Route):
        props.update(bends=route.bends, bends_lower_bound=route.bends_lower_bound,
                     algorithm=route.algorithm, visibility=route.visibility,
                     orientation=route.orientation, solver=route.solver,
                     proven_optimal=route.proven_optimal)
        if route.clearance is not None:
            props.update(clearance=route.clearance, unseen=[dict(u) for u in route.unseen])
    return props


def _coverage_features(coverage: Coverage) -> List[Dict[str, Any]]:
    features = [_feature({"type": "Polygon", "coordinates": [_json_ring(r) for r in piece]},
                         {"role": "uncovered"}) for piece in uncovered_rings(coverage)]
    if coverage.witness is not None:
        witness = [exact_number(v) for v in coverage.witness]
        features.append(_feature({"type": "Point", "coordinates": witness}, {"role": "witness"}))
    return features


def to_geojson(polygon: PolygonLike, route: Optional[RouteLike] = None,
               coverage: Optional[Coverage] = None) -> Dict[str, Any]:
    """The polygon, a route and the unseen region as a GeoJSON FeatureCollection (RFC 7946).

    Every feature has a ``role`` property. ``"polygon"``: a Polygon with its holes (outer ring
    counter-clockwise, holes clockwise, as RFC 7946 asks; the vertices are the input's); with a
    coverage its properties add ``visibility``, ``covers`` and ``uncovered_area``.
    ``"route"``: a LineString, or a Point for a one-point route, with ``bends`` and
    ``length`` (exact) and, for a :class:`Route`, ``bends_lower_bound``, ``algorithm``,
    ``visibility``, ``orientation``, ``solver`` and ``proven_optimal``. With a coverage,
    ``"uncovered"``: one Polygon per piece of the unseen region, and ``"witness"``: a Point no
    point of the route sees. Numbers follow the CLI's rules (the module's docstring), so
    ``json.dumps`` of the result is what ``orthowatch solve --format geojson`` prints.

    Parameters
    ----------
    polygon : array_like or geometry
        Any polygon in the forms :func:`solve` takes, checked as solve checks it.
    route : Route, array_like or geometry, optional
        A :class:`Route` or any route form :func:`verify` takes.
    coverage : Coverage, optional
        What :func:`verify` found.

    Returns
    -------
    dict

    Raises
    ------
    InvalidPolygonError
        The polygon is not a simple orthogonal polygon.
    InvalidRouteError
        The route has no points, a non-finite point or a diagonal segment.
    InvalidArgumentError
        A form orthowatch cannot read.

    Examples
    --------
    >>> import orthowatch
    >>> u = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    >>> collection = orthowatch.to_geojson(u, orthowatch.solve(u))
    >>> [f["properties"]["role"] for f in collection["features"]]
    ['polygon', 'route']
    >>> route = collection["features"][1]
    >>> route["geometry"], route["properties"]["bends"], route["properties"]["length"]
    ({'type': 'LineString', 'coordinates': [[1, 0], [2, 0]]}, 0, 1)
    >>> orthowatch.solve(collection["features"][0]).points.tolist()  # the polygon reads back
    [[1.0, 0.0], [2.0, 0.0]]
    """
    rings = oriented_rings(polygon_rings(polygon))
    polygon_props: Dict[str, Any] = {"role": "polygon"}
    if coverage is not None:
        checked_coverage(coverage)
        polygon_props.update(visibility=coverage.visibility, covers=coverage.covers,
                             uncovered_area=exact_number(coverage.uncovered_area))
    features = [_feature({"type": "Polygon", "coordinates": [_json_ring(r) for r in rings]},
                         polygon_props)]
    if route is not None:
        points = route_points(route)
        features.append(_feature(_route_geometry(points), _route_properties(route, points)))
    if coverage is not None:
        features += _coverage_features(coverage)
    return {"type": "FeatureCollection", "features": features}


# ---------------------------------------------------------------------------------------------
# CSV waypoints and ROS poses
# ---------------------------------------------------------------------------------------------


def _waypoints(route: RouteLike, map_frame: Any) -> List[Tuple[float, float, float]]:
    """(x, y, heading) per point: the route's own, or with ``map_frame`` (a GridPolygon from
    ``read_map``) turned into the map's frame: points by ``map_frame.to_map_frame``, headings
    plus its angle (wrapped into (-pi, pi])."""
    points = route_points(route)
    heads = headings(points)
    if map_frame is not None and not isinstance(map_frame, GridPolygon):
        raise InvalidArgumentError(f"map_frame must be a GridPolygon (from read_map or "
                                   f"from_occupancy_grid) or None, got {type(map_frame).__name__}")
    if map_frame is None or map_frame.angle == 0.0:
        return [(float(x), float(y), h) for (x, y), h in zip(points, heads)]
    turn = math.radians(float(map_frame.angle))
    turned = map_frame.to_map_frame(points)
    return [(float(x), float(y), math.remainder(h + turn, 2 * math.pi))
            for (x, y), h in zip(turned, heads)]


def _yaw_quaternion(heading: float) -> Tuple[float, float]:
    """(z, w) of the yaw quaternion: exact for the four axis headings, else cos/sin of half."""
    if heading in _YAW_QUATERNION:
        return _YAW_QUATERNION[heading]
    return math.sin(heading / 2), math.cos(heading / 2)


def to_csv(route: RouteLike, map_frame: Any = None) -> str:
    """The route's waypoints as CSV: the header ``x,y,heading``, then one line per point.

    ``heading`` is the direction of the next segment in radians, counter-clockwise from the x
    axis (0, pi/2, pi or -pi/2); the last point repeats the heading before it, and a one-point
    route heads 0. Coordinates are the route's doubles (integers when integral and below
    2^53, else the shortest text that reads back as the same double). Lines end with ``\\n``.

    Parameters
    ----------
    route : Route, array_like or geometry
        A :class:`Route` or any route form :func:`verify` takes.
    map_frame : GridPolygon, optional
        The plan the route was solved on (:func:`read_map`); its points and headings are then
        written in the map's frame (turned by ``map_frame.angle``; rounded, so no longer the
        planning frame's exact doubles).

    Returns
    -------
    str

    Raises
    ------
    InvalidRouteError
        The route has no points, a non-finite point or a diagonal segment.
    InvalidArgumentError
        A form orthowatch cannot read.

    Examples
    --------
    >>> import orthowatch
    >>> print(orthowatch.to_csv([(0, 0), (0.1, 0), (0.1, 2)]), end="")
    x,y,heading
    0,0,0
    0.1,0,1.5707963267948966
    0.1,2,1.5707963267948966
    """
    lines = ["x,y,heading"]
    for x, y, heading in _waypoints(route, map_frame):
        lines.append(f"{coordinate_text(x)},{coordinate_text(y)},{coordinate_text(heading)}")
    return "\n".join(lines) + "\n"


def to_pose_list(route: RouteLike, map_frame: Any = None) -> List[Dict[str, Dict[str, float]]]:
    """The route as poses shaped like ROS's geometry_msgs/Pose (the pose of a PoseStamped).

    One dict per point: ``{"position": {"x", "y", "z"}, "orientation": {"x", "y", "z",
    "w"}}``, z = 0 and the orientation the unit quaternion of the yaw (about the z axis) equal
    to the point's heading (the direction of the next segment; the last point repeats the one
    before it; a one-point route heads 0). Values are Python floats, as ROS message fields
    need; the position is the route's doubles.

    Parameters
    ----------
    route : Route, array_like or geometry
        A :class:`Route` or any route form :func:`verify` takes.
    map_frame : GridPolygon, optional
        As in :func:`to_csv`: the poses in the map's frame.

    Returns
    -------
    list of dict

    Raises
    ------
    InvalidRouteError
        The route has no points, a non-finite point or a diagonal segment.

    Examples
    --------
    >>> import orthowatch
    >>> poses = orthowatch.to_pose_list([(0, 0), (0, 2)])
    >>> poses[0]["position"], poses[0]["orientation"]
    ({'x': 0.0, 'y': 0.0, 'z': 0.0}, {'x': 0.0, 'y': 0.0, 'z': 0.7071067811865476, 'w': 0.7071067811865476})
    """
    poses = []
    for x, y, heading in _waypoints(route, map_frame):
        qz, qw = _yaw_quaternion(heading)
        poses.append({"position": {"x": float(x), "y": float(y), "z": 0.0},
                      "orientation": {"x": 0.0, "y": 0.0, "z": qz, "w": qw}})
    return poses


def to_ros_path(route: RouteLike, frame_id: str = "map", map_frame: Any = None) -> Dict[str, Any]:
    """The route shaped like ROS's nav_msgs/Path, for a node to publish without orthowatch
    depending on ROS.

    ``{"header": {"frame_id": frame_id}, "poses": [{"header": {"frame_id": frame_id},
    "pose": pose}, ...]}`` with the poses of :func:`to_pose_list`. The stamps are left to the
    publisher (no ``stamp`` key).

    Parameters
    ----------
    route : Route, array_like or geometry
        A :class:`Route` or any route form :func:`verify` takes.
    frame_id : str
        The frame the coordinates are in.
    map_frame : GridPolygon, optional
        As in :func:`to_csv`: the poses in the map's frame.

    Returns
    -------
    dict

    Raises
    ------
    InvalidRouteError
        The route has no points, a non-finite point or a diagonal segment.
    InvalidArgumentError
        ``frame_id`` is not a string.

    Examples
    --------
    >>> import orthowatch
    >>> path = orthowatch.to_ros_path([(1, 0), (3, 0)], frame_id="odom")
    >>> path["header"], len(path["poses"]), path["poses"][1]["pose"]["position"]
    ({'frame_id': 'odom'}, 2, {'x': 3.0, 'y': 0.0, 'z': 0.0})
    """
    if not isinstance(frame_id, str):
        raise InvalidArgumentError(f"frame_id must be a string, got {frame_id!r}")
    return {"header": {"frame_id": frame_id},
            "poses": [{"header": {"frame_id": frame_id}, "pose": pose}
                      for pose in to_pose_list(route, map_frame)]}


# ---------------------------------------------------------------------------------------------
# WKT out
# ---------------------------------------------------------------------------------------------


def _wkt_points(points: Any) -> str:  # a (k, 2) array or a ring of (x, y) tuples
    return ", ".join(f"{coordinate_text(x)} {coordinate_text(y)}" for x, y in points)


def route_to_wkt(route: RouteLike) -> str:
    """The route as WKT: ``LINESTRING (x y, ...)``, or ``POINT (x y)`` for a one-point route.

    Coordinates are the route's doubles, in text that reads back as the same double.

    Parameters
    ----------
    route : Route, array_like or geometry
        A :class:`Route` or any route form :func:`verify` takes.

    Returns
    -------
    str

    Raises
    ------
    InvalidRouteError
        The route has no points, a non-finite point or a diagonal segment.

    Examples
    --------
    >>> import orthowatch
    >>> orthowatch.route_to_wkt([(0.1, 0), (0.1, 1e300)])
    'LINESTRING (0.1 0, 0.1 1e+300)'
    >>> orthowatch.route_to_wkt([(2, 3)])
    'POINT (2 3)'
    """
    points = route_points(route)
    if len(points) == 1:
        return f"POINT ({_wkt_points(points)})"
    return f"LINESTRING ({_wkt_points(points)})"


def polygon_to_wkt(polygon: PolygonLike) -> str:
    """The polygon as WKT: ``POLYGON ((outer ring), (hole), ...)``.

    Rings are closed, the outer one counter-clockwise and the holes clockwise; the vertices
    are the input's doubles, in text that reads back as the same double
    (:func:`polygon_from_wkt`).

    Parameters
    ----------
    polygon : array_like or geometry
        Any polygon in the forms :func:`solve` takes, checked as solve checks it.

    Returns
    -------
    str

    Raises
    ------
    InvalidPolygonError
        The polygon is not a simple orthogonal polygon.
    InvalidArgumentError
        A form orthowatch cannot read.

    Examples
    --------
    >>> import orthowatch
    >>> orthowatch.polygon_to_wkt({"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)],
    ...                            "holes": [[(1, 1), (2, 1), (2, 2), (1, 2)]]})
    'POLYGON ((0 0, 3 0, 3 3, 0 3, 0 0), (1 1, 1 2, 2 2, 2 1, 1 1))'
    """
    rings = oriented_rings(polygon_rings(polygon))
    return "POLYGON (" + ", ".join(f"({_wkt_points(r)})" for r in rings) + ")"


# ---------------------------------------------------------------------------------------------
# WKT in
# ---------------------------------------------------------------------------------------------

# A WKT number: optional sign, digits with an optional fraction (or a bare fraction), optional
# exponent. Stricter than float(), which would also take "nan", "inf", "1_000" and spaces.
_NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")
_WORD = re.compile(r"[A-Za-z]+")
_SPACE = re.compile(r"\s*")
_KEYWORD = re.compile(r"\s*(POINT|LINESTRING|POLYGON|MULTIPOINT|MULTILINESTRING|MULTIPOLYGON|"
                      r"GEOMETRYCOLLECTION|TRIANGLE|TIN|POLYHEDRALSURFACE)\b", re.IGNORECASE)


def looks_like_wkt(text: str) -> bool:
    """The text starts with a WKT geometry keyword (so it is no JSON document)."""
    return _KEYWORD.match(text.lstrip("\ufeff")) is not None


class _WktReader:
    """A strict recursive-descent reader of the WKT that orthowatch takes."""

    def __init__(self, text: str, what: str) -> None:
        self.text = text.lstrip("\ufeff")
        self.pos = 0
        self.what = what

    def error(self, message: str, pos: Optional[int] = None) -> InvalidArgumentError:
        at = self.pos if pos is None else pos
        line = self.text.count("\n", 0, at) + 1
        column = at - (self.text.rfind("\n", 0, at) + 1) + 1
        return InvalidArgumentError(f"{self.what}: {message} at line {line}, column {column}")

    def skip_space(self) -> None:
        match = _SPACE.match(self.text, self.pos)
        self.pos = match.end() if match else self.pos

    def peek(self) -> str:
        self.skip_space()
        return self.text[self.pos:self.pos + 1]

    def found(self) -> str:
        match = _NUMBER.match(self.text, self.pos) or _WORD.match(self.text, self.pos)
        token = match.group(0) if match else self.text[self.pos:self.pos + 1]
        return repr(token) if token else "the end of the text"

    def expect(self, char: str) -> None:
        if self.peek() != char:
            raise self.error(f"expected {char!r}, found {self.found()}")
        self.pos += 1

    def word(self) -> str:
        self.skip_space()
        match = _WORD.match(self.text, self.pos)
        if not match:
            raise self.error(f"expected a WKT keyword, found {self.found()}")
        self.pos = match.end()
        return match.group(0).upper()

    def number(self) -> float:
        self.skip_space()
        match = _NUMBER.match(self.text, self.pos)
        after = self.text[match.end():match.end() + 1] if match else ""
        # A number ends at a space, ',' or ')': "1e", "12abc" and "1.2.3" are no numbers.
        if not match or (after and not after.isspace() and after not in ",)"):
            raise self.error(f"expected a number, found {self.found()}")
        value = float(match.group(0))  # the double nearest the decimal text, as JSON reads it
        if not math.isfinite(value):
            raise self.error(f"coordinate {match.group(0)} is beyond the largest double")
        self.pos = match.end()
        return value

    def point(self) -> Point:
        x = self.number()
        y = self.number()
        if self.peek() not in (",", ")"):
            raise self.error(f"expected ',' or ')' after a point (x y), found {self.found()}; "
                             "3-D and measured coordinates are not taken")
        return (x, y)

    def point_list(self) -> List[Point]:
        self.expect("(")
        points = [self.point()]
        while self.peek() == ",":
            self.pos += 1
            points.append(self.point())
        self.expect(")")
        return points

    def ring(self, k: int) -> Ring:
        start = self.pos
        points = self.point_list()
        if points[0] != points[-1]:
            raise self.error(f"ring {k} is not closed (its last point differs from its first)",
                             start)
        return points

    def polygon_body(self) -> List[Ring]:
        self.expect("(")
        rings = [self.ring(0)]
        while self.peek() == ",":
            self.pos += 1
            rings.append(self.ring(len(rings)))
        self.expect(")")
        return rings

    def header(self, allowed: Tuple[str, ...]) -> str:
        """The geometry keyword, one of `allowed`, refusing Z/M dimensions and EMPTY."""
        start = self.pos
        kind = self.word()
        if kind not in allowed:
            raise self.error(f"expected {' or '.join(allowed)}, found {kind}", start)
        if self.peek() != "(":
            modifier = self.word()
            if modifier == "EMPTY":
                raise self.error(f"{kind} EMPTY has no points")
            raise self.error(f"{kind} {modifier}: only 2-D coordinates (x y) are taken")
        return kind

    def finish(self) -> None:
        if self.peek():
            raise self.error(f"unexpected text after the geometry: {self.found()}")


def _wkt_text(text: Any, what: str) -> str:
    if not isinstance(text, str):
        raise InvalidArgumentError(f"{what} must be a str of WKT, got {type(text).__name__}")
    return text


def polygon_from_wkt(text: str) -> Dict[str, Any]:
    """Reads a WKT ``POLYGON`` (holes allowed) or a ``MULTIPOLYGON`` of one piece, exactly.

    Every coordinate is the double nearest its decimal text (``float`` of the token, as JSON is
    read), so text written by :func:`polygon_to_wkt` reads back as the same doubles. The
    grammar is strict: keywords in any case, only 2-D points, closed rings, nothing after the
    geometry; anything else is an error naming the line and column.

    Parameters
    ----------
    text : str
        The WKT.

    Returns
    -------
    dict
        A GeoJSON-like Polygon ``{"type": "Polygon", "coordinates": [ring, ...]}`` with closed
        rings of (x, y) floats, as given (ring 0 the outer ring, then the holes), which
        :func:`solve` takes.

    Raises
    ------
    InvalidArgumentError
        Text that is not such WKT (the message names where).
    InvalidPolygonError
        A MULTIPOLYGON of several pieces (``defect="multiple_pieces"``).

    Examples
    --------
    >>> import orthowatch
    >>> square = orthowatch.polygon_from_wkt("POLYGON ((0 0, 0.1 0, 0.1 1e300, 0 1e300, 0 0))")
    >>> square["coordinates"][0][2]
    (0.1, 1e+300)
    >>> orthowatch.polygon_from_wkt("POLYGON ((0 0, 1 0, 1 1, 0 1))")
    Traceback (most recent call last):
    ...
    orthowatch._errors.InvalidArgumentError: WKT polygon: ring 0 is not closed (its last point differs from its first) at line 1, column 10
    """
    reader = _WktReader(_wkt_text(text, "WKT polygon"), "WKT polygon")
    kind = reader.header(("POLYGON", "MULTIPOLYGON"))
    if kind == "POLYGON":
        rings = reader.polygon_body()
    else:
        reader.expect("(")
        pieces = [reader.polygon_body()]
        while reader.peek() == ",":
            reader.pos += 1
            pieces.append(reader.polygon_body())
        reader.expect(")")
        if len(pieces) > 1:
            raise InvalidPolygonError(
                f"MULTIPOLYGON has {len(pieces)} pieces; one route cannot drive between "
                "separate pieces: solve each piece on its own", defect="multiple_pieces")
        rings = pieces[0]
    reader.finish()
    return {"type": "Polygon", "coordinates": rings}


def route_from_wkt(text: str) -> Dict[str, Any]:
    """Reads a WKT ``LINESTRING`` or ``POINT`` as a route, exactly (as :func:`polygon_from_wkt`).

    Parameters
    ----------
    text : str
        The WKT.

    Returns
    -------
    dict
        A GeoJSON-like LineString or Point, which :func:`verify` takes.

    Raises
    ------
    InvalidArgumentError
        Text that is not such WKT (the message names where).

    Examples
    --------
    >>> import orthowatch
    >>> orthowatch.route_from_wkt("LINESTRING (1 0, 2 0)")
    {'type': 'LineString', 'coordinates': [(1.0, 0.0), (2.0, 0.0)]}
    """
    reader = _WktReader(_wkt_text(text, "WKT route"), "WKT route")
    kind = reader.header(("LINESTRING", "POINT"))
    points = reader.point_list()
    if kind == "POINT" and len(points) != 1:
        raise reader.error("a POINT has one point")
    reader.finish()
    if kind == "POINT":
        return {"type": "Point", "coordinates": points[0]}
    return {"type": "LineString", "coordinates": points}
