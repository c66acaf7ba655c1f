"""Hypothesis properties of the command line's file parsing on mutated files (issue 23).

``orthowatch solve FILE`` and ``orthowatch verify POLYGON_FILE ROUTE_FILE`` read polygon files
(JSON ``{"vertices", "holes"}``, GeoJSON, WKT, by extension or by content) and route files
(``{"route": ...}``, GeoJSON, WKT), and ``orthowatch solve map.yaml`` a ROS map_server YAML file
and its PGM (P5 8- and 16-bit, P2) or PNG image. Valid files of each kind are mutated at random
(truncated, bytes inserted or deleted, a number replaced by a huge integer or a non-finite
value, nested deeply, keys renamed, values of the wrong type, invalid UTF-8, a BOM, emptied;
YAML keys and values replaced, PGM headers and samples broken) and written to tmp_path.

The promise of docs/reference/hostile-inputs.md, checked on every file: the command exits with
status 0 and prints output that parses (and, for solve, a route that
``orthowatch.verify`` accepts on the polygon read back from the file independently: JSON by
``json``, WKT by ``orthowatch.polygon_from_wkt``, maps by ``orthowatch.read_map``; for verify,
the verdict ``orthowatch.verify`` gives), or with status 2 and exactly one line on stderr
starting "orthowatch:" and nothing on stdout. Never a traceback (any exception out of
``main`` fails the test), and status 1 only from ``verify --check`` on a route that does not
cover. The command line runs in-process (``orthowatch.cli.main``), not in a subprocess, so
that hundreds of files take seconds.

Settings are deterministic for CI (derandomize, no database); ORTHOWATCH_SWEEP=full runs 20
times the examples (tests/support/sweep.py). Each test asserts at the end that every kind of
outcome it is about happened, so it cannot pass vacuously. The defects these properties found
are kept as plain regression tests at the end (FOUND:), and their triggers are among the
strategies' values too.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import re
import struct
import zlib
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, List, Optional, Sequence, Tuple

import numpy as np
from hypothesis import HealthCheck, given, settings, strategies as st

import orthowatch
from orthowatch import cli
from tests.support.sweep import examples

Point = Tuple[float, float]


def fuzz(sample: int) -> Callable:
    # too_slow / data_too_large: a case is a whole file, built from several draws
    return settings(max_examples=examples(sample), deadline=None, database=None,
                    derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


def require(seen: Counter, *outcomes: str) -> None:
    """Each of these outcomes happened at least once: the property did not pass vacuously."""
    missing = [o for o in outcomes if not seen[o]]
    assert not missing, f"never seen: {missing}; seen: {dict(seen)}"


# ---------------------------------------------------------------------------------------------
# Running the command line in-process, and what it may print
# ---------------------------------------------------------------------------------------------


@dataclass
class Run:
    status: int
    stdout: str
    stderr: str


def run_cli(*argv: Any) -> Run:
    """``orthowatch ARGV`` in this process. SystemExit (argparse's --help) is a status; any
    other exception escapes and fails the test: the command line must never raise one."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = cli.main([str(a) for a in argv])
        except SystemExit as exit:
            status = exit.code if isinstance(exit.code, int) else 2
    return Run(status, out.getvalue(), err.getvalue())


def assert_one_line_error(run: Run) -> str:
    """Status 2, nothing on stdout, exactly one line on stderr starting "orthowatch:"."""
    assert run.status == 2, run
    assert run.stdout == "", run
    assert "Traceback" not in run.stderr, run.stderr
    lines = run.stderr.splitlines()
    assert len(lines) == 1 and run.stderr.endswith("\n"), run.stderr
    assert lines[0].startswith("orthowatch:"), lines[0]
    return lines[0]


def assert_status(run: Run, *, check: bool = False) -> str:
    """The outcome of a run, checked: "ok" (status 0, stderr empty), "not covered" (status 1,
    only from verify --check) or "error" (status 2, one line)."""
    assert "Traceback" not in run.stdout + run.stderr, run.stderr
    if run.status == 0:
        assert run.stderr == "" and run.stdout.endswith("\n"), run
        return "ok"
    if run.status == 1:
        assert check, run  # status 1 belongs to verify --check alone
        assert run.stderr == "", run
        return "not covered"
    assert_one_line_error(run)
    return "error"


def attempt(call: Callable, *args: Any, **kwargs: Any) -> Tuple[Any, Optional[Exception]]:
    """(result, None), or (None, the OrthowatchError raised); any other exception propagates."""
    try:
        return call(*args, **kwargs), None
    except orthowatch.OrthowatchError as error:
        return None, error


def route_from_output(fmt: str, stdout: str) -> List[Point]:
    """The route points in solve's output, parsed per format (every format parses)."""
    if fmt == "text":
        assert stdout.startswith("route (") and len(stdout.splitlines()) >= 2, stdout
        return [tuple(map(float, p.split(", "))) for p in re.findall(r"\(([^()]*, [^()]*)\)",
                                                                     stdout.splitlines()[1])]
    if fmt == "csv":
        rows = stdout.splitlines()
        assert rows[0] == "x,y,heading", rows
        return [(float(r.split(",")[0]), float(r.split(",")[1])) for r in rows[1:]]
    if fmt == "wkt":
        assert len(stdout.splitlines()) == 1
        return [tuple(p) for p in orthowatch.as_route_array(
            orthowatch.route_from_wkt(stdout)).tolist()]
    lines = stdout.splitlines()
    assert len(lines) == 1, stdout  # one JSON document on one line
    obj = json.loads(lines[0])
    if fmt == "geojson":
        geometry = [f for f in obj["features"] if f["properties"]["role"] == "route"][0]
        coords = geometry["geometry"]["coordinates"]
        return [tuple(coords)] if geometry["geometry"]["type"] == "Point" else [
            tuple(p) for p in coords]
    if fmt == "ros-path":
        return [(p["pose"]["position"]["x"], p["pose"]["position"]["y"]) for p in obj["poses"]]
    assert 0 <= obj["bends_lower_bound"] <= obj["bends"] or "clearance" in obj, obj
    return [tuple(p) for p in obj["route"]]


# ---------------------------------------------------------------------------------------------
# Valid files and their mutations
# ---------------------------------------------------------------------------------------------

U_SHAPE = [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]]
SQUARE = [[0, 0], [6, 0], [6, 6], [0, 6]]
PILLAR = [[2, 2], [2, 4], [4, 4], [4, 2]]
HALVES = [[0.5, 0], [3.25, 0], [3.25, 2.75], [1.5, 2.75], [1.5, 1.25], [0.5, 1.25]]
POLYGONS = {"U": ([U_SHAPE], "json"), "pillar": ([SQUARE, PILLAR], "json"),
            "halves": ([HALVES], "json"),
            "monotone": ([orthowatch.generate(slabs=5, seed=3).tolist()], "json")}


def closed(ring: Sequence) -> list:
    return [list(p) for p in ring] + [list(ring[0])]


def wkt_ring(ring: Sequence) -> str:
    return "(" + ", ".join(f"{x!r} {y!r}" for x, y in closed(ring)) + ")"


def polygon_documents(rings: List[list]) -> dict:
    """The same polygon in every file format the command line reads: name -> text."""
    outer, *holes = rings
    geometry = {"type": "Polygon", "coordinates": [closed(r) for r in rings]}
    return {
        "vertices": json.dumps({"vertices": outer, "holes": holes} if holes else
                               {"vertices": outer}),
        "geojson": json.dumps(geometry),
        "feature": json.dumps({"type": "Feature", "properties": {}, "geometry": geometry}),
        "collection": json.dumps({"type": "FeatureCollection", "features": [
            {"type": "Feature", "geometry": geometry}]}),
        "multipolygon": json.dumps({"type": "MultiPolygon",
                                    "coordinates": [geometry["coordinates"]]}),
        "wkt": "POLYGON (" + ", ".join(wkt_ring(r) for r in rings) + ")",
        "wkt multi": "MULTIPOLYGON ((" + ", ".join(wkt_ring(r) for r in rings) + "))",
    }


def route_documents(route: List[Point]) -> dict:
    """The same route in every route format: name -> text."""
    coords = [list(p) for p in route]
    geometry = ({"type": "Point", "coordinates": coords[0]} if len(coords) == 1 else
                {"type": "LineString", "coordinates": coords})
    points = ", ".join(f"{x!r} {y!r}" for x, y in route)
    return {
        "route": json.dumps({"route": coords}),
        "geojson": json.dumps(geometry),
        "feature": json.dumps({"type": "Feature", "properties": None, "geometry": geometry}),
        "wkt": f"POINT ({points})" if len(route) == 1 else f"LINESTRING ({points})",
    }


NUMBER = re.compile(rb"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
# What a number may be replaced by: beyond the doubles, not a double, not finite, odd forms.
NUMBER_REPLACEMENTS = [b"9" * 17, b"9" * 400, b"9" * 4301, b"1" + b"0" * 5000, b"1e400",
                       b"-1e400", b"9007199254740993", b"-0.0", b"5e-324", b"1e308", b"NaN",
                       b"Infinity", b"-Infinity", b"0.1", b"1_000", b"0x10", b"1e", b".5",
                       b"1.", b"+1", b"true", b"null", b'"1"', b"[]", b"{}"]
INSERTIONS = [b"{", b"}", b"[", b"]", b",", b":", b'"', b"\x00", b"\xff", b"\xc3\x28", b"-",
              b"e", b"1", b" ", b"\n", b"NaN", "\ufeff".encode(), b"#",
              b"(", b")", b"EMPTY", b"Z", b"\t"]


@st.composite
def mutated(draw, text: str) -> bytes:
    """The file's bytes: as written, changed in a way that keeps it valid, or mutated once
    or twice."""
    how = draw(st.sampled_from(["as written", "kept valid", "mutated", "mutated"]))
    if how == "kept valid":
        return draw(benign_change(text))
    data = text.encode("utf-8")
    for _ in range(draw(st.integers(1, 2)) if how == "mutated" else 0):
        data = draw(mutation(data))
    return data


@st.composite
def benign_change(draw, text: str) -> bytes:
    """The same document written differently: blank space around it, JSON indented with its
    keys sorted and GeoJSON's optional "bbox" added, or WKT in lower case over lines."""
    if text.startswith(("POLYGON", "MULTIPOLYGON", "LINESTRING", "POINT")):
        change = draw(st.sampled_from(["space", "lower", "lines"]))
        if change == "lower":
            return text.lower().encode()
        if change == "lines":
            return text.replace(", ", ",\n  ").encode()
        return f"\n  {text}\n\n".encode()
    document = json.loads(text)
    change = draw(st.sampled_from(["space", "indent", "bbox"]))
    if change == "bbox" and "type" in document:
        document["bbox"] = [0, 0, 1, 1]  # read and ignored, as GeoJSON's own member
    if change == "space":
        return f" \r\n\t{text}\n".encode()
    return json.dumps(document, indent=2, sort_keys=True).encode()


@st.composite
def mutation(draw, data: bytes) -> bytes:
    kind = draw(st.sampled_from(["truncate", "insert", "delete", "number", "number", "nest",
                                 "key", "type", "utf8", "bom", "empty", "whitespace"]))
    at = draw(st.integers(0, len(data)))
    if kind == "truncate":
        return data[:at]
    if kind == "insert":
        return data[:at] + draw(st.sampled_from(INSERTIONS)) + data[at:]
    if kind == "delete":
        return data[:at] + data[at + draw(st.integers(1, 8)):]
    if kind == "number":
        numbers = list(NUMBER.finditer(data))
        if numbers:
            m = draw(st.sampled_from(numbers))
            return data[:m.start()] + draw(st.sampled_from(NUMBER_REPLACEMENTS)) + data[m.end():]
        return data
    if kind == "nest":  # the whole document, or GeoJSON Features, nested deeply
        depth = draw(st.sampled_from([2, 9, 64, 3000]))  # 3000: past the recursion limit
        if draw(st.booleans()):
            return b"[" * depth + data + b"]" * depth
        return b'{"type": "Feature", "geometry": ' * depth + data + b"}" * depth
    if kind == "key":
        old = draw(st.sampled_from([b'"vertices"', b'"holes"', b'"route"', b'"type"',
                                    b'"coordinates"', b'"geometry"', b"POLYGON", b"LINESTRING"]))
        new = draw(st.sampled_from([b'"vertice"', b'"name"', b'"Vertices"', b'"holes"',
                                    b'"features"', b"POINT", b"polygon", b"MULTIPOINT"]))
        return data.replace(old, new, 1)
    if kind == "type":  # a value of the wrong type after a key
        value = draw(st.sampled_from([b'"x"', b"null", b"true", b"{}", b"[]", b"1", b"[[1]]"]))
        return re.sub(rb'(":\s*)', lambda m: m.group(1) + value + b", \"_\": ", data, count=1)
    if kind == "utf8":
        return data[:at] + draw(st.sampled_from([b"\xff", b"\xc3", b"\xed\xa0\x80",
                                                 b"\xf8\x88\x80\x80\x80"])) + data[at:]
    if kind == "bom":
        return b"\xef\xbb\xbf" + data
    if kind == "empty":
        return b""
    return b" \n\t " + data + b"\n\n"


def suffixes():
    # by extension, and by content for any other name
    return st.sampled_from([".json", ".geojson", ".wkt", "", ".txt"])


def suffix_for(document: str) -> st.SearchStrategy:
    wkt = document.startswith("wkt")
    return st.sampled_from([".wkt", "", ".txt"] if wkt else [".json", ".geojson", "", ".txt"]) | (
        suffixes())  # sometimes the wrong extension


def read_polygon_back(data: bytes, suffix: str) -> Any:
    """The polygon in a file the command line accepted, read independently of it: the JSON
    by json, WKT (by extension, else when it starts with a WKT keyword) by polygon_from_wkt."""
    text = data.decode("utf-8")
    if suffix == ".wkt" or (suffix not in (".json", ".geojson")
                            and re.match(r"\s*(POLYGON|MULTIPOLYGON)\b", text.lstrip("\ufeff"),
                                         re.IGNORECASE)):
        return orthowatch.polygon_from_wkt(text)
    return json.loads(text)


def read_route_back(data: bytes, suffix: str) -> Any:
    text = data.decode("utf-8")
    if suffix == ".wkt" or (suffix not in (".json", ".geojson")
                            and re.match(r"\s*(POINT|LINESTRING)\b", text.lstrip("\ufeff"),
                                         re.IGNORECASE)):
        return orthowatch.route_from_wkt(text)
    return json.loads(text)


# ---------------------------------------------------------------------------------------------
# solve FILE
# ---------------------------------------------------------------------------------------------

FORMATS = ("text", "json", "geojson", "csv", "wkt", "ros-path")


@st.composite
def solve_options(draw) -> Tuple[list, dict]:
    """(argv after FILE, the options as solve's keywords)."""
    visibility = draw(st.sampled_from(["rect", "axis"]))
    algorithm = draw(st.sampled_from(["auto", "paper", "heuristic", "optimal"]))
    fmt = draw(st.sampled_from(FORMATS))
    argv = ["--visibility", visibility, "--algorithm", algorithm, "--format", fmt]
    options: dict = {"visibility": visibility, "algorithm": algorithm, "format": fmt}
    if algorithm in ("auto", "optimal"):
        argv += ["--max-steps", "2000", "--time-limit", "0.5"]
    start = draw(st.sampled_from([None, None, (0.0, 0.0), (1.0, 0.0), (2.5, 0.5), (0.5, 0.5),
                                  (-1.0, 0.0), (math.nan, 0.0), (1e400, 0.0)]))
    if start is not None:
        argv += ["--start", repr(start[0]), repr(start[1])]
        options["start"] = start
    clearance = draw(st.sampled_from([None, None, None, 0.25, 0, -1.0]))
    if clearance is not None:
        argv += ["--clearance", repr(clearance), "--unseen", "report"]
        options["clearance"] = clearance
    limit = draw(st.sampled_from([None, "nan", "inf", "-1", "0", "1e-9", "1", "1e300", None]))
    if limit is not None:  # the input limit in MiB: every file here is far below 1
        argv += ["--max-input-mb", limit]
    return argv, options


@st.composite
def polygon_files(draw) -> Tuple[bytes, str]:
    rings, _ = POLYGONS[draw(st.sampled_from(sorted(POLYGONS)))]
    documents = polygon_documents(rings)
    name = draw(st.sampled_from(sorted(documents)))
    return draw(mutated(documents[name])), draw(suffix_for(name))


def check_solve_output(data: bytes, suffix: str, options: dict, stdout: str) -> None:
    """solve printed a route: it parses, starts at --start, and verify accepts it on the
    polygon read back from the file (with a clearance: the footprint stays inside, and it
    covers unless the json says what is unseen)."""
    route = route_from_output(options["format"], stdout)
    if "start" in options:
        assert route[0] == tuple(options["start"]), (route, options)
    polygon = read_polygon_back(data, suffix)
    clearance = options.get("clearance")
    coverage = orthowatch.verify(polygon, route, visibility=options["visibility"],
                                 clearance=clearance)
    if clearance is None:
        assert coverage.covers, (route, coverage.witness)
        bends = max(len(route) - 2, 0)
        assert bends >= orthowatch.bends_lower_bound(polygon, options.get("start"))
    else:
        assert coverage.keeps_clearance, coverage.clearance_violation
        if options["format"] == "json":
            assert coverage.covers == (json.loads(stdout)["unseen"] == [])


def test_solve_reads_mutated_polygon_files_or_says_why_in_one_line(tmp_path):
    seen: Counter = Counter()

    @fuzz(400)
    @given(file=polygon_files(), options=solve_options())
    def check(file, options):
        data, suffix = file
        argv, parsed = options
        path = tmp_path / f"plan{suffix}"
        path.write_bytes(data)
        run = run_cli("solve", path, *argv)
        outcome = assert_status(run)
        if outcome == "ok":
            check_solve_output(data, suffix, parsed, run.stdout)
            outcome = "ok " + ("valid" if data in VALID_FILES else "mutated")
        seen[outcome] += 1

    check()
    require(seen, "ok valid", "ok mutated", "error")


# The unmutated files: a mutation that keeps a file valid is fine, but the test must also
# have seen files that were changed and still read.
VALID_FILES = {text.encode() for rings, _ in POLYGONS.values()
               for text in polygon_documents(rings).values()}


def test_a_batch_of_mutated_files_prints_one_json_line_each(tmp_path):
    seen: Counter = Counter()

    @fuzz(60)
    @given(files=st.lists(polygon_files(), min_size=2, max_size=4))
    def check(files):
        paths = []
        for i, (data, suffix) in enumerate(files):
            path = tmp_path / f"plan{i}{suffix or '.txt'}"  # distinct stems, distinct results
            path.write_bytes(data)
            paths.append(path)
        run = run_cli("solve", *paths, "--max-steps", "2000")
        assert run.stderr == "" and run.status in (0, 2), run  # errors go into the lines
        lines = [json.loads(line) for line in run.stdout.splitlines()]
        assert [line["file"] for line in lines] == [str(p) for p in paths]
        failed = [line for line in lines if "error" in line]
        assert (run.status == 2) == bool(failed)
        for line in failed:
            assert "\n" not in line["error"] and line["error"], line
        for line, (data, suffix) in zip(lines, files):
            if "error" not in line:  # the route covers the polygon read back from the file
                polygon = read_polygon_back(data, suffix)
                assert orthowatch.verify(polygon, line["route"]).covers
        seen["some failed" if failed else "all solved"] += 1

    check()
    require(seen, "some failed", "all solved")


# ---------------------------------------------------------------------------------------------
# verify POLYGON_FILE ROUTE_FILE
# ---------------------------------------------------------------------------------------------


@st.composite
def routes_for(draw, rings: List[list]) -> List[Point]:
    """The solver's route, a prefix of it, one point, a walk that may leave P, a diagonal."""
    polygon = {"vertices": rings[0], "holes": rings[1:]}
    solved = [tuple(p) for p in orthowatch.solve(polygon, max_steps=2000).points.tolist()]
    kind = draw(st.sampled_from(["solved", "prefix", "point", "walk", "diagonal"]))
    if kind == "solved":
        return solved
    if kind == "prefix":
        return solved[:draw(st.integers(1, len(solved)))]
    if kind == "point":
        return [tuple(draw(st.sampled_from(rings[0])))]
    if kind == "diagonal":
        return [(0.0, 0.0), (1.0, 1.0)]
    route = [tuple(draw(st.sampled_from(rings[0])))]
    for _ in range(draw(st.integers(1, 4))):
        x, y = route[-1]
        step = draw(st.integers(-6, 6)) / 2
        route.append((x + step, y) if draw(st.booleans()) else (x, y + step))
    return route


@st.composite
def verify_cases(draw):
    rings, _ = POLYGONS[draw(st.sampled_from(sorted(POLYGONS)))]
    polygons = polygon_documents(rings)
    polygon_name = draw(st.sampled_from(sorted(polygons)))
    routes = route_documents(draw(routes_for(rings)))
    route_name = draw(st.sampled_from(sorted(routes)))
    mutate_polygon = draw(st.booleans())  # one of the two files is mutated
    polygon_data = (draw(mutated(polygons[polygon_name])) if mutate_polygon
                    else polygons[polygon_name].encode())
    route_data = (routes[route_name].encode() if mutate_polygon
                  else draw(mutated(routes[route_name])))
    route_suffix = draw(st.sampled_from([".wkt", "", ".txt"]) if route_name == "wkt"
                        else st.sampled_from([".json", ".geojson", ""]))
    return polygon_data, draw(suffix_for(polygon_name)), route_data, route_suffix


def test_verify_reads_mutated_polygon_and_route_files_or_says_why_in_one_line(tmp_path):
    seen: Counter = Counter()

    @fuzz(400)
    @given(case=verify_cases(), visibility=st.sampled_from(["rect", "axis"]),
           fmt=st.sampled_from(["text", "json", "geojson"]), check_flag=st.booleans(),
           clearance=st.sampled_from([None, None, 0.25]))
    def check(case, visibility, fmt, check_flag, clearance):
        polygon_data, polygon_suffix, route_data, route_suffix = case
        polygon_path = tmp_path / f"plan{polygon_suffix}"
        route_path = tmp_path / f"route{route_suffix or '.route'}"
        polygon_path.write_bytes(polygon_data)
        route_path.write_bytes(route_data)
        argv = ["verify", polygon_path, route_path, "--visibility", visibility, "--format", fmt]
        argv += ["--check"] if check_flag else []
        argv += ["--clearance", clearance] if clearance else []
        run = run_cli(*argv)
        outcome = assert_status(run, check=check_flag)
        if outcome != "error":  # the verdict is verify's on the files read back
            polygon = read_polygon_back(polygon_data, polygon_suffix)
            route = read_route_back(route_data, route_suffix)
            coverage = orthowatch.verify(polygon, route, visibility=visibility,
                                         clearance=clearance)
            good = coverage.covers and coverage.keeps_clearance is not False
            assert (outcome == "not covered") == (check_flag and not good), (outcome, coverage)
            if fmt == "json":
                printed = json.loads(run.stdout)
                assert printed["covers"] == coverage.covers
                assert printed.get("keeps_clearance") == coverage.keeps_clearance
            elif fmt == "geojson":
                assert json.loads(run.stdout)["type"] == "FeatureCollection"
            else:
                assert run.stdout.startswith("the route ")
            outcome += " covers" if coverage.covers else " does not cover"
        seen[outcome] += 1

    check()
    require(seen, "ok covers", "ok does not cover", "not covered does not cover", "error")


# ---------------------------------------------------------------------------------------------
# Maps: map_server YAML and PGM (or PNG) images
# ---------------------------------------------------------------------------------------------

FREE, OCCUPIED, UNKNOWN = 254, 0, 205  # map_saver's trinary values
YAML_KEYS = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh",
             "mode")
YAML_VALUES = ["0", "1", "-1", "0.0", "0.5", "1e-320", "1e308", "1e400", ".inf", "-.inf",
               ".nan", "null", "~", "", "'map.pgm'", '"map.pgm"', '"a\\b"', "[1, 2]",
               "[1, 2, 3]", "[a, b, c]", "[0, 0, 1e300]", "[0.0, 0.0, 0.5]", "[-1e20, 0, 0]",
               "true", "yes", "&a 1", "*a", "{a: 1}", "|", ">", "- 1", "trinary", "scale",
               "raw", "ternary", "0x10", "1_0", "nope.pgm", "/", ".", "map.yaml",
               "map.pgm # a comment", "'unterminated", "[1, 2", "\t1", "0.65", "0.196",
               "map.pgm\x00", "'a\x00b'", "/dev/null"]


@st.composite
def map_pixels(draw) -> np.ndarray:
    """A small image of free, occupied and unknown pixels (and any other gray level)."""
    rows, columns = draw(st.integers(1, 7)), draw(st.integers(1, 7))
    level = st.sampled_from([FREE] * 5 + [OCCUPIED, UNKNOWN]) | st.integers(0, 255)
    values = draw(st.lists(level, min_size=rows * columns, max_size=rows * columns))
    return np.array(values, dtype=np.int64).reshape(rows, columns)


def pgm(pixels: np.ndarray, kind: str) -> bytes:
    rows, columns = pixels.shape
    if kind == "P2":
        body = "\n".join(" ".join(map(str, row)) for row in pixels.tolist())
        return f"P2\n# written by the fuzz test\n{columns} {rows}\n255\n{body}\n".encode()
    if kind == "P5 16-bit":
        return f"P5 {columns} {rows} 65535\n".encode() + (pixels * 257).astype(">u2").tobytes()
    return f"P5\n{columns} {rows}\n255\n".encode() + pixels.astype(np.uint8).tobytes()


def png(pixels: np.ndarray) -> bytes:
    """An 8-bit gray PNG written by hand (zlib and the chunk layout), so that it does not
    depend on Pillow's writer."""
    def chunk(kind: bytes, body: bytes) -> bytes:
        return (struct.pack(">I", len(body)) + kind + body
                + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    rows, columns = pixels.shape
    raw = b"".join(b"\x00" + bytes(row) for row in pixels.astype(np.uint8).tolist())
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", columns, rows, 8, 0,
                                                              0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


@st.composite
def image_files(draw, damaged: bool) -> Tuple[bytes, str]:
    """(bytes, name): a PGM (P5 8- or 16-bit, P2) or PNG map image; damaged, with a broken
    header, broken samples, missing or extra bytes, or not an image at all."""
    pixels = draw(map_pixels())
    kind = draw(st.sampled_from(["P5", "P5", "P2", "P5 16-bit", "PNG"]))
    data = png(pixels) if kind == "PNG" else pgm(pixels, kind)
    name = "map.png" if kind == "PNG" else "map.pgm"
    damage = draw(st.sampled_from(["header", "truncate", "append", "magic", "sample",
                                   "garbage", "empty"])) if damaged else "none"
    if damage == "header":  # width, height or maxval replaced
        fields = list(re.finditer(rb"\d+", data[:24]))
        if fields:
            m = draw(st.sampled_from(fields))
            token = draw(st.sampled_from([b"0", b"1", b"-1", b"abc", b"65536", b"256", b"",
                                          b"99999999999999999999", b"3 3", b"#"]))
            data = data[:m.start()] + token + data[m.end():]
    elif damage == "truncate":
        data = data[:draw(st.integers(0, len(data) - 1))]
    elif damage == "append":
        data += draw(st.sampled_from([b"\x00", b"\n", b" 7", b"junk", b"\xff" * 9]))
    elif damage == "magic":
        data = draw(st.sampled_from([b"P6", b"P3", b"P7", b"PX", b"GIF89a", b"\x89P"])) + data[2:]
    elif damage == "sample" and kind == "P2":
        samples = list(re.finditer(rb"\d+", data))[4:]
        if samples:
            m = draw(st.sampled_from(samples))
            token = draw(st.sampled_from([b"-1", b"256", b"1e3", b"x", b"99999999", b"\xd9\xa3"]))
            data = data[:m.start()] + token + data[m.end():]
    elif damage == "garbage":
        data = draw(st.binary(min_size=1, max_size=40))
    elif damage == "empty":
        data = b""
    return data, name


def yaml_lines(image: str, mode: Optional[str], block_origin: bool) -> List[str]:
    origin = ["origin:", "- -1.0", "- 2.0", "- 0.0"] if block_origin else [
        "origin: [-1.0, 2.0, 0.0]"]
    lines = [f"image: {image}", "resolution: 0.5", *origin, "negate: 0",
             "occupied_thresh: 0.65", "free_thresh: 0.196"]
    return lines + ([f"mode: {mode}"] if mode else [])


@st.composite
def yaml_files(draw, image: str, damaged: bool) -> bytes:
    """A map_server YAML file naming the image (its origin as a flow or a block list, CRLF
    or LF); damaged, with a key or value replaced, a line dropped, repeated or indented, a
    comment, a document marker, a tab, a BOM or bad bytes."""
    lines = yaml_lines(image, draw(st.sampled_from([None, "trinary", "scale", "raw"])),
                       draw(st.booleans()))
    for _ in range(draw(st.integers(1, 2)) if damaged else 0):
        k = draw(st.integers(0, len(lines) - 1))
        change = draw(st.sampled_from(["value", "value", "key", "drop", "repeat", "indent",
                                       "comment", "marker", "tab"]))
        key = lines[k].split(":")[0]
        if change == "value" and ":" in lines[k]:
            lines[k] = f"{key}: {draw(st.sampled_from(YAML_VALUES))}"
        elif change == "key" and ":" in lines[k]:
            new_key = draw(st.sampled_from(YAML_KEYS + ("occupied_threshold", "Image", "- x")))
            lines[k] = new_key + lines[k][len(key):]
        elif change == "drop":
            del lines[k]
        elif change == "repeat":
            lines.insert(k, lines[k])
        elif change == "indent":
            lines[k] = "  " + lines[k]
        elif change == "comment":
            lines.insert(k, "# a comment")
            lines[k + 1] += "  # and another"
        elif change == "marker":
            lines.insert(k, draw(st.sampled_from(["---", "...", "%YAML 1.2", "--- !map"])))
        elif change == "tab":
            lines[k] = lines[k].replace(" ", "\t", 1)
        if not lines:
            break
    ending = draw(st.sampled_from(["\n", "\n", "\r\n"]))
    data = (ending.join(lines) + ending).encode()
    extra = draw(st.sampled_from(["none", "bom", "bad utf-8", "empty", "spaces", "none"]
                                 if damaged else ["none"]))
    if extra == "bom":
        data = b"\xef\xbb\xbf" + data
    elif extra == "bad utf-8":
        data = data.replace(b"resolution", b"resol\xffution", 1)
    elif extra == "empty":
        data = b""
    elif extra == "spaces":
        data = b" \n\n  \n"
    return data


@st.composite
def map_files(draw) -> Tuple[bytes, bytes, str]:
    """(YAML bytes, image bytes, image name): the YAML damaged, or the image, or neither."""
    damaged = draw(st.sampled_from(["neither", "yaml", "image", "neither"]))
    image, name = draw(image_files(damaged == "image"))
    return draw(yaml_files(name, damaged == "yaml")), image, name


@st.composite
def map_options(draw) -> Tuple[list, dict]:
    """(argv after map.yaml, read_map's keywords and solve's)."""
    argv, read, solve = ["--max-steps", "2000"], {}, {"max_steps": 2000}
    start = draw(st.sampled_from([None, (-0.5, 2.5), (0.0, 3.0), (100.0, 100.0), None]))
    if start is not None:
        argv += ["--start", repr(start[0]), repr(start[1])]
        read["start"], solve["start"] = start, start
    if draw(st.integers(0, 3)) == 0:
        argv += ["--align", "auto"]
        read["align"] = "auto"
    # (refusing values in the middle: Hypothesis draws the ends of a list more often)
    simplify = draw(st.sampled_from([None] * 3 + [0.5, 1e-9, 0.0] + [None] * 3))
    if simplify is not None:
        argv += ["--simplify", repr(simplify)]
        read["simplify"] = simplify
    area = draw(st.sampled_from([0.0] * 3 + [0.25, -1.0] + [0.0] * 3))
    argv += ["--min-free-area", repr(area)]
    read["min_free_area"] = area
    if draw(st.integers(0, 3)) == 0:
        argv += ["--clearance", "0.25", "--unseen", "report"]
        solve.update(clearance=0.25, unseen="report")
    return argv, {"read": read, "solve": solve}


def test_solve_reads_mutated_map_files_or_says_why_in_one_line(tmp_path):
    seen: Counter = Counter()

    @fuzz(350)
    @given(files=map_files(), options=map_options())
    def check(files, options):
        yaml_data, image_data, image_name = files
        argv, keywords = options
        (tmp_path / "map.yaml").write_bytes(yaml_data)
        (tmp_path / image_name).write_bytes(image_data)
        run = run_cli("solve", tmp_path / "map.yaml", "--json", *argv)
        outcome = assert_status(run)
        # The command line and the Python API read the map alike.
        plan, error = attempt(orthowatch.read_map, tmp_path / "map.yaml", **keywords["read"])
        if error is not None:
            assert outcome == "error", (error, run)
            seen["refused map"] += 1
            return
        if plan.angle != 0:  # printed in the map's (turned) frame: rounded, so only parsed
            if outcome == "ok":
                assert "angle" in json.loads(run.stdout), run.stdout
            seen[f"{outcome} turned"] += 1
            return
        route, solve_error = attempt(orthowatch.solve, plan, **keywords["solve"])
        assert (outcome == "error") == (solve_error is not None), (run, solve_error)
        if outcome == "ok":  # the same route, and it covers (or says what stays unseen)
            printed = json.loads(run.stdout)
            assert printed["route"] == route.points.tolist()
            coverage = orthowatch.verify(plan, printed["route"],
                                         clearance=keywords["solve"].get("clearance"))
            assert coverage.covers == (printed.get("unseen", []) == [])
        seen[outcome] += 1

    check()
    require(seen, "ok", "refused map", "error")


def test_verify_reads_mutated_map_files_or_says_why_in_one_line(tmp_path):
    seen: Counter = Counter()

    @fuzz(150)
    @given(files=map_files(), point=st.sampled_from([(-0.5, 2.5), (0.0, 3.0), (-0.75, 2.25),
                                                     (50.0, 0.0)]),
           check_flag=st.booleans())
    def check(files, point, check_flag):
        yaml_data, image_data, image_name = files
        (tmp_path / "map.yaml").write_bytes(yaml_data)
        (tmp_path / image_name).write_bytes(image_data)
        (tmp_path / "route.json").write_text(json.dumps({"route": [list(point)]}))
        argv = ["verify", tmp_path / "map.yaml", tmp_path / "route.json", "--json"]
        run = run_cli(*argv, *(["--check"] if check_flag else []))
        outcome = assert_status(run, check=check_flag)
        if outcome != "error":  # the verdict of verify on the piece that holds the route
            plan = orthowatch.read_map(tmp_path / "map.yaml", start=point)
            assert json.loads(run.stdout)["covers"] == orthowatch.verify(plan, [point]).covers
        seen[outcome] += 1

    check()
    require(seen, "ok", "error")


# ---------------------------------------------------------------------------------------------
# FOUND: defects these properties found, each fixed and kept as a plain regression test
# ---------------------------------------------------------------------------------------------


def write_map(folder: Path, image_line: str) -> Path:
    (folder / "map.pgm").write_bytes(b"P5 3 3 255\n" + bytes([FREE] * 9))
    path = folder / "map.yaml"
    path.write_text("\n".join([image_line, *yaml_lines("map.pgm", None, False)[1:]]) + "\n")
    return path


def test_found_a_nul_byte_in_the_image_name_is_one_line(tmp_path):
    # FOUND: a YAML map whose image name held a NUL byte ("image: map.pgm\x00", or quoted
    # "image: 'a\x00b'") made `orthowatch solve map.yaml` (and verify, and read_map) raise
    # ValueError: embedded null byte, from Path.read_bytes in _map_yaml._read_bytes, which
    # caught OSError only: a traceback and status 1.
    path = write_map(tmp_path, "image: map.pgm\x00")
    assert_one_line_error(run_cli("solve", path))


def test_found_map_files_are_held_to_the_input_limit(tmp_path):
    # FOUND: the YAML file and the image of a map were read whole, with no limit:
    # --max-input-mb was not applied to them (_map_yaml._read_bytes was Path.read_bytes), and
    # `image: /dev/zero` read until memory ran out (under ulimit -v 1500000: MemoryError, a
    # traceback, status 1), as polygon files did before issue 23. Here, cheaply: a 2 MiB YAML
    # file (comments) with --max-input-mb 1 was solved instead of refused.
    path = write_map(tmp_path, "image: map.pgm")
    path.write_text(path.read_text() + ("# " + "x" * 1000 + "\n") * 2100)
    line = assert_one_line_error(run_cli("solve", path, "--max-input-mb", "1"))
    assert "input limit" in line


def test_found_a_non_finite_input_limit_is_one_line(tmp_path):
    # FOUND: `orthowatch solve plan.json --max-input-mb nan` raised ValueError (cannot convert
    # float NaN to integer) and `--max-input-mb inf` OverflowError, from int(limit_mb * 2**20)
    # in cli._read_text, outside its try: tracebacks, status 1.
    path = tmp_path / "plan.json"
    path.write_text(json.dumps({"vertices": U_SHAPE}))
    for limit in ("nan", "inf"):
        assert_one_line_error(run_cli("solve", path, "--max-input-mb", limit))
