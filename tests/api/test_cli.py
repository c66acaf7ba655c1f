"""The ``orthowatch`` command line, run as ``python -m orthowatch`` in a subprocess."""

from __future__ import annotations

import json
import os
from fractions import Fraction
import subprocess
import sys
from pathlib import Path

import pytest

import orthowatch
from tests.support.version import PROJECT_VERSION

from tests.support.cli import assert_bad_input, closed, parse_json_output, run, write
from tests.support.shapes import NEITHER

U = [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]]
E_RIGHT = [[0, 0], [3, 0], [3, 1], [1, 1], [1, 2], [3, 2], [3, 3], [1, 3], [1, 4], [3, 4],
           [3, 5], [0, 5]]
C_RIGHT = [[0, 0], [3, 0], [3, 1], [1, 1], [1, 2], [3, 2], [3, 3], [0, 3]]
# Routes of U, worked out from docs/theory/paper-method.md: slabs [0,1]x[0,3], [1,2]x[0,1],
# [2,3]x[0,3] form one group with corridor [0, 1], so y_1 = M_1 = 1 and Pi = (0,1), (3,1).
#   "rect": left cut a = x_1 = 1 (hi_0 = 3 >= hi_1), right cut b = x_2 = 2 (hi_2 = 3 >= hi_1):
#           route (1,1), (2,1).
#   "axis": no trimming, route = Pi = (0,1), (3,1).
#   start (0,0) under "rect": attach point p = (0, 1) (column x_0 of group 1), at or before
#           A = (1,1), so the route is s, p, then Pi from p to B = (2,1): (0,0), (0,1), (2,1).
U_RECT = [[1, 1], [2, 1]]
U_AXIS = [[0, 1], [3, 1]]
U_RECT_FROM_ORIGIN = [[0, 0], [0, 1], [2, 1]]


def assert_matches_solve(obj: dict, polygon, **kw) -> None:
    """The CLI's JSON equals orthowatch.solve with the same options. Every polygon given here is
    monotone, so the default, algorithm="auto", runs "optimal"."""
    r = orthowatch.solve(polygon, **kw)
    assert obj["route"] == r.points.tolist()  # exact: integral values print as ints, others
    assert all(type(c) in (int, float) for p in obj["route"] for c in p)  # as round-trip floats
    assert obj["bends"] == r.bends and type(obj["bends"]) is int
    assert obj["length"] == r.length
    assert obj["visibility"] == r.visibility == kw.get("visibility", "rect")
    assert obj["algorithm"] == r.algorithm == kw.get("algorithm", "optimal")
    assert obj["solver"] == r.solver and obj["proven_optimal"] is r.proven_optimal
    assert obj["bends_lower_bound"] == r.bends_lower_bound


# ---------------------------------------------------------------------------------------------
# Successful runs
# ---------------------------------------------------------------------------------------------


def test_solve_json_vertices_file(tmp_path):
    path = write(tmp_path, "u.json", {"vertices": U})
    obj = parse_json_output(run("solve", path, "--json", "--algorithm", "paper", cwd=tmp_path))
    assert obj["route"] == U_RECT and obj["bends"] == 0 and obj["length"] == 1
    assert_matches_solve(obj, U, algorithm="paper")
    by_default = parse_json_output(run("solve", path, "--json", cwd=tmp_path))
    assert_matches_solve(by_default, U)  # "optimal": also 0 bends and length 1 here
    assert (by_default["bends"], by_default["length"]) == (0, 1)


@pytest.mark.parametrize("seed", range(4))
def test_solve_json_generated_polygons(tmp_path, seed):
    verts = orthowatch.generate(slabs=6 + seed, seed=seed).tolist()
    path = write(tmp_path, "g.json", {"vertices": verts})
    for vis in ("rect", "axis"):
        obj = parse_json_output(run("solve", path, "--json", "--visibility", vis))
        assert_matches_solve(obj, verts, visibility=vis)


def test_non_integral_coordinates_round_trip_exactly(tmp_path):
    verts = [[x * 0.1 + 1 / 3, y * 0.7 - 0.01] for x, y in U]
    path = write(tmp_path, "f.json", {"vertices": verts})
    obj = parse_json_output(run("solve", path, "--json"))
    assert_matches_solve(obj, verts)
    assert any(not float(c).is_integer() for p in obj["route"] for c in p)


@pytest.mark.parametrize("kind", ["polygon", "feature", "feature_with_properties"])
def test_geojson_files(tmp_path, kind):
    geometry = {"type": "Polygon", "coordinates": [closed(U)]}
    data = {
        "polygon": geometry,
        "feature": {"type": "Feature", "geometry": geometry},
        "feature_with_properties": {"type": "Feature", "properties": {"name": "hall"},
                                    "geometry": geometry, "id": 7},
    }[kind]
    path = write(tmp_path, "u.geojson", data)
    obj = parse_json_output(run("solve", path, "--json", "--algorithm", "paper"))
    assert obj["route"] == U_RECT
    assert_matches_solve(obj, data, algorithm="paper")
    assert_matches_solve(parse_json_output(run("solve", path, "--json")), data)


def test_stdin(tmp_path):
    paper = ("solve", "-", "--json", "--algorithm", "paper")
    obj = parse_json_output(run(*paper, stdin=json.dumps({"vertices": U})))
    assert obj["route"] == U_RECT
    geo = json.dumps({"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [closed(U)]}})
    assert parse_json_output(run(*paper, stdin=geo))["route"] == U_RECT


def test_visibility_axis(tmp_path):
    path = write(tmp_path, "u.json", {"vertices": U})
    obj = parse_json_output(run("solve", path, "--visibility", "axis", "--json", "--algorithm",
                                "paper"))
    assert obj["route"] == U_AXIS and obj["visibility"] == "axis" and obj["length"] == 3
    assert_matches_solve(obj, U, visibility="axis", algorithm="paper")
    explicit = parse_json_output(run("solve", path, "--visibility", "rect", "--json"))
    assert explicit == parse_json_output(run("solve", path, "--json"))


def test_orientation(tmp_path):
    # Z under "axis", the paper's method: 2 bends in the x frame, one vertical segment in the y
    # frame (auto's pick).
    z = [[0, 0], [2, 0], [2, 2], [3, 2], [3, 3], [1, 3], [1, 1], [0, 1]]
    path = write(tmp_path, "z.json", {"vertices": z})
    paper = ("--visibility", "axis", "--algorithm", "paper")
    auto = parse_json_output(run("solve", path, *paper, "--json"))
    assert auto["orientation"] == "y" and auto["route"] == [[2, 0], [2, 3]]
    assert auto == parse_json_output(run("solve", path, *paper, "--orientation", "auto",
                                         "--json"))
    x = parse_json_output(run("solve", path, *paper, "--orientation", "x", "--json"))
    assert x["orientation"] == "x" and x["bends"] == 2
    assert_matches_solve(x, z, visibility="axis", orientation="x", algorithm="paper")
    text = run("solve", path, *paper).stdout
    assert "y frame" in text
    bad = run("solve", path, "--orientation", "diagonal")
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("start", [(0, 0), (3, 3), (1.5, 1), (2, 2.5), (0, 1.25)])
def test_start(tmp_path, start):
    path = write(tmp_path, "u.json", {"vertices": U})
    for vis in ("rect", "axis"):
        obj = parse_json_output(run("solve", path, "--start", *start, "--visibility", vis, "--json"))
        assert obj["route"][0] == list(start)
        assert_matches_solve(obj, U, visibility=vis, start=start)


def test_start_worked_example(tmp_path):
    path = write(tmp_path, "u.json", {"vertices": U})
    obj = parse_json_output(run("solve", path, "--start", "0", "0", "--json", "--algorithm",
                                "paper"))
    assert obj["route"] == U_RECT_FROM_ORIGIN and obj["bends"] == 1 and obj["length"] == 3


def test_negative_start_coordinates(tmp_path):
    shifted = [[x - 5, y - 7] for x, y in U]
    path = write(tmp_path, "s.json", {"vertices": shifted})
    obj = parse_json_output(run("solve", path, "--start", "-5", "-7", "--json", "--algorithm",
                                "paper"))
    assert obj["route"] == [[x - 5, y - 7] for x, y in U_RECT_FROM_ORIGIN]


def test_human_summary(tmp_path):
    path = write(tmp_path, "u.json", {"vertices": U})
    proc = run("solve", path, "--start", "0", "0", "--algorithm", "paper")
    assert proc.returncode == 0 and proc.stderr == ""
    text = proc.stdout
    assert "paper algorithm" in text
    assert "bend" in text and "length" in text
    assert "1 bend (" in text and "1 bends" not in text and "length 3" in text
    assert "(0, 0) -> (0, 1) -> (2, 1)" in text
    with pytest.raises(json.JSONDecodeError):
        json.loads(text)


def test_the_default_algorithm_is_auto(tmp_path):
    """No --algorithm: "optimal" on a monotone polygon, the heuristic on a spiral (a path
    polygon monotone in neither direction); the output names the algorithm that ran."""
    u = write(tmp_path, "u.json", {"vertices": U})
    for args in ((), ("--algorithm", "auto")):
        obj = parse_json_output(run("solve", u, "--start", "0", "0", "--json", *args))
        assert obj["algorithm"] == "optimal"
        assert_matches_solve(obj, U, start=(0, 0))
        # From the wall corner (0, 0) one segment along the floor sees all of U (Theorem 3).
        assert obj["route"] == [[0, 0], [2, 0]] and obj["bends"] == 0
    assert "optimal algorithm" in run("solve", u).stdout
    spiral = orthowatch.generate(40, kind="spiral", seed=1).tolist()
    path = write(tmp_path, "spiral.json", {"vertices": spiral})
    obj = parse_json_output(run("solve", path, "--json"))
    assert obj["algorithm"] == "heuristic"
    assert obj["route"] == orthowatch.solve(spiral, algorithm="heuristic").points.tolist()
    assert obj["bends"] <= orthowatch.solve(spiral, algorithm="paper").bends
    refused = run("solve", path, "--algorithm", "optimal")  # 40 vertices: over the search's limit
    assert_bad_input(refused, "monotone in neither direction", "Theorem 11", "max_steps")


def test_version():
    proc = run("--version")
    assert proc.returncode == 0
    assert proc.stdout.strip() == f"orthowatch {orthowatch.__version__}"
    assert orthowatch.__version__ == PROJECT_VERSION  # the CMake project version, via the core
    from importlib.metadata import version

    assert version("orthowatch") == PROJECT_VERSION  # the wheel's metadata, read from CMake


def test_console_script_entry_point_is_the_same_main():
    from importlib.metadata import entry_points

    from orthowatch import cli

    (ep,) = [e for e in entry_points(group="console_scripts") if e.name == "orthowatch"]
    assert ep.value == "orthowatch.cli:main" and ep.load() is cli.main


# ---------------------------------------------------------------------------------------------
# Bad input: exit status 2, one line on stderr, no traceback, nothing on stdout
# ---------------------------------------------------------------------------------------------


BAD_FILES = {
    "malformed_json": ("{bad", ["not valid JSON"]),
    "truncated_json": ('{"vertices": [[0, 0], [1, 0]', ["not valid JSON"]),
    "empty_file": ("", ["not valid JSON"]),
    "json_list": (json.dumps(U), ["expected a JSON object"]),
    "json_string": ('"hello"', ["expected a JSON object"]),
    "json_number": ("42", ["expected a JSON object"]),
    "json_null": ("null", ["expected a JSON object"]),
    "unknown_object": (json.dumps({"points": U}), ["GeoJSON"]),
    "too_few": (json.dumps({"vertices": U[:3]}), ["at least 4"]),
    "diagonal": (json.dumps({"vertices": [[0, 0], [2, 0], [2, 2], [1, 3], [0, 2]]}),
                 ["not axis-parallel", "vertex 2"]),
    "self_intersection": (json.dumps({"vertices": [[0, 0], [2, 0], [2, 2], [4, 2], [4, 4],
                                                   [2, 4], [2, 2], [0, 2]]}), ["not simple"]),
    "spike": (json.dumps({"vertices": [[0, 0], [2, 0], [2, 1], [3, 1], [2, 1], [2, 2], [0, 2]]}),
              ["spike", "vertex 3"]),
    "nan": ('{"vertices": [[0, 0], [NaN, 0], [1, 1], [0, 1]]}', ["non-finite", "vertex 1"]),
    "infinity": ('{"vertices": [[0, 0], [1e400, 0], [1e400, 1], [0, 1]]}', ["non-finite"]),
    "touching_hole": (json.dumps({"type": "Polygon", "coordinates": [
        closed([[0, 0], [9, 0], [9, 9], [0, 9]]), closed([[2, 2], [9, 2], [9, 3], [2, 3]])]}),
        ["hole 1 (ring 1) meets the outer ring"]),
    "huge_integer": (json.dumps({"vertices": [[0, 0], [2**53 + 1, 0], [2**53 + 1, 1], [0, 1]]}),
                     ["exactly representable"]),
    "strings": (json.dumps({"vertices": [["a", "b"], [1, 0], [1, 1], [0, 1]]}), []),
    "ragged": (json.dumps({"vertices": [[0, 0], [1], [1, 1], [0, 1]]}), []),
    "feature_without_geometry": (json.dumps({"type": "Feature", "geometry": None}), ["geometry"]),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_file(tmp_path, case):
    text, words = BAD_FILES[case]
    path = write(tmp_path, "bad.json", text)
    assert_bad_input(run("solve", path, "--json"), *words)
    assert_bad_input(run("solve", "-", stdin=text), *words)  # and through stdin


def test_missing_file(tmp_path):
    missing = tmp_path / "nope.json"
    assert_bad_input(run("solve", missing, "--json"), "cannot read", "nope.json")


def test_directory_instead_of_file(tmp_path):
    assert_bad_input(run("solve", tmp_path), "cannot read")


def test_not_utf8(tmp_path):
    path = tmp_path / "bin.json"
    path.write_bytes(b"\xff\xfe\x00{")
    assert_bad_input(run("solve", path), "UTF-8")


@pytest.mark.parametrize(
    "start", [("0.5", "0.5"), ("10", "10"), ("1.5", "2")], ids=["interior", "outside", "notch"]
)
def test_start_not_on_boundary(tmp_path, start):
    """The paper's method takes boundary starts only; auto (here a monotone programme) takes any
    point of P."""
    path = write(tmp_path, "u.json", {"vertices": U})
    inside = start == ("0.5", "0.5")
    assert_bad_input(run("solve", path, "--start", *start, "--algorithm", "paper", "--json"),
                     "not on the boundary" if inside else "not in the polygon")
    if inside:
        obj = parse_json_output(run("solve", path, "--start", *start, "--json"))
        assert obj["route"][0] == [0.5, 0.5] and obj["algorithm"] == "optimal"
    else:
        assert_bad_input(run("solve", path, "--start", *start, "--json"), "not in the polygon")


def test_shape_errors_of_the_algorithm_that_needs_a_class(tmp_path):
    """Neither decomposition of NEITHER is a path and it is monotone in neither direction: the
    paper's method refuses it; "optimal" and auto solve it by the search over every route, and
    "optimal" stops at a step limit it is given (test_general_polygons.py)."""
    path = write(tmp_path, "neither.json", {"vertices": NEITHER})
    assert_bad_input(run("solve", path, "--algorithm", "paper"), "not a path polygon", "vertex 3")
    geojson = write(tmp_path, "neither.geojson",
                    {"type": "Polygon", "coordinates": [closed(NEITHER)]})
    assert_bad_input(run("solve", geojson, "--algorithm", "paper"), "not a path polygon")
    for args in ((), ("--algorithm", "optimal")):
        obj = parse_json_output(run("solve", path, "--json", *args))
        assert obj["algorithm"] == "optimal" and obj["proven_optimal"]
        assert obj["solver"] == "optimal::simple_polygon_search"
    assert_bad_input(run("solve", path, "--algorithm", "optimal", "--max-steps", "1"),
                     "Theorem 11", "max_steps")


@pytest.mark.parametrize("start", [("nan", "0"), ("0", "inf")], ids=["nan", "inf"])
def test_start_not_finite(tmp_path, start):
    path = write(tmp_path, "u.json", {"vertices": U})
    assert_bad_input(run("solve", path, "--start", *start), "non-finite")


@pytest.mark.parametrize(
    "args,words",
    [
        (["--visibility", "weak"], ["--visibility", "weak"]),
        (["--visibility", "RECT"], ["--visibility"]),
        (["--algorithm", "fast"], ["--algorithm"]),
        (["--start", "abc", "0"], ["--start"]),
        (["--start", "0"], ["--start"]),
        (["--bogus"], ["--bogus"]),
    ],
    ids=["visibility", "visibility_case", "algorithm", "start_not_number", "start_one", "bogus"],
)
def test_bad_options(tmp_path, args, words):
    path = write(tmp_path, "u.json", {"vertices": U})
    assert_bad_input(run("solve", path, *args), *words)


@pytest.mark.parametrize("args", [[], ["solve"], ["frobnicate", "x"]], ids=["none", "no_file", "cmd"])
def test_bad_command_line(args):
    assert_bad_input(run(*args))


def test_deeply_nested_json(tmp_path):
    path = write(tmp_path, "deep.json", "[" * 100_000 + "]" * 100_000)
    assert_bad_input(run("solve", path))


@pytest.mark.parametrize("coordinates", [5, {"a": 1}], ids=["number", "object"])
def test_geojson_coordinates_of_the_wrong_type(tmp_path, coordinates):
    path = write(tmp_path, "bad.geojson", {"type": "Polygon", "coordinates": coordinates})
    assert_bad_input(run("solve", path))


def test_help_goes_to_stdout():
    proc = run("solve", "--help")
    assert proc.returncode == 0 and "--visibility" in proc.stdout and proc.stderr == ""


def test_subprocess_runs_the_package_under_test(tmp_path):
    # The command line in the subprocess is the same installed package this process imports.
    proc = subprocess.run(
        [sys.executable, "-c", "import orthowatch, sys; print(orthowatch.__file__)"],
        capture_output=True, text=True, cwd=tmp_path, env={**os.environ}, timeout=60,
    )
    assert proc.returncode == 0
    assert Path(proc.stdout.strip()).resolve() == Path(orthowatch.__file__).resolve()


# ---------------------------------------------------------------------------------------------
# Hostile input and output (issue 23): one line on stderr and status 2, or valid JSON
# ---------------------------------------------------------------------------------------------

DBL_MAX = 1.7976931348623157e308


def test_a_length_beyond_the_largest_double_prints_exactly(tmp_path):
    """The square of side DBL_MAX under "axis" by the paper's method from (DBL_MAX/4, 0): the
    length 3/4 DBL_MAX + DBL_MAX overflows a double; JSON gets the exact integer, not
    Infinity."""
    path = write(tmp_path, "big.json", {"vertices": [[0, 0], [DBL_MAX, 0], [DBL_MAX, DBL_MAX],
                                                     [0, DBL_MAX]]})
    proc = run("solve", path, "--algorithm", "paper", "--visibility", "axis", "--start",
               repr(DBL_MAX / 4), "0", "--json")
    obj = json.loads(proc.stdout, parse_constant=lambda c: pytest.fail(f"not JSON: {c}"))
    route = [tuple(map(Fraction, p)) for p in obj["route"]]
    assert route[0] == (Fraction(DBL_MAX / 4), 0)
    exact = sum(abs(b[0] - a[0]) + abs(b[1] - a[1]) for a, b in zip(route, route[1:]))
    assert exact.denominator == 1 and exact > Fraction(DBL_MAX)
    assert obj["length"] == int(exact)


def test_an_area_beyond_the_largest_double_prints_as_an_exact_fraction(tmp_path):
    """A U from 0 to 1e200 with notch sides at 1.5 and 2.5, route [[0, 0]]: the uncovered area
    is not an integer and exceeds the largest double."""
    big = 1e200
    polygon = write(tmp_path, "u.json", {"vertices": [[0, 0], [big, 0], [big, big], [2.5, big],
                                                      [2.5, 1.5], [1.5, 1.5], [1.5, big],
                                                      [0, big]]})
    route = write(tmp_path, "r.json", {"route": [[0, 0]]})
    obj = json.loads(run("verify", polygon, route, "--json").stdout)
    exact = orthowatch.verify(json.loads(polygon.read_text())["vertices"], [(0, 0)])
    assert obj["covers"] is False and exact.uncovered_area.denominator != 1
    numerator, denominator = map(int, obj["uncovered_area"].split("/"))
    assert (numerator, denominator) == (exact.uncovered_area.numerator,
                                        exact.uncovered_area.denominator)


def test_an_integer_of_too_many_digits_is_one_line(tmp_path):
    path = write(tmp_path, "digits.json", '{"vertices": [[0, 0], [1%s, 0], [1, 1], [0, 1]]}'
                 % ("0" * 5000))
    assert_bad_input(run("solve", path), "digits")


def test_input_beyond_the_size_limit_is_refused_before_parsing(tmp_path):
    path = write(tmp_path, "u.json", {"vertices": U})
    assert_bad_input(run("solve", path, "--max-input-mb", "0.00001"), "input limit")
    assert_bad_input(run("solve", "-", "--max-input-mb", "1", stdin="[" * (2 << 20)),
                     "larger than the input limit of 1 MiB")
    if Path("/dev/zero").exists():
        assert_bad_input(run("solve", "/dev/zero", "--max-input-mb", "8"), "input limit")


def test_a_write_error_is_one_line(tmp_path):
    path = write(tmp_path, "u.json", {"vertices": U})
    with open("/dev/full", "w") as full:
        proc = subprocess.run([sys.executable, "-m", "orthowatch", "solve", str(path)],
                              stdout=full, stderr=subprocess.PIPE, text=True, timeout=120)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert proc.stderr.splitlines() == ["orthowatch: error: cannot write the output: No space "
                                        "left on device"]
