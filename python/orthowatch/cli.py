"""The ``orthowatch`` command line.

    orthowatch solve FILE [FILE ...] [--visibility rect|axis]
                     [--algorithm auto|paper|heuristic|optimal] [--start X Y]
                     [--orientation auto|x|y] [--max-steps N] [--time-limit SECONDS]
                     [--clearance R] [--unseen raise|report] [--align none|auto]
                     [--simplify S] [--format text|json|geojson|csv|wkt|ros-path] [--json]
                     [--frame-id ID] [--svg OUT.svg] [--out DIR] [--max-input-mb MB]
    orthowatch verify POLYGON_FILE ROUTE_FILE [--visibility rect|axis] [--clearance R]
                      [--format text|json|geojson] [--json] [--check] [--svg OUT.svg]
                      [--max-input-mb MB]
    orthowatch solvers [--markdown]

Input. A polygon file is JSON ``{"vertices": [[x, y], ...], "holes": [[[x, y], ...], ...]}``
("holes" optional), a GeoJSON Polygon (interior rings are holes), Feature, or MultiPolygon or
FeatureCollection of one piece, or WKT: a POLYGON (holes allowed) or a MULTIPOLYGON of one
piece. A route file is JSON ``{"route": [[x, y], ...]}`` (``solve --format json`` output as
is), a GeoJSON LineString / Point / Feature, or a WKT LINESTRING / POINT. Files ending in .wkt
are read as WKT, in .json or .geojson as JSON; any other file, and ``-`` (stdin), by content
(WKT when it starts with a WKT keyword). WKT coordinates are read exactly, as JSON's are: each
is the double nearest its decimal text. A file ending in .yaml or .yml is a ROS map_server map
(orthowatch.read_map): its free space becomes the polygon, the piece holding --start (given in
the map's frame) or else the largest; ``--align auto`` plans in the frame of the dominant wall
direction and prints the route in the map's frame (then rotated, so no longer exact) with
"angle" in degrees; ``--simplify S`` removes staircase steps smaller than S.

Robots with a size. ``--clearance R`` plans for a robot whose square footprint of half-width R
must stay inside the polygon (orthowatch.solve(..., clearance=R)): the route is the robot's
centre, and it sees the whole polygon or the command fails with one line naming an unseen
point; ``--unseen report`` prints the route anyway, with the unseen region ("unseen" in the
json format). ``verify --clearance R`` also checks the footprint.

Output formats (``--format``; ``--json`` is ``--format json``). ``solve``:
  text      (default) a summary for people: bends, length, the points.
  json      one line: ``{"route": [[x, y], ...], "bends": int, "length": number,
            "visibility": str, "algorithm": str, "orientation": "x" | "y", "solver": str,
            "proven_optimal": bool, "bends_lower_bound": int}`` (``solver`` names the row of
            the solver table that ran; no covering route has fewer bends than
            ``bends_lower_bound``); with --clearance also "clearance" and "unseen" (GeoJSON
            Polygon geometries, empty when the route covers).
  geojson   one line: a FeatureCollection of the polygon (a Polygon with its holes, outer ring
            counter-clockwise, properties {"role": "polygon"}) and the route (a LineString, or a
            Point for a one-point route, properties "role": "route", "bends", "length",
            "bends_lower_bound", "algorithm", "visibility", "orientation", "solver",
            "proven_optimal").
  csv       waypoints: the header ``x,y,heading``, one line per point; heading is the direction
            of the next segment in radians counter-clockwise from the x axis (0, pi/2, pi,
            -pi/2), the last point repeating the heading before it (a one-point route: 0).
  wkt       one line: ``LINESTRING (x y, ...)``, or ``POINT (x y)`` for a one-point route.
  ros-path  one line shaped like ROS's nav_msgs/Path: ``{"header": {"frame_id": ID}, "poses":
            [{"header": {"frame_id": ID}, "pose": {"position": {"x", "y", "z"},
            "orientation": {"x", "y", "z", "w"}}}, ...]}``, the orientation the quaternion of
            the yaw = the heading above, ID from ``--frame-id`` (default map); no stamps.
``verify``:
  text      (default) whether the route covers, and if not how much is unseen and where.
  json      one line: ``{"covers": bool, "uncovered_area": number, "uncovered": [GeoJSON
            Polygon geometries], "witness": [x, y] | null}``; with --clearance also
            "clearance", "keeps_clearance" (bool) and "clearance_violation" (the first route
            point whose footprint, swept to the next point, leaves the polygon, or null).
  geojson   one line: a FeatureCollection of the polygon (properties "role": "polygon",
            "visibility", "covers", "uncovered_area"), the route ("role": "route", "bends",
            "length"), each unseen piece ("role": "uncovered") and the witness, a point no
            point of the route sees ("role": "witness").
``--svg OUT.svg`` also draws the polygon, the route (start, end and bends marked) and, for
``verify``, the unseen region into an SVG file (orthowatch.to_svg). ``solvers`` prints the
solver table.

Numbers in the output: route and region coordinates are the input's own doubles, printed as
integers when integral and below 2^53, else in the shortest form that reads back as the same
double (in every format, CSV and WKT included). An exact value (a length, summed exactly from
the route's points; an area; a witness) prints as a JSON integer when it is one, however
large, else as the nearest double, and as a JSON string "p/q" holding it exactly when that
double would not be finite (beyond 1.8e308). A reader that needs floats (a ROS message) converts
integers with float().

Batches. ``orthowatch solve plans/*.json --out results/`` (several FILEs, or one with
``--out``) solves each file in turn and prints one JSON line per file on stdout: ``{"file":
FILE, "output": PATH, ...the json format's keys}``, or ``{"file": FILE, "error": "one line"}``
when that file fails, and the batch goes on. With ``--out DIR`` (created if missing) each
result is written to DIR/NAME.EXT, NAME the input's name without its extension, EXT that of
the format (.txt, .json, .geojson, .csv, .wkt; .json for ros-path); without it only the lines
are printed (and --format can only be json or text). Before it starts, a batch refuses ``-``,
``--svg``, two inputs that would write the same result file and a result that would overwrite
its input. A progress bar (and at the end a count of the files solved and failed) is drawn on
stderr when stderr is a terminal; otherwise nothing goes to stderr but an error that stops the
whole batch.

Input files are read up to a size limit, 256 MiB by default (``--max-input-mb``), each file of a
map (its YAML file and its image) included; a larger one is refused before it is parsed.

Exit status: 0 on success (``verify`` without ``--check``: whether or not the route covers);
1 from ``verify --check`` when the route does not cover (or its footprint leaves the polygon); 2 on bad input, a bad command line or
a failure to write the output (a full disk, a closed pipe), each with one line on stderr (a bad
command line's ends with a short usage), and at the end of a batch in which any file failed;
130 on Ctrl-C, with one line on stderr.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import sys
from pathlib import Path
from typing import Any, Callable, Dict, List, NoReturn, Optional, Sequence, TextIO, Tuple

import numpy as np

from . import __version__
from ._api import ALGORITHMS, ORIENTATIONS, UNSEEN_POLICIES, VISIBILITY_MODELS, Route, solve
from ._errors import InvalidArgumentError, OrthowatchError
from ._docs import solver_table_markdown, solver_table_text
from ._formats import (coordinate_number, exact_length, exact_number, looks_like_wkt,
                       polygon_from_wkt, route_from_wkt, route_to_wkt, to_csv, to_geojson,
                       to_ros_path)
from ._grid import GridPolygon
from ._map_files import read_map
from ._read_limited import read_limited
from ._svg import to_svg
from ._verify_api import Coverage, as_route_array, verify

EXIT_NOT_COVERED = 1  # verify --check only
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report it
DEFAULT_MAX_INPUT_MB = 256
DEFAULT_FRAME_ID = "map"

SOLVE_FORMATS = ("text", "json", "geojson", "csv", "wkt", "ros-path")
VERIFY_FORMATS = ("text", "json", "geojson")
# The extension of a batch's result files, by format.
_EXTENSIONS = {"text": ".txt", "json": ".json", "geojson": ".geojson", "csv": ".csv",
               "wkt": ".wkt", "ros-path": ".json"}

# The numbers' rules live in _formats, shared with the Python writers.
_number = coordinate_number
_exact_number = exact_number


class _InputError(Exception):
    """Anything wrong with what the user gave us; reported in one line."""


class _Parser(argparse.ArgumentParser):
    """A parser whose errors are one line: the message, then a one-line usage."""

    one_line_usage = ""
    commands: Dict[str, "_Parser"] = {}  # the top-level parser's subcommands

    def error(self, message: str) -> NoReturn:
        usage = self.one_line_usage or f"{self.prog} [options]"
        raise _InputError(f"{message}; usage: {usage} (see {self.prog} --help)")


# ---------------------------------------------------------------------------------------------
# The parser
# ---------------------------------------------------------------------------------------------


def _parse(parser: _Parser, argv: Optional[Sequence[str]]) -> argparse.Namespace:
    """The arguments; an unknown option is reported with its command's usage, not the
    top-level one (argparse would leave that to the top-level parser)."""
    args, extra = parser.parse_known_args(list(argv) if argv is not None else None)
    if extra:
        parser.commands[args.command].error(f"unrecognized arguments: {' '.join(extra)}")
    return args


def _build_parser() -> _Parser:
    parser = _Parser(prog="orthowatch", description="Watchman routes in orthogonal polygons.")
    parser.one_line_usage = "orthowatch {solve,verify,solvers} ..."
    parser.add_argument("--version", action="version", version=f"orthowatch {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    solve_cmd = commands.add_parser("solve", help="compute a covering route")
    _add_solve(solve_cmd)
    verify_cmd = commands.add_parser("verify", help="check exactly whether a route covers")
    _add_verify(verify_cmd)
    solvers_cmd = commands.add_parser(
        "solvers", help="print the solver table: which solver runs for which case")
    solvers_cmd.one_line_usage = "orthowatch solvers [--markdown]"
    solvers_cmd.add_argument("--markdown", action="store_true",
                             help="as a Markdown table (default: a listing for the terminal)")
    parser.commands = {"solve": solve_cmd, "verify": verify_cmd, "solvers": solvers_cmd}
    return parser


def _add_solve(cmd: _Parser) -> None:
    cmd.one_line_usage = "orthowatch solve FILE [FILE ...] [options]"
    cmd.add_argument("file", nargs="+", metavar="FILE",
                     help="polygon file (JSON, GeoJSON, WKT or a ROS map_server .yaml map), "
                     "'-' for stdin; several FILEs (or --out) make a batch")
    _add_visibility(cmd)
    cmd.add_argument("--algorithm", choices=ALGORITHMS, default="auto",
                     help="auto: optimal where it finishes (monotone polygons; small others, "
                     "by a search), else heuristic (default: %(default)s)")
    cmd.add_argument("--orientation", choices=ORIENTATIONS, default="auto",
                     help="x solves the polygon as given, y with x and y swapped, auto every "
                     "frame that applies (default: %(default)s)")
    cmd.add_argument("--start", nargs=2, type=float, metavar=("X", "Y"),
                     help="where the route begins: any point of the polygon (paper: on its "
                     "boundary) (default: none, the route may begin anywhere)")
    cmd.add_argument("--max-steps", type=int, metavar="N",
                     help="step limit of algorithm 'optimal''s exact programmes and search "
                     "(also under auto) (default: the solver table's limit)")
    cmd.add_argument("--time-limit", type=float, metavar="SECONDS",
                     help="time limit of algorithm 'optimal''s exact programmes and search "
                     "(also under auto, which then returns its best route) (default: none)")
    cmd.add_argument("--clearance", type=float, metavar="R",
                     help="plan for a robot whose square footprint of half-width R must stay "
                     "inside the polygon: the route is its centre's (default: none, a point "
                     "robot)")
    cmd.add_argument("--unseen", choices=UNSEEN_POLICIES, default="raise",
                     help="with --clearance, when part of the polygon stays unseen: raise "
                     "an error, or report the route with the unseen region (default: "
                     "%(default)s)")
    cmd.add_argument("--align", choices=("none", "auto"), default="none",
                     help="map files: plan in the frame of the dominant wall direction, the "
                     "route printed in the map's frame with the angle (default: %(default)s, "
                     "the map's own axes)")
    _add_map_options(cmd)
    _add_format(cmd, SOLVE_FORMATS)
    cmd.add_argument("--frame-id", metavar="ID",
                     help=f"the frame_id of --format ros-path (default: {DEFAULT_FRAME_ID})")
    cmd.add_argument("--svg", metavar="OUT.svg",
                     help="also draw the polygon and the route into this SVG file (default: "
                     "none)")
    cmd.add_argument("--out", metavar="DIR",
                     help="write one result file per FILE into DIR, in the --format, and "
                     "print one JSON line per FILE (default: none; several FILEs without it "
                     "print only the lines)")
    _add_input_limit(cmd)


def _add_verify(cmd: _Parser) -> None:
    cmd.one_line_usage = "orthowatch verify POLYGON_FILE ROUTE_FILE [options]"
    cmd.add_argument("polygon_file", metavar="POLYGON_FILE",
                     help="polygon file (JSON, GeoJSON, WKT or a ROS map .yaml: the free piece "
                     "that holds the route's start), '-' for stdin")
    cmd.add_argument("route_file", metavar="ROUTE_FILE",
                     help="route file (JSON, GeoJSON or WKT), '-' for stdin")
    _add_visibility(cmd)
    cmd.add_argument("--clearance", type=float, metavar="R",
                     help="also check that a robot with a square footprint of half-width R, "
                     "its centre on the route, stays inside the polygon (default: none)")
    _add_map_options(cmd)
    _add_format(cmd, VERIFY_FORMATS)
    cmd.add_argument("--check", action="store_true",
                     help="exit with status 1 when the route does not cover (or, with "
                     "--clearance, the footprint leaves the polygon) (default: status 0 "
                     "either way)")
    cmd.add_argument("--svg", metavar="OUT.svg",
                     help="also draw the polygon, the route and the unseen region into this "
                     "SVG file (default: none)")
    _add_input_limit(cmd)


def _add_map_options(cmd: argparse.ArgumentParser) -> None:
    cmd.add_argument("--simplify", type=float, metavar="S",
                     help="map files: remove staircase steps smaller than S metres, staying "
                     "inside the free space (default: none)")
    cmd.add_argument("--min-free-area", type=float, default=0.0, metavar="A",
                     help="map files: free specks smaller than A square metres are not "
                     "candidates for the plan (default: %(default)s)")
    cmd.add_argument("--min-obstacle-area", type=float, default=0.0, metavar="A",
                     help="map files: obstacles smaller than A square metres inside the plan "
                     "count as free (laser noise; the one option that can add space) "
                     "(default: %(default)s)")


def _add_visibility(cmd: argparse.ArgumentParser) -> None:
    cmd.add_argument("--visibility", choices=VISIBILITY_MODELS, default="rect",
                     help="the visibility model, docs/definitions.md (default: %(default)s)")


def _add_format(cmd: argparse.ArgumentParser, formats: Tuple[str, ...]) -> None:
    # No default here: --json and --format must be told apart to refuse a conflict.
    cmd.add_argument("--format", choices=formats,
                     help="what to print (default: text, a summary for people)")
    cmd.add_argument("--json", action="store_true", help="the same as --format json")


def _input_limit_mb(text: str) -> float:
    """--max-input-mb: a finite positive number (argparse turns the error into one line)."""
    try:
        mb = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not (mb > 0 and math.isfinite(mb)):
        raise argparse.ArgumentTypeError(f"must be a finite positive number of MiB, got {text}")
    return mb


def _input_limit_bytes(args: argparse.Namespace) -> int:
    return int(args.max_input_mb * 2**20)


def _add_input_limit(cmd: argparse.ArgumentParser) -> None:
    cmd.add_argument("--max-input-mb", type=_input_limit_mb, default=DEFAULT_MAX_INPUT_MB,
                     metavar="MB",
                     help="refuse input files larger than this many MiB (default: "
                     "%(default)s)")


def _output_format(args: argparse.Namespace) -> str:
    if args.json and args.format not in (None, "json"):
        raise _InputError(f"--json is --format json; it conflicts with --format {args.format}")
    return "json" if args.json else (args.format or "text")


# ---------------------------------------------------------------------------------------------
# Reading files
# ---------------------------------------------------------------------------------------------


def _read_bytes(path: str, limit: int) -> bytes:
    """The file's bytes, read in chunks and refused as soon as they pass `limit`."""
    with (os.fdopen(os.dup(sys.stdin.fileno()), "rb") if path == "-" else open(path, "rb")) as f:
        data = read_limited(f, limit)
    if data is None:
        raise _InputError(f"{path} is larger than the input limit of {limit / 2**20:g} "
                          "MiB (--max-input-mb)")
    return data


def _read_text(path: str, args: argparse.Namespace) -> str:
    try:
        return _read_bytes(path, _input_limit_bytes(args)).decode("utf-8")
    except OSError as exc:
        raise _InputError(f"cannot read {path}: {exc.strerror or exc}") from None
    except UnicodeDecodeError:
        raise _InputError(f"cannot read {path}: not UTF-8 text") from None
    except MemoryError:
        raise _InputError(f"cannot read {path}: out of memory") from None


def _parse_json(path: str, text: str) -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise _InputError(f"{path} is not valid JSON: {exc}") from None
    except RecursionError:
        raise _InputError(f"{path}: JSON nested too deeply") from None
    except ValueError as exc:  # an integer of more digits than Python converts
        raise _InputError(f"{path}: {exc}") from None
    except MemoryError:
        raise _InputError(f"{path}: out of memory while parsing") from None


def _json_object(path: str, text: str, what: str) -> Dict[str, Any]:
    data = _parse_json(path, text)
    if not isinstance(data, dict):
        raise _InputError(f"{path}: expected a JSON object with {what} or GeoJSON")
    return data


def _wkt(path: str, text: str, reader: Callable[[str], Dict[str, Any]]) -> Dict[str, Any]:
    try:
        return reader(text)
    except InvalidArgumentError as exc:  # the text is no such WKT: say which file
        raise _InputError(f"{path}: {exc}") from None


def _extension(path: str) -> str:
    return "" if path == "-" else os.path.splitext(path)[1].lower()


def _json_polygon(path: str, args: argparse.Namespace) -> Any:
    return _json_object(path, _read_text(path, args), "'vertices'")


def _wkt_polygon(path: str, args: argparse.Namespace) -> Any:
    return _wkt(path, _read_text(path, args), polygon_from_wkt)


def _sniffed_polygon(path: str, args: argparse.Namespace) -> Any:
    text = _read_text(path, args)
    if looks_like_wkt(text):
        return _wkt(path, text, polygon_from_wkt)
    return _json_object(path, text, "'vertices'")


# Polygon files by extension; stdin and other extensions go by content (_sniffed_polygon).
# The extension point for new kinds of file: a loader takes (path, args) and returns any polygon
# form solve takes, reading what options it needs from args (a ROS map_server .yaml with its
# image, and --clearance, are meant to come in here).
def _map_polygon(path: str, args: argparse.Namespace) -> GridPolygon:
    """A ROS map_server map: the free piece holding --start (in the map's frame), else the
    largest, in the map's axes unless solve --align auto."""
    align = getattr(args, "align", "none")
    return read_map(path, align="auto" if align == "auto" else None, simplify=args.simplify,
                    start=getattr(args, "start", None), min_free_area=args.min_free_area,
                    min_obstacle_area=args.min_obstacle_area,
                    max_bytes=_input_limit_bytes(args))


_POLYGON_LOADERS: Dict[str, Callable[[str, argparse.Namespace], Any]] = {
    ".json": _json_polygon,
    ".geojson": _json_polygon,
    ".wkt": _wkt_polygon,
    ".yaml": _map_polygon,
    ".yml": _map_polygon,
}


def _load_polygon(path: str, args: argparse.Namespace) -> Any:
    """The polygon in the polygon file at `path` ('-': stdin), in a form solve takes."""
    return _POLYGON_LOADERS.get(_extension(path), _sniffed_polygon)(path, args)


def _load_route(path: str, args: argparse.Namespace) -> Any:
    """The route in the route file at `path` ('-': stdin), in a form verify takes."""
    text = _read_text(path, args)
    if _extension(path) == ".wkt" or (_extension(path) not in (".json", ".geojson")
                                      and looks_like_wkt(text)):
        return _wkt(path, text, route_from_wkt)
    return _json_object(path, text, "'route'")


def _write_file(path: Path, text: str) -> None:
    try:
        with open(path, "w", encoding="utf-8", newline="") as f:
            f.write(text)
    except OSError as exc:
        raise _InputError(f"cannot write {path}: {exc.strerror or exc}") from None


# ---------------------------------------------------------------------------------------------
# What solve and verify print
# ---------------------------------------------------------------------------------------------


def _count(n: int, noun: str) -> str:
    """'1 bend', '2 bends': the count with its noun in the right number."""
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def _route_json(route: Route) -> Dict[str, Any]:
    return {
        "route": [[_number(x), _number(y)] for x, y in route.points],
        "bends": route.bends,
        "length": _exact_number(exact_length(route.points)),
        "visibility": route.visibility,
        "algorithm": route.algorithm,
        "orientation": route.orientation,
        "solver": route.solver,
        "proven_optimal": route.proven_optimal,
        "bends_lower_bound": route.bends_lower_bound,
        **_clearance_keys(route),
    }


def _clearance_keys(route: Route) -> Dict[str, Any]:
    if route.clearance is None:
        return {}
    return {"clearance": _number(route.clearance), "unseen": [
        {"type": "Polygon", "coordinates": [[[_number(x), _number(y)] for x, y in ring]
                                            for ring in p["coordinates"]]}
        for p in route.unseen]}


def _clearance_summary(route: Route) -> str:
    if route.clearance is None:
        return ""
    if not route.unseen:
        return f"\n  clearance {_number(route.clearance)}: the robot's square stays inside"
    return (f"\n  clearance {_number(route.clearance)}: the robot's square stays inside; "
            f"{_count(len(route.unseen), 'unseen rectangle')} left (--unseen report)")


def _route_summary(route: Route) -> str:
    pts = " -> ".join(f"({_number(x)}, {_number(y)})" for x, y in route.points)
    return (
        f"route ({route.visibility} visibility, {route.algorithm} algorithm"
        f"{' on the robot' + chr(39) + 's free space' if route.clearance is not None else ''}, "
        f"{route.orientation} frame): "
        f"{_count(route.bends, 'bend')} (at least {route.bends_lower_bound} needed"
        f"{', proven optimal' if route.proven_optimal else ''}), length {_number(route.length)}"
        f", {_count(len(route.points), 'point')}"
        f"\n  {pts}" + _clearance_summary(route)
    )


def _json_numbers(obj: Any) -> Any:
    """The Python writers' floats printed by the coordinate rule (integral ones as integers)."""
    if isinstance(obj, float):
        return _number(obj)
    if isinstance(obj, dict):
        return {key: _json_numbers(value) for key, value in obj.items()}
    if isinstance(obj, list):
        return [_json_numbers(value) for value in obj]
    return obj


def _render_route(fmt: str, polygon: Any, route: Route, args: argparse.Namespace) -> str:
    """The solve output in format `fmt`, ending with a newline; for a turned map (_turned), in
    the map's frame (rotated, so rounded), with its angle."""
    frame = polygon if _turned(polygon) else None
    if frame is not None and fmt not in _MAP_FRAME_FORMATS:
        raise _InputError(f"the map's frame is turned by {frame.angle} degrees, and --format "
                          f"{fmt} would draw the planning frame: use one of "
                          f"{', '.join(_MAP_FRAME_FORMATS)}")
    in_map = route if frame is None else dataclasses.replace(
        route, points=frame.to_map_frame(route.points))
    if fmt == "text":
        return _route_summary(in_map) + "\n"
    if fmt == "json":
        turned = {} if frame is None else {"angle": _number(float(frame.angle))}
        return json.dumps({**_route_json(in_map), **turned}) + "\n"
    if fmt == "geojson":
        return json.dumps(to_geojson(polygon, route)) + "\n"
    if fmt == "csv":
        return to_csv(route, map_frame=frame)
    if fmt == "wkt":
        return route_to_wkt(route) + "\n"
    frame_id = DEFAULT_FRAME_ID if args.frame_id is None else args.frame_id
    return json.dumps(_json_numbers(to_ros_path(route, frame_id, map_frame=frame))) + "\n"


def _coverage_json(c: Coverage) -> Dict[str, Any]:
    return {
        "covers": c.covers,
        "uncovered_area": _exact_number(c.uncovered_area),
        "uncovered": [
            {"type": "Polygon",
             "coordinates": [[[_number(x), _number(y)] for x, y in ring] for ring in p["coordinates"]]}
            for p in c.uncovered
        ],
        "witness": None if c.witness is None else [_exact_number(v) for v in c.witness],
        **({} if c.clearance is None else {
            "clearance": _number(c.clearance), "keeps_clearance": c.keeps_clearance,
            "clearance_violation": c.clearance_violation}),
    }


def _coverage_summary(c: Coverage) -> str:
    if c.covers:
        text = f"the route covers the polygon ({c.visibility} visibility)"
    else:
        x, y = c.witness if c.witness is not None else (0, 0)
        text = (
            f"the route does NOT cover the polygon ({c.visibility} visibility): "
            f"{_count(len(c.uncovered), 'uncovered piece')}, area {c.uncovered_area}, "
            f"e.g. the point ({x}, {y}) is unseen"
        )
    if c.clearance is None:
        return text
    r = _number(c.clearance)
    if c.keeps_clearance:
        return text + f"\nthe robot's square of half-width {r} stays inside the polygon"
    return text + (f"\nthe robot's square of half-width {r} leaves the polygon on the segment "
                   f"from route point {c.clearance_violation}")


def _render_coverage(fmt: str, polygon: Any, route: Any, c: Coverage) -> str:
    if fmt == "text":
        return _coverage_summary(c) + "\n"
    if fmt == "json":
        return json.dumps(_coverage_json(c)) + "\n"
    return json.dumps(to_geojson(polygon, route, c)) + "\n"


# ---------------------------------------------------------------------------------------------
# The commands
# ---------------------------------------------------------------------------------------------


def _solve_file(path: str, args: argparse.Namespace) -> Tuple[Any, Route]:
    polygon = _load_polygon(path, args)
    start = args.start
    if _turned(polygon) and start is not None:
        start = tuple(polygon.from_map_frame([start])[0])  # into the planning frame
    route = solve(
        polygon, visibility=args.visibility, algorithm=args.algorithm, start=start,
        orientation=args.orientation, max_steps=args.max_steps, time_limit=args.time_limit,
        clearance=args.clearance, unseen=args.unseen,
    )
    return polygon, route


def _turned(polygon: Any) -> bool:
    """A map whose planning frame is not the map's (origin yaw, or --align auto)."""
    return isinstance(polygon, GridPolygon) and polygon.angle != 0


# Formats that can be written in a turned map's own frame (the others draw the planning frame).
_MAP_FRAME_FORMATS = ("text", "json", "csv", "ros-path")


def _run_solve(args: argparse.Namespace) -> int:
    fmt = _output_format(args)
    if args.frame_id is not None and fmt != "ros-path":
        raise _InputError(f"--frame-id sets the frame of --format ros-path, not of {fmt}")
    if len(args.file) > 1 or args.out is not None:
        return _run_batch(args, fmt)
    polygon, route = _solve_file(args.file[0], args)
    if args.svg is not None and _turned(polygon):
        raise _InputError(f"--svg draws the planning frame, and the map's frame is turned by "
                          f"{polygon.angle} degrees")
    if args.svg is not None:  # before stdout: a failure here leaves stdout empty
        _write_file(Path(args.svg), to_svg(polygon, route))
    sys.stdout.write(_render_route(fmt, polygon, route, args))
    return 0


def _run_verify(args: argparse.Namespace) -> int:
    fmt = _output_format(args)
    if args.polygon_file == "-" and args.route_file == "-":
        raise _InputError("only one of POLYGON_FILE and ROUTE_FILE can be '-' (stdin)")
    route = _load_route(args.route_file, args)
    # a map's plan is the free piece that holds the route's start, as solve chose it
    args.start = tuple(float(v) for v in as_route_array(route)[0])
    polygon = _load_polygon(args.polygon_file, args)
    if _turned(polygon):
        raise _InputError(f"{args.polygon_file}: the map's frame is turned by {polygon.angle} "
                          "degrees (origin yaw); verify checks routes in the planning frame "
                          "only, in Python: orthowatch.verify(read_map(...), route)")
    coverage = verify(polygon, route, visibility=args.visibility, clearance=args.clearance)
    if args.svg is not None:
        _write_file(Path(args.svg), to_svg(polygon, route, coverage))
    sys.stdout.write(_render_coverage(fmt, polygon, route, coverage))
    ok = coverage.covers and coverage.keeps_clearance is not False
    return EXIT_NOT_COVERED if args.check and not ok else 0


def _run_solvers(args: argparse.Namespace) -> int:
    print(solver_table_markdown() if args.markdown else solver_table_text())
    return 0


# ---------------------------------------------------------------------------------------------
# Batches
# ---------------------------------------------------------------------------------------------


class _Progress:
    """A progress bar redrawn in place on a terminal; does nothing on anything else."""

    _WIDTH = 24

    def __init__(self, total: int, stream: TextIO) -> None:
        self.total, self.stream = total, stream
        self.active = stream.isatty()

    def show(self, done: int, name: str) -> None:
        if self.active:
            filled = self._WIDTH * done // max(self.total, 1)
            bar = "#" * filled + "." * (self._WIDTH - filled)
            self._write(f"\r\033[K[{bar}] {done}/{self.total} {name[-40:]}")

    def clear(self) -> None:
        if self.active:
            self._write("\r\033[K")  # so that a line printed on the same terminal starts clean

    def finish(self, failed: int) -> None:
        if self.active:
            self._write(f"\r\033[K{_count(self.total, 'file')}: {self.total - failed} solved, "
                        f"{failed} failed\n")

    def _write(self, text: str) -> None:
        self.stream.write(text)
        self.stream.flush()


def _output_paths(files: Sequence[str], out: Optional[str], fmt: str) -> List[Optional[Path]]:
    """Each input's result file (None without --out), refusing two inputs that would write the
    same file and a result that would overwrite its input."""
    if out is None:
        if fmt != "json" and fmt != "text":
            raise _InputError(f"--format {fmt} in a batch chooses the result files' format: "
                              "give --out DIR")
        return [None] * len(files)
    folder = Path(out)
    paths = [folder / (Path(f).stem + _EXTENSIONS[fmt]) for f in files]
    seen: Dict[Path, str] = {}
    for f, p in zip(files, paths):
        key = Path(os.path.abspath(p))
        if key in seen:
            raise _InputError(f"{seen[key]} and {f} would both write {p}: rename one")
        if key == Path(os.path.abspath(f)):
            raise _InputError(f"the result of {f} would overwrite it: choose another --out")
        seen[key] = f
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise _InputError(f"cannot create the output directory {out}: "
                          f"{exc.strerror or exc}") from None
    return list(paths)


def _one_line(exc: BaseException) -> str:
    return str(exc).splitlines()[0] if str(exc) else type(exc).__name__


def _batch_line(path: str, output: Optional[Path], fmt: str,
                args: argparse.Namespace) -> Dict[str, Any]:
    """One file of a batch: its JSON line, with "error" when it failed."""
    try:
        polygon, route = _solve_file(path, args)
        if output is not None:
            _write_file(output, _render_route(fmt, polygon, route, args))
    except (_InputError, OrthowatchError) as exc:
        return {"file": path, "error": _one_line(exc)}
    line: Dict[str, Any] = {"file": path}
    if output is not None:
        line["output"] = str(output)
    line.update(_route_json(route))
    return line


def _run_batch(args: argparse.Namespace, fmt: str) -> int:
    if args.svg is not None:
        raise _InputError("--svg draws one plan: give one FILE and no --out")
    if "-" in args.file:
        raise _InputError("'-' (stdin) cannot be part of a batch: name the files")
    outputs = _output_paths(args.file, args.out, fmt)
    progress = _Progress(len(args.file), sys.stderr)
    failed = 0
    try:
        for i, (path, output) in enumerate(zip(args.file, outputs)):
            progress.show(i, path)
            line = _batch_line(path, output, fmt, args)
            failed += "error" in line
            progress.clear()
            sys.stdout.write(json.dumps(line) + "\n")
            sys.stdout.flush()  # a line per file as it is done, for whoever reads the pipe
    except BaseException:
        progress.clear()
        raise
    progress.finish(failed)
    return EXIT_BAD_INPUT if failed else 0


# ---------------------------------------------------------------------------------------------
# main
# ---------------------------------------------------------------------------------------------


_COMMANDS: Dict[str, Callable[[argparse.Namespace], int]] = {
    "solve": _run_solve, "verify": _run_verify, "solvers": _run_solvers}


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = _build_parser()
    try:
        args = _parse(parser, argv)
        status = _COMMANDS[args.command](args)
        sys.stdout.flush()
    except (_InputError, OrthowatchError) as exc:
        print(f"orthowatch: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("orthowatch: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except OSError as exc:  # writing the output: a full disk, a closed pipe
        _silence_stdout()
        print(f"orthowatch: error: cannot write the output: {exc.strerror or exc}",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    return status


def _silence_stdout() -> None:
    """Points stdout at /dev/null, so that the interpreter's last flush cannot fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
