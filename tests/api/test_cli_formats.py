"""The command line's formats, pictures, exit statuses, help and batches (issue 22): ``solve
--format json|geojson|csv|wkt|ros-path``, ``verify --format json|geojson``, ``--svg``,
``verify --check``, WKT input, usage lines, counts with their nouns, ``solve FILE... --out``."""

from __future__ import annotations

import json
import math
import os
import pty
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import pytest

import orthowatch
from tests.support.cli import assert_bad_input, closed, parse_json_output, run, write

U = [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]]
U_WKT = "POLYGON ((0 0, 3 0, 3 3, 2 3, 2 1, 1 1, 1 3, 0 3, 0 0))"
PILLARED = {"vertices": [[0, 0], [9, 0], [9, 9], [0, 9]],
            "holes": [[[3, 3], [6, 3], [6, 6], [3, 6]]]}
# From (0, 0) the paper's method goes (0, 0) (0, 1) (2, 1): one bend (test_cli.py).
FROM_ORIGIN = ("--start", "0", "0", "--algorithm", "paper")
SVG = "{http://www.w3.org/2000/svg}"


def _one_line_json(proc):
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    lines = proc.stdout.splitlines()
    assert len(lines) == 1, proc.stdout
    return json.loads(lines[0])


@pytest.fixture
def u_file(tmp_path):
    return write(tmp_path, "u.json", {"vertices": U})


# ---------------------------------------------------------------------------------------------
# solve --format
# ---------------------------------------------------------------------------------------------


def test_format_json_is_the_json_flag(u_file):
    by_flag = parse_json_output(run("solve", u_file, *FROM_ORIGIN, "--json"))
    by_format = parse_json_output(run("solve", u_file, *FROM_ORIGIN, "--format", "json"))
    both = parse_json_output(run("solve", u_file, *FROM_ORIGIN, "--json", "--format", "json"))
    assert by_flag == by_format == both
    assert by_flag["route"] == [[0, 0], [0, 1], [2, 1]]
    assert_bad_input(run("solve", u_file, "--json", "--format", "csv"), "--json", "csv")


def test_format_geojson(u_file):
    collection = _one_line_json(run("solve", u_file, *FROM_ORIGIN, "--format", "geojson"))
    assert collection == orthowatch.to_geojson(U, orthowatch.solve(U, start=(0, 0),
                                                                    algorithm="paper"))
    polygon, route = collection["features"]
    assert route["geometry"] == {"type": "LineString", "coordinates": [[0, 0], [0, 1], [2, 1]]}
    assert route["properties"]["bends"] == 1 and route["properties"]["length"] == 3
    # The polygon feature is a polygon file as it is, and solving it gives the same route.
    again = write(u_file.parent, "again.geojson", polygon)
    assert parse_json_output(run("solve", again, *FROM_ORIGIN, "--json"))["route"] == \
        route["geometry"]["coordinates"]


def test_format_csv(u_file):
    proc = run("solve", u_file, *FROM_ORIGIN, "--format", "csv")
    assert proc.returncode == 0 and proc.stderr == ""
    assert proc.stdout == f"x,y,heading\n0,0,{math.pi / 2!r}\n0,1,0\n2,1,0\n"


def test_format_wkt_round_trips_through_verify(u_file, tmp_path):
    proc = run("solve", u_file, *FROM_ORIGIN, "--format", "wkt")
    assert proc.returncode == 0 and proc.stdout == "LINESTRING (0 0, 0 1, 2 1)\n"
    route = write(tmp_path, "route.wkt", proc.stdout)
    polygon = write(tmp_path, "u.wkt", U_WKT)
    assert _one_line_json(run("verify", polygon, route, "--json"))["covers"] is True


def test_format_wkt_of_a_one_point_route(tmp_path):
    square = write(tmp_path, "square.json", {"vertices": [[0, 0], [2, 0], [2, 2], [0, 2]]})
    proc = run("solve", square, "--start", "0.5", "0.5", "--format", "wkt")
    assert proc.stdout == "POINT (0.5 0.5)\n"


def test_format_ros_path_and_frame_id(u_file):
    path = _one_line_json(run("solve", u_file, *FROM_ORIGIN, "--format", "ros-path"))
    assert path["header"] == {"frame_id": "map"}
    assert [p["header"] for p in path["poses"]] == [{"frame_id": "map"}] * 3
    positions = [[p["pose"]["position"][k] for k in "xyz"] for p in path["poses"]]
    assert positions == [[0, 0, 0], [0, 1, 0], [2, 1, 0]]
    yaws = [2 * math.atan2(p["pose"]["orientation"]["z"], p["pose"]["orientation"]["w"])
            for p in path["poses"]]
    assert yaws == pytest.approx([math.pi / 2, 0, 0], abs=1e-15)
    odom = _one_line_json(run("solve", u_file, "--format", "ros-path", "--frame-id", "odom"))
    assert odom["header"]["frame_id"] == "odom"
    assert {p["header"]["frame_id"] for p in odom["poses"]} == {"odom"}
    assert_bad_input(run("solve", u_file, "--frame-id", "odom"), "--frame-id", "ros-path")
    assert_bad_input(run("solve", u_file, "--format", "xml"), "--format", "xml")


def test_non_integral_coordinates_are_exact_in_every_format(tmp_path):
    verts = [[x * 0.1 + 1 / 3, y * 0.7 - 0.01] for x, y in U]
    path = write(tmp_path, "f.json", {"vertices": verts})
    exact = orthowatch.solve(verts).points.tolist()
    assert any(not float(c).is_integer() for p in exact for c in p)
    geo = _one_line_json(run("solve", path, "--format", "geojson"))
    assert geo["features"][1]["geometry"]["coordinates"] == exact
    csv = run("solve", path, "--format", "csv").stdout.splitlines()[1:]
    assert [[float(v) for v in line.split(",")[:2]] for line in csv] == exact
    wkt = run("solve", path, "--format", "wkt").stdout
    assert orthowatch.route_from_wkt(wkt)["coordinates"] == [tuple(p) for p in exact]
    ros = _one_line_json(run("solve", path, "--format", "ros-path"))
    assert [[p["pose"]["position"]["x"], p["pose"]["position"]["y"]] for p in ros["poses"]] \
        == exact


# ---------------------------------------------------------------------------------------------
# WKT polygon files
# ---------------------------------------------------------------------------------------------


def test_wkt_polygon_files_by_extension_and_by_content(tmp_path, u_file):
    expected = parse_json_output(run("solve", u_file, "--json"))
    for name in ("u.wkt", "u.txt", "u"):
        path = write(tmp_path, name, U_WKT + "\n")
        assert parse_json_output(run("solve", path, "--json")) == expected
    assert parse_json_output(run("solve", "-", "--json", stdin=U_WKT)) == expected
    holed = write(tmp_path, "holed.wkt", orthowatch.polygon_to_wkt(PILLARED))
    assert parse_json_output(run("solve", holed, "--json")) == \
        parse_json_output(run("solve", write(tmp_path, "holed.json", PILLARED), "--json"))
    multi = write(tmp_path, "m.wkt", "MULTIPOLYGON (((0 0, 3 0, 3 3, 2 3, 2 1, 1 1, 1 3, 0 3, "
                                     "0 0)))")
    assert parse_json_output(run("solve", multi, "--json")) == expected


@pytest.mark.parametrize("text, words", [
    ("POLYGON ((0 0, 3 0, 3 3, 0 3))", ["bad.wkt", "ring 0 is not closed", "line 1"]),
    ("POLYGON ((0 0, 3 0, 3 3, 0 3, 0 0)", ["bad.wkt", "expected ')'"]),
    ("LINESTRING (0 0, 1 0)", ["expected POLYGON or MULTIPOLYGON"]),
    ("MULTIPOLYGON (((0 0, 1 0, 1 1, 0 1, 0 0)), ((5 5, 6 5, 6 6, 5 6, 5 5)))", ["2 pieces"]),
    ("POLYGON ((0 0, 2 0, 2 2, 1 3, 0 2, 0 0))", ["not axis-parallel"]),
    ('{"vertices": []}', ["bad.wkt", "expected a WKT keyword", "column 1"]),  # by extension
])
def test_bad_wkt_polygon_files(tmp_path, text, words):
    assert_bad_input(run("solve", write(tmp_path, "bad.wkt", text)), *words)


def test_a_json_file_is_read_as_json_even_with_wkt_inside(tmp_path):
    assert_bad_input(run("solve", write(tmp_path, "u.json", U_WKT)), "not valid JSON")


# ---------------------------------------------------------------------------------------------
# verify: --format, --check, --svg
# ---------------------------------------------------------------------------------------------


@pytest.fixture
def pillared(tmp_path):
    polygon = write(tmp_path, "p.json", PILLARED)
    corner = write(tmp_path, "corner.json", {"route": [[0, 0]]})
    around = write(tmp_path, "around.json", run("solve", polygon, "--json").stdout)
    return polygon, corner, around


def test_verify_check_exit_statuses(pillared, tmp_path):
    polygon, corner, around = pillared
    assert run("verify", polygon, around, "--check").returncode == 0
    not_covering = run("verify", polygon, corner, "--check")
    assert not_covering.returncode == 1 and not_covering.stderr == ""
    assert "does NOT cover" in not_covering.stdout
    assert run("verify", polygon, corner).returncode == 0  # without --check: an answer
    assert run("verify", polygon, corner, "--check", "--json").returncode == 1
    outside = write(tmp_path, "outside.json", {"route": [[20, 20]]})
    assert_bad_input(run("verify", polygon, outside, "--check"), "leaves the polygon")


def test_verify_format_geojson(pillared):
    polygon, corner, _ = pillared
    collection = _one_line_json(run("verify", polygon, corner, "--format", "geojson"))
    coverage = orthowatch.verify(PILLARED, [(0, 0)])
    assert collection == json.loads(json.dumps(orthowatch.to_geojson(PILLARED, [(0, 0)],
                                                                     coverage)))
    roles = [f["properties"]["role"] for f in collection["features"]]
    assert roles[:2] == ["polygon", "route"] and roles[-1] == "witness"
    assert roles.count("uncovered") == len(coverage.uncovered)
    assert collection["features"][0]["properties"]["covers"] is False
    assert _one_line_json(run("verify", polygon, corner, "--format", "json")) == \
        _one_line_json(run("verify", polygon, corner, "--json"))
    assert_bad_input(run("verify", polygon, corner, "--format", "csv"), "--format", "csv")


def _svg_points(path):
    root = ET.parse(path).getroot()
    by_class = {}
    for element in root.iter():
        by_class.setdefault(element.get("class"), []).append(element)
    return root, by_class


def test_verify_svg_draws_the_unseen_region(pillared, tmp_path):
    polygon, corner, _ = pillared
    picture = tmp_path / "unseen.svg"
    proc = run("verify", polygon, corner, "--svg", picture)
    assert proc.returncode == 0 and "does NOT cover" in proc.stdout
    _, by_class = _svg_points(picture)
    coverage = orthowatch.verify(PILLARED, [(0, 0)])
    drawn = {tuple(p) for e in by_class["uncovered"] for r in json.loads(e.get("data-rings"))
             for p in r}
    assert drawn == {tuple(p) for piece in coverage.uncovered for r in piece["coordinates"]
                     for p in r}
    assert json.loads(by_class["route"][0].get("data-points")) == [[0.0, 0.0]]


def test_solve_svg(u_file, tmp_path):
    picture = tmp_path / "route.svg"
    proc = run("solve", u_file, *FROM_ORIGIN, "--json", "--svg", picture)
    route = parse_json_output(proc)["route"]
    _, by_class = _svg_points(picture)
    assert json.loads(by_class["route"][0].get("data-points")) == route
    assert len(by_class["bend"]) == 1 and len(by_class["start"]) == len(by_class["end"]) == 1
    assert "uncovered" not in by_class
    assert_bad_input(run("solve", u_file, "--svg", tmp_path / "no" / "such" / "dir.svg"),
                     "cannot write", "dir.svg")


# ---------------------------------------------------------------------------------------------
# Human-readable counts, help and usage lines
# ---------------------------------------------------------------------------------------------


def test_counts_agree_with_their_nouns(tmp_path, u_file, pillared):
    one = run("solve", u_file, *FROM_ORIGIN).stdout
    assert "1 bend (" in one and "3 points" in one and "1 bends" not in one
    none = run("solve", u_file).stdout
    assert "0 bends" in none and "2 points" in none
    square = write(tmp_path, "sq.json", {"vertices": [[0, 0], [2, 0], [2, 2], [0, 2]]})
    single = run("solve", square, "--start", "1", "1").stdout
    assert "1 point\n" in single and "0 bends" in single
    spiral = write(tmp_path, "s.json",
                   {"vertices": orthowatch.generate(30, kind="spiral", seed=2).tolist()})
    many = run("solve", spiral).stdout
    bends = orthowatch.solve(orthowatch.generate(30, kind="spiral", seed=2)).bends
    assert bends >= 2 and f"{bends} bends" in many
    polygon, corner, _ = pillared
    text = run("verify", polygon, corner).stdout
    pieces = len(orthowatch.verify(PILLARED, [(0, 0)]).uncovered)
    assert f"{pieces} uncovered piece{'s' if pieces != 1 else ''}," in text
    u_polygon = write(tmp_path, "u2.json", {"vertices": U})
    left_arm = write(tmp_path, "left.json", {"route": [[0, 0], [0, 3]]})
    assert "1 uncovered piece," in run("verify", u_polygon, left_arm, "--visibility",
                                       "axis").stdout


@pytest.mark.parametrize("command", ["solve", "verify", "solvers"])
def test_every_option_has_help_with_its_default(command):
    proc = run(command, "--help")
    assert proc.returncode == 0
    options = re.findall(r"^  (--[a-z-]+)(.*?)(?=^  -|\Z)", proc.stdout, re.M | re.S)
    assert len(options) >= (1 if command == "solvers" else 5)
    for name, text in options:
        words = " ".join(text.split())
        if name in ("--help", "--json"):
            continue
        assert "(default: " in words, (name, words)
    assert "%(default)" not in proc.stdout


def test_defaults_in_the_help_are_the_real_ones():
    text = " ".join(run("solve", "--help").stdout.split())
    assert "(default: rect)" in text and "(default: auto)" in text
    assert "(default: map)" in text and "(default: 256)" in text


@pytest.mark.parametrize("args, words", [
    (["solve"], ["the following arguments are required: FILE",
                 "usage: orthowatch solve FILE [FILE ...]"]),
    (["verify", "p.json"], ["required: ROUTE_FILE", "usage: orthowatch verify POLYGON_FILE "
                            "ROUTE_FILE"]),
    (["verify"], ["required: POLYGON_FILE, ROUTE_FILE"]),
    ([], ["required: command", "usage: orthowatch {solve,verify,solvers}"]),
    (["solve", "x.json", "--bogus"], ["unrecognized arguments: --bogus",
                                      "usage: orthowatch solve"]),
    (["solvers", "--bogus"], ["usage: orthowatch solvers [--markdown]"]),
    (["solve", "x.json", "--visibility", "weak"], ["--visibility", "weak",
                                                   "usage: orthowatch solve"]),
])
def test_a_bad_command_line_prints_one_usage_line(args, words):
    line = assert_bad_input(run(*args), *words)
    assert line.startswith("orthowatch: error: ")


# ---------------------------------------------------------------------------------------------
# Batches
# ---------------------------------------------------------------------------------------------


def _plans(tmp_path):
    folder = tmp_path / "plans"
    folder.mkdir()
    files = [write(folder, "u.json", {"vertices": U}),
             write(folder, "pillared.geojson", {"type": "Polygon", "coordinates": [
                 closed(PILLARED["vertices"]), closed(PILLARED["holes"][0])]}),
             write(folder, "bad.json", {"vertices": U[:3]}),
             write(folder, "spiral.wkt", orthowatch.polygon_to_wkt(
                 orthowatch.generate(20, kind="spiral", seed=4)))]
    return folder, files


def _lines(proc):
    return [json.loads(line) for line in proc.stdout.splitlines()]


def test_batch_writes_one_result_per_input_and_one_line_each(tmp_path):
    _, files = _plans(tmp_path)
    out = tmp_path / "results"
    proc = run("solve", *files, "--out", out, "--format", "geojson")
    assert proc.returncode == 2  # one file failed
    assert proc.stderr == ""  # not a terminal: quiet
    lines = _lines(proc)
    assert [line["file"] for line in lines] == [str(f) for f in files]
    bad = lines[2]
    assert set(bad) == {"file", "error"} and "at least 4" in bad["error"]
    assert "\n" not in bad["error"]
    for line, f in zip(lines, files):
        if "error" in line:
            assert not (out / (f.stem + ".geojson")).exists()
            continue
        assert line["output"] == str(out / (f.stem + ".geojson"))
        written = json.loads((out / (f.stem + ".geojson")).read_text(encoding="utf-8"))
        route = orthowatch.solve(orthowatch.polygon_from_wkt(f.read_text())
                                 if f.suffix == ".wkt" else json.loads(f.read_text()))
        assert written["features"][1]["geometry"]["coordinates"] == route.points.tolist()
        assert line["route"] == route.points.tolist() and line["bends"] == route.bends
        assert set(line) == {"file", "output", "route", "bends", "length", "visibility",
                             "algorithm", "orientation", "solver", "proven_optimal",
                             "bends_lower_bound"}
    assert sorted(p.name for p in out.iterdir()) == ["pillared.geojson", "spiral.geojson",
                                                    "u.geojson"]


@pytest.mark.parametrize("fmt, ext", [("csv", ".csv"), ("wkt", ".wkt"), ("json", ".json"),
                                      ("text", ".txt"), ("ros-path", ".json")])
def test_batch_result_files_in_each_format(tmp_path, fmt, ext):
    plan = write(tmp_path, "u.json", {"vertices": U})
    out = tmp_path / "out"
    proc = run("solve", plan, "--out", out, "--format", fmt, *FROM_ORIGIN)
    assert proc.returncode == 0 and proc.stderr == ""
    (line,) = _lines(proc)
    assert line["output"] == str(out / ("u" + ext))
    single = run("solve", plan, "--format", fmt, *FROM_ORIGIN).stdout
    assert (out / ("u" + ext)).read_text(encoding="utf-8") == single


def test_batch_without_out_prints_only_the_lines(tmp_path):
    _, files = _plans(tmp_path)
    good = [f for f in files if f.name != "bad.json"]
    proc = run("solve", *good, "--visibility", "axis")
    assert proc.returncode == 0 and proc.stderr == ""
    lines = _lines(proc)
    assert len(lines) == 3 and all("output" not in line and line["visibility"] == "axis"
                                   for line in lines)
    assert_bad_input(run("solve", *good, "--format", "csv"), "--out")


def test_batch_refusals(tmp_path):
    folder, files = _plans(tmp_path)
    u = files[0]
    other = tmp_path / "other"
    other.mkdir()
    twin = write(other, "u.wkt", U_WKT)
    assert_bad_input(run("solve", u, twin, "--out", tmp_path / "r"), "both write")
    assert_bad_input(run("solve", u, "--out", folder, "--format", "json"), "overwrite")
    assert_bad_input(run("solve", u, twin, "--svg", tmp_path / "x.svg"), "--svg")
    assert_bad_input(run("solve", u, "-", stdin=U_WKT), "stdin")
    blocker = write(tmp_path, "file", "x")
    assert_bad_input(run("solve", u, "--out", blocker), "output directory")
    assert not (tmp_path / "r").exists()  # refused before anything was written


def test_batch_progress_bar_on_a_terminal(tmp_path):
    _, files = _plans(tmp_path)
    main, secondary = pty.openpty()
    try:
        proc = subprocess.run([sys.executable, "-m", "orthowatch", "solve", *map(str, files),
                               "--out", str(tmp_path / "r")], stdout=subprocess.PIPE,
                              stderr=secondary, text=True, cwd=tempfile.gettempdir(),
                              timeout=120)
        os.close(secondary)
        secondary = -1
        shown = b""
        while True:
            try:
                chunk = os.read(main, 65536)
            except OSError:  # the terminal closed
                break
            if not chunk:
                break
            shown += chunk
    finally:
        os.close(main)
        if secondary >= 0:
            os.close(secondary)
    text = shown.decode()
    assert proc.returncode == 2 and len(_lines(proc)) == 4
    assert "0/4" in text and "3/4" in text and "[" in text
    assert "4 files: 3 solved, 1 failed" in text
