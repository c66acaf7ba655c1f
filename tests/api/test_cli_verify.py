"""`orthowatch verify POLYGON_FILE ROUTE_FILE`: output forms, exit statuses, bad input."""

from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction

import pytest

import orthowatch

U = [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]]


def run(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "orthowatch", *args], input=stdin,
                          capture_output=True, text=True)


@pytest.fixture
def files(tmp_path):
    polygon = tmp_path / "u.json"
    polygon.write_text(json.dumps({"vertices": U}))
    solved = run("solve", str(polygon), "--json")
    assert solved.returncode == 0
    route = tmp_path / "route.json"
    route.write_text(solved.stdout)  # solve --json output is accepted as is
    point = tmp_path / "point.json"
    point.write_text(json.dumps({"type": "Point", "coordinates": [1.5, 1]}))
    line = tmp_path / "line.json"
    line.write_text(json.dumps({"type": "Feature", "geometry": {
        "type": "LineString", "coordinates": [[1, 1], [2, 1]]}, "properties": {}}))
    return polygon, route, point, line


def test_covering_route_json(files):
    polygon, route, _, _ = files
    out = run("verify", str(polygon), str(route), "--json")
    assert out.returncode == 0 and out.stderr == ""
    assert json.loads(out.stdout) == {"covers": True, "uncovered_area": 0, "uncovered": [],
                                      "witness": None}


def test_non_covering_route_json_matches_the_api(files):
    polygon, _, point, _ = files
    out = run("verify", str(polygon), str(point), "--json")
    assert out.returncode == 0  # not covering is an answer, not an error
    data = json.loads(out.stdout)
    api = orthowatch.verify(U, [(1.5, 1)])
    assert data["covers"] is False
    # From (1.5, 1) under rect only the bottom bar is seen: both arms above y = 1, area 2 + 2.
    assert data["uncovered_area"] == 4 == api.uncovered_area
    assert [Fraction(v) for v in data["witness"]] == list(api.witness)
    assert len(data["uncovered"]) == 2
    assert all(p["type"] == "Polygon" for p in data["uncovered"])


def test_human_summary_and_geojson_route(files):
    polygon, _, _, line = files
    out = run("verify", str(polygon), str(line), "--visibility", "axis")
    assert out.returncode == 0
    assert "does NOT cover" in out.stdout and "area 6" in out.stdout
    assert "covers the polygon" in run("verify", str(polygon), str(line)).stdout


def test_route_from_stdin(files):
    polygon, route, _, _ = files
    out = run("verify", str(polygon), "-", "--json", stdin=route.read_text())
    assert out.returncode == 0 and json.loads(out.stdout)["covers"] is True


@pytest.mark.parametrize("route_text, message", [
    (json.dumps({"route": [[0, 0], [1, 1]]}), "not axis-parallel"),
    (json.dumps({"route": [[5, 5]]}), "leaves the polygon"),
    (json.dumps({"route": []}), "no points"),
    ("{not json", "not valid JSON"),
    (json.dumps([1, 2]), "expected a JSON object"),
    (json.dumps({"type": "Polygon", "coordinates": []}), "LineString"),
])
def test_bad_route_exits_2_with_one_line(files, tmp_path, route_text, message):
    polygon = files[0]
    bad = tmp_path / "bad.json"
    bad.write_text(route_text)
    out = run("verify", str(polygon), str(bad))
    assert out.returncode == 2 and out.stdout == ""
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0] and "Traceback" not in out.stderr


def test_bad_polygon_and_missing_file_exit_2(files, tmp_path):
    _, route, _, _ = files
    crossing = tmp_path / "x.json"
    crossing.write_text(json.dumps({"vertices": [[0, 0], [2, 0], [2, 2], [1, 2], [1, -1], [0, -1]]}))
    for args in ((str(crossing), str(route)), (str(tmp_path / "missing.json"), str(route)),
                 ("-", "-")):
        out = run("verify", *args, stdin="")
        assert out.returncode == 2 and len(out.stderr.strip().splitlines()) == 1
