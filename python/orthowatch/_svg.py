"""Pictures of a polygon, a route and the unseen region as SVG, with no dependencies.

The drawing keeps the input's doubles: every coordinate is written as ``repr`` of the double
(the text that reads back as the same double), and the route's points, each ring of the polygon
and of the unseen region are also in ``data-points`` / ``data-rings`` attributes as JSON, so a
program can read the picture back exactly (tests/api/test_svg.py does). The y axis points up: the
drawing is in a group flipped by ``scale(1 -1)``. :func:`plot` draws the same elements in the
same colours with matplotlib.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple
from xml.sax.saxutils import escape

from ._api import PolygonLike
from ._errors import InvalidArgumentError
from ._formats import (Point, Ring, bend_indices, coordinate_text, exact_length, exact_number,
                       oriented_rings, polygon_rings, route_points, uncovered_rings)
from ._verify_api import Coverage, RouteLike

# One palette for the SVG and for plot(): light floor, dark walls, a blue route with a green
# start, a dark red end and white bends, and the unseen region in a warning orange.
COLOURS: Dict[str, str] = {
    "polygon_fill": "#e9ecef",
    "polygon_edge": "#343a40",
    "uncovered_fill": "#ff7f0e",
    "uncovered_edge": "#c2410c",
    "route": "#1f6fd1",
    "start": "#2f9e44",
    "end": "#a61e4d",
    "bend": "#ffffff",
}
UNCOVERED_OPACITY = 0.75

# Sizes as fractions of the drawing's larger side, so that a plan in millimetres and one in
# metres look alike.
_MARGIN = 0.04
_POLYGON_STROKE = 0.003
_ROUTE_STROKE = 0.006
_MARKER = 0.012
_PIXELS = 800  # the width (or height, if taller) the picture opens at


@dataclass(frozen=True)
class Drawing:
    """What a picture shows, checked and oriented: the polygon's closed rings (outer ring
    counter-clockwise, holes clockwise), the route's points and the indices of its bends, and
    the rings of each piece of the unseen region."""

    rings: List[Ring]
    route: List[Point]
    bends: List[int]
    uncovered: List[List[Ring]]
    length: Any  # the route's exact length as the CLI prints it, None without a route


def drawing(polygon: PolygonLike, route: Optional[RouteLike] = None,
            coverage: Optional[Coverage] = None) -> Drawing:
    """The elements of a picture, with the typed errors of solve (polygon) and verify (route)."""
    rings = oriented_rings(polygon_rings(polygon))
    if route is None:
        points: List[Point] = []
        bends: List[int] = []
        length = None
    else:
        arr = route_points(route)
        points = [(float(x), float(y)) for x, y in arr]
        bends = bend_indices(arr)
        length = exact_number(exact_length(arr))
    pieces = [] if coverage is None else uncovered_rings(coverage)
    return Drawing(rings, points, bends, pieces, length)


def _bounds(d: Drawing) -> Tuple[float, float, float, float]:
    xs = [p[0] for ring in d.rings for p in ring] + [p[0] for p in d.route]
    ys = [p[1] for ring in d.rings for p in ring] + [p[1] for p in d.route]
    return min(xs), min(ys), max(xs), max(ys)


def _count(n: int, noun: str, plural: str = "") -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {plural or noun + 's'}"


def _num(v: float) -> str:
    """A coordinate or position: the double exactly."""
    return repr(float(v))


def _size(v: float) -> str:
    """A line width or marker size: presentation only, four digits are plenty."""
    return f"{v:.4g}"


def _attrs(**attributes: Any) -> str:
    """XML attributes (underscores become hyphens), values escaped; None leaves one out."""
    parts = []
    for name, value in attributes.items():
        if value is not None:
            text = escape(str(value), {'"': "&quot;"})
            parts.append(f'{name.rstrip("_").replace("_", "-")}="{text}"')
    return " ".join(parts)


def _element(tag: str, title: str, **attributes: Any) -> str:
    return f"<{tag} {_attrs(**attributes)}><title>{escape(title)}</title></{tag}>"


def _path_data(rings: Sequence[Ring]) -> str:
    """One subpath per ring, closed; the closing point is implied by Z."""
    return " ".join("M " + " L ".join(f"{_num(x)} {_num(y)}" for x, y in ring[:-1]) + " Z"
                    for ring in rings)


def _rings_json(rings: Sequence[Ring]) -> str:
    return json.dumps([[list(p) for p in ring] for ring in rings])  # floats as repr: exact


def _point_title(label: str, p: Point) -> str:
    return f"{label} ({coordinate_text(p[0])}, {coordinate_text(p[1])})"


def _route_elements(d: Drawing, size: float) -> List[str]:
    r = _MARKER * size
    route_title = f"route: {_count(len(d.bends), 'bend')}, length {d.length}"
    out = [_element("polyline", route_title, class_="route", fill="none",
                    stroke=COLOURS["route"], stroke_width=_size(_ROUTE_STROKE * size),
                    points=" ".join(f"{_num(x)},{_num(y)}" for x, y in d.route),
                    data_points=json.dumps([list(p) for p in d.route]))]
    for k, i in enumerate(d.bends, 1):
        x, y = d.route[i]
        out.append(_element("circle", _point_title(f"bend {k} at", d.route[i]), class_="bend",
                            cx=_num(x), cy=_num(y), r=_size(0.8 * r), fill=COLOURS["bend"],
                            stroke=COLOURS["route"], stroke_width=_size(0.4 * r),
                            data_index=i))
    (ex, ey), (sx, sy) = d.route[-1], d.route[0]
    out.append(_element("rect", _point_title("end", d.route[-1]), class_="end",
                        x=_num(ex - 1.3 * r), y=_num(ey - 1.3 * r), width=_size(2.6 * r),
                        height=_size(2.6 * r), fill=COLOURS["end"], data_x=_num(ex),
                        data_y=_num(ey)))
    out.append(_element("circle", _point_title("start", d.route[0]), class_="start",
                        cx=_num(sx), cy=_num(sy), r=_size(r), fill=COLOURS["start"]))
    return out


def _uncovered_elements(d: Drawing, size: float) -> List[str]:
    return [_element("path", f"unseen piece {k}", class_="uncovered",
                     d=_path_data(piece), fill=COLOURS["uncovered_fill"],
                     fill_opacity=UNCOVERED_OPACITY, fill_rule="evenodd",
                     stroke=COLOURS["uncovered_edge"], stroke_width=_size(_POLYGON_STROKE * size),
                     data_rings=_rings_json(piece))
            for k, piece in enumerate(d.uncovered, 1)]


def _view_box(d: Drawing) -> Tuple[List[float], float]:
    """The viewBox (in the flipped frame: y runs from -top) and the drawing's larger side."""
    x0, y0, x1, y1 = _bounds(d)
    size = max(x1 - x0, y1 - y0)
    m = _MARGIN * size
    box = [x0 - m, -(y1 + m), x1 - x0 + 2 * m, y1 - y0 + 2 * m]
    if not all(math.isfinite(v) for v in box + [size]) or size <= 0:
        raise InvalidArgumentError("the drawing spans more than a double holds (an SVG viewBox "
                                   "needs its width as a finite number)")
    return box, size


def to_svg(polygon: PolygonLike, route: Optional[RouteLike] = None,
           coverage: Optional[Coverage] = None) -> str:
    """A picture of the polygon, a route and the unseen region, as an SVG document.

    The polygon is filled with its holes left out (even-odd), the route is a polyline with a
    circle at its start, a square at its end and a white dot at each bend, and the unseen
    region of a :class:`Coverage` is drawn in a warning orange; each element has a ``<title>``
    (its tooltip) and a ``class`` (``polygon``, ``route``, ``start``, ``end``, ``bend``,
    ``uncovered``). The y axis points up, the viewBox fits the drawing with a margin, and
    line widths and markers scale with its size. Coordinates are the input's doubles, written
    exactly (``repr``), and also as JSON in ``data-points`` (the route) and ``data-rings``
    (the polygon, each unseen piece).

    Parameters
    ----------
    polygon : array_like or geometry
        Any polygon in the forms :func:`solve` takes, checked as solve checks it.
    route : Route, array_like or geometry, optional
        A :class:`Route` or any route form :func:`verify` takes.
    coverage : Coverage, optional
        What :func:`verify` found; its ``uncovered`` region is drawn.

    Returns
    -------
    str

    Raises
    ------
    InvalidPolygonError
        The polygon is not a simple orthogonal polygon.
    InvalidRouteError
        The route has no points, a non-finite point or a diagonal segment.
    InvalidArgumentError
        A form orthowatch cannot read, or ``coverage`` is not a Coverage.

    Examples
    --------
    >>> import orthowatch
    >>> import xml.etree.ElementTree as ET
    >>> u = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    >>> svg = ET.fromstring(orthowatch.to_svg(u, [(0, 0), (0.1, 0)]))
    >>> route = svg.find(".//{http://www.w3.org/2000/svg}polyline")
    >>> route.get("points"), route.find("{http://www.w3.org/2000/svg}title").text
    ('0.0,0.0 0.1,0.0', 'route: 0 bends, length 0.1')
    """
    d = drawing(polygon, route, coverage)
    box, size = _view_box(d)
    width, height = (_PIXELS, _PIXELS * box[3] / box[2]) if box[2] >= box[3] else \
        (_PIXELS * box[2] / box[3], _PIXELS)
    holes = len(d.rings) - 1
    polygon_title = f"polygon: {_count(len(d.rings[0]) - 1, 'vertex', 'vertices')}" + \
        (f", {_count(holes, 'hole')}" if holes else "")
    header = _attrs(xmlns="http://www.w3.org/2000/svg", version="1.1",
                    viewBox=" ".join(map(_num, box)), width=f"{width:.1f}",
                    height=f"{height:.1f}")
    parts = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f"<svg {header}>",
        f"<title>{escape(_picture_title(d))}</title>",
        f'<g {_attrs(transform="scale(1 -1)", stroke_linejoin="round", stroke_linecap="round")}>',
        _element("path", polygon_title, class_="polygon", d=_path_data(d.rings),
                 fill=COLOURS["polygon_fill"], fill_rule="evenodd",
                 stroke=COLOURS["polygon_edge"], stroke_width=_size(_POLYGON_STROKE * size),
                 data_rings=_rings_json(d.rings)),
        *_uncovered_elements(d, size),
        *(_route_elements(d, size) if d.route else []),
        "</g>",
        "</svg>",
    ]
    return "\n".join(parts) + "\n"


def _picture_title(d: Drawing) -> str:
    parts = ["orthowatch: the polygon"]
    if d.route:
        parts.append(f"a route of {_count(len(d.bends), 'bend')}")
    if d.uncovered:
        parts.append(f"{_count(len(d.uncovered), 'unseen piece')}")
    return ", ".join(parts)
