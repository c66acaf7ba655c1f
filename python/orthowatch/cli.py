"""The ``orthowatch`` command line.

    orthowatch solve FILE [--visibility rect|axis] [--algorithm auto|paper|heuristic|optimal]
                     [--start X Y] [--orientation auto|x|y] [--max-steps N]
                     [--time-limit SECONDS] [--max-input-mb MB] [--json]
    orthowatch verify POLYGON_FILE ROUTE_FILE [--visibility rect|axis] [--max-input-mb MB]
                      [--json]
    orthowatch solvers [--markdown]

A polygon file is JSON ``{"vertices": [[x, y], ...], "holes": [[[x, y], ...], ...]}`` ("holes"
optional) or a GeoJSON Polygon (interior rings are holes), Feature, or MultiPolygon or
FeatureCollection of one piece; a route
file is JSON ``{"route": [[x, y], ...]}`` (``solve --json`` output as is) or a GeoJSON
LineString / Point / Feature; ``-`` reads stdin.

Numbers in JSON: route and region coordinates are the input's own doubles, printed as integers
when integral and below 2^53, else in the shortest form that reads back as the same double. An
exact value (a length, summed exactly from the route's points; an area; a witness) prints as a
JSON integer when it is one, however large, else as the nearest double, and as a JSON string
"p/q" holding it exactly when that double would not be finite (beyond 1.8e308).

Input files are read up to a size limit, 256 MiB by default (``--max-input-mb``); a larger one
is refused before it is parsed. Errors, including a failure to write the output (a full disk,
a closed pipe), print one line on stderr and exit with status 2; Ctrl-C prints one line and
exits with status 130.

``solve --json`` prints one line: ``{"route": [[x, y], ...], "bends": int, "length": number,
"visibility": str, "algorithm": str, "orientation": "x" | "y", "solver": str,
"proven_optimal": bool, "bends_lower_bound": int}`` (``solver`` names the row of the solver
table that ran; no covering route has fewer bends than ``bends_lower_bound``).
``verify --json`` prints ``{"covers": bool, "uncovered_area": number, "uncovered": [GeoJSON
Polygon geometries], "witness": [x, y] | null}``. ``verify`` exits with status 0 whether or not
the route covers. ``solvers`` prints the solver table. Bad input prints one line on stderr and
exits with status 2.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from fractions import Fraction
from typing import Any, Dict, List, NoReturn, Optional, Sequence

from . import __version__
from ._api import ALGORITHMS, ORIENTATIONS, VISIBILITY_MODELS, Route, solve
from ._errors import OrthowatchError
from ._docs import solver_table_markdown, solver_table_text
from ._verify_api import Coverage, verify

EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report it
DEFAULT_MAX_INPUT_MB = 256
_CHUNK = 1 << 20


class _InputError(Exception):
    """Anything wrong with what the user gave us; reported in one line."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line instead of usage + message
        raise _InputError(message)


def _build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="orthowatch", description="Watchman routes in orthogonal polygons.")
    parser.add_argument("--version", action="version", version=f"orthowatch {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    solve_cmd = commands.add_parser("solve", help="compute a covering route")
    solve_cmd.add_argument("file", help="polygon JSON or GeoJSON file, '-' for stdin")
    solve_cmd.add_argument("--visibility", choices=VISIBILITY_MODELS, default="rect")
    solve_cmd.add_argument("--algorithm", choices=ALGORITHMS, default="auto",
                           help="auto (default): optimal where it finishes (monotone "
                           "polygons; small others, by a search), else heuristic")
    solve_cmd.add_argument("--orientation", choices=ORIENTATIONS, default="auto")
    solve_cmd.add_argument("--start", nargs=2, type=float, metavar=("X", "Y"),
                           help="where the route begins: any point of the polygon (paper: on "
                           "its boundary)")
    solve_cmd.add_argument("--max-steps", type=int, metavar="N",
                           help="step limit of algorithm 'optimal''s exact programmes "
                           "and search (also under auto)")
    solve_cmd.add_argument("--time-limit", type=float, metavar="SECONDS",
                           help="time limit of algorithm 'optimal''s exact programmes and "
                           "search (also under auto, which then returns its best route)")
    solve_cmd.add_argument("--json", action="store_true", help="print one JSON object")
    _add_input_limit(solve_cmd)
    verify_cmd = commands.add_parser("verify", help="check exactly whether a route covers")
    verify_cmd.add_argument("polygon_file", help="polygon JSON or GeoJSON file, '-' for stdin")
    verify_cmd.add_argument("route_file", help="route JSON or GeoJSON file, '-' for stdin")
    verify_cmd.add_argument("--visibility", choices=VISIBILITY_MODELS, default="rect")
    verify_cmd.add_argument("--json", action="store_true", help="print one JSON object")
    _add_input_limit(verify_cmd)
    solvers_cmd = commands.add_parser(
        "solvers", help="print the solver table: which solver runs for which case")
    solvers_cmd.add_argument("--markdown", action="store_true", help="as a Markdown table")
    return parser


def _add_input_limit(command: argparse.ArgumentParser) -> None:
    command.add_argument("--max-input-mb", type=float, default=DEFAULT_MAX_INPUT_MB, metavar="MB",
                         help=f"refuse input files larger than this (default "
                         f"{DEFAULT_MAX_INPUT_MB} MiB)")


def _read_bytes(path: str, limit: int) -> bytes:
    """The file's bytes, read in chunks and refused as soon as they pass `limit`."""
    chunks: List[bytes] = []
    size = 0
    with (os.fdopen(os.dup(sys.stdin.fileno()), "rb") if path == "-" else open(path, "rb")) as f:
        while True:
            chunk = f.read(_CHUNK)
            if not chunk:
                return b"".join(chunks)
            size += len(chunk)
            if size > limit:
                raise _InputError(f"{path} is larger than the input limit of {limit / 2**20:g} "
                                  "MiB (--max-input-mb)")
            chunks.append(chunk)


def _read_json(path: str, limit_mb: float = DEFAULT_MAX_INPUT_MB) -> Any:
    try:
        text = _read_bytes(path, int(limit_mb * 2**20)).decode("utf-8")
    except OSError as exc:
        raise _InputError(f"cannot read {path}: {exc.strerror or exc}") from None
    except UnicodeDecodeError:
        raise _InputError(f"cannot read {path}: not UTF-8 text") from None
    except MemoryError:
        raise _InputError(f"cannot read {path}: out of memory") from None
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


def _number(v: float) -> Any:
    """Integral floats print as integers, everything else as the shortest round-trip float."""
    return int(v) if float(v).is_integer() and abs(v) < 2**53 else float(v)


def _route_json(route: Route) -> Dict[str, Any]:
    return {
        "route": [[_number(x), _number(y)] for x, y in route.points],
        "bends": route.bends,
        "length": _exact_number(_exact_length(route)),
        "visibility": route.visibility,
        "algorithm": route.algorithm,
        "orientation": route.orientation,
        "solver": route.solver,
        "proven_optimal": route.proven_optimal,
        "bends_lower_bound": route.bends_lower_bound,
    }


def _route_summary(route: Route) -> str:
    pts = " -> ".join(f"({_number(x)}, {_number(y)})" for x, y in route.points)
    return (
        f"route ({route.visibility} visibility, {route.algorithm} algorithm, "
        f"{route.orientation} frame): "
        f"{route.bends} bends (at least {route.bends_lower_bound} needed"
        f"{', proven optimal' if route.proven_optimal else ''}), length {_number(route.length)}"
        f"\n  {pts}"
    )


def _exact_length(route: Route) -> Fraction:
    """The route's length summed exactly from its points (Route.length is that sum rounded)."""
    pts = [(Fraction(float(x)), Fraction(float(y))) for x, y in route.points]
    return sum((abs(b[0] - a[0]) + abs(b[1] - a[1]) for a, b in zip(pts, pts[1:])), Fraction(0))


def _read_object(path: str, what: str, limit_mb: float) -> Dict[str, Any]:
    data = _read_json(path, limit_mb)
    if not isinstance(data, dict):
        raise _InputError(f"{path}: expected a JSON object with {what} or GeoJSON")
    return data


def _run_solve(args: argparse.Namespace) -> None:
    data = _read_object(args.file, "'vertices'", args.max_input_mb)
    route = solve(
        data, visibility=args.visibility, algorithm=args.algorithm, start=args.start,
        orientation=args.orientation, max_steps=args.max_steps, time_limit=args.time_limit,
    )
    print(json.dumps(_route_json(route)) if args.json else _route_summary(route))


def _exact_number(v: Fraction) -> Any:
    """The exact rational as a JSON number: an int when integral, else the nearest double; as
    the string "p/q" when that double would not be finite."""
    if v.denominator == 1:
        return int(v)
    try:
        return float(v)
    except OverflowError:
        return f"{v.numerator}/{v.denominator}"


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
    }


def _coverage_summary(c: Coverage) -> str:
    if c.covers:
        return f"the route covers the polygon ({c.visibility} visibility)"
    x, y = c.witness if c.witness is not None else (Fraction(0), Fraction(0))
    return (
        f"the route does NOT cover the polygon ({c.visibility} visibility): "
        f"{len(c.uncovered)} uncovered piece(s), area {c.uncovered_area}, "
        f"e.g. the point ({x}, {y}) is unseen"
    )


def _run_verify(args: argparse.Namespace) -> None:
    if args.polygon_file == "-" and args.route_file == "-":
        raise _InputError("only one of POLYGON_FILE and ROUTE_FILE can be '-' (stdin)")
    polygon = _read_object(args.polygon_file, "'vertices'", args.max_input_mb)
    route = _read_object(args.route_file, "'route'", args.max_input_mb)
    coverage = verify(polygon, route, visibility=args.visibility)
    print(json.dumps(_coverage_json(coverage)) if args.json else _coverage_summary(coverage))


def _run_solvers(args: argparse.Namespace) -> None:
    print(solver_table_markdown() if args.markdown else solver_table_text())


_COMMANDS = {"solve": _run_solve, "verify": _run_verify, "solvers": _run_solvers}


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = _build_parser()
    try:
        args = parser.parse_args(list(argv) if argv is not None else None)
        _COMMANDS[args.command](args)
        sys.stdout.flush()
    except (_InputError, OrthowatchError) as exc:
        message = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(f"orthowatch: error: {message}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("orthowatch: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except OSError as exc:  # writing the output: a full disk, a closed pipe
        _silence_stdout()
        print(f"orthowatch: error: cannot write the output: {exc.strerror or exc}",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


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
