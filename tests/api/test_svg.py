"""The SVG writer (python/orthowatch/_svg.py), read back with xml.etree: the polygon and its
holes, the route's exact points, its bends, start and end, and the unseen region's vertices."""

from __future__ import annotations

import json
import random
import re
import xml.etree.ElementTree as ET

import pytest

import orthowatch
from orthowatch import _svg
from tests.support.holed_shapes import holed_polygon, stretched
from tests.support.shapes import U_POLY

NS = {"svg": "http://www.w3.org/2000/svg"}
PILLARED = {"vertices": [(0, 0), (9, 0), (9, 9), (0, 9)],
            "holes": [[(3, 3), (6, 3), (6, 6), (3, 6)]]}


def _parse(text):
    assert text.startswith('<?xml version="1.0" encoding="UTF-8"?>\n<svg ')
    return ET.fromstring(text)


def _one(svg, cls):
    (element,) = svg.findall(f".//*[@class='{cls}']")
    return element


def _title(element):
    return element.find("svg:title", NS).text


def _subpaths(d):
    """The rings of an SVG path's data ("M x y L x y ... Z ..."), as lists of float pairs."""
    rings = []
    for sub in re.findall(r"M([^Z]*)Z", d):
        numbers = [float(v) for v in sub.replace("L", " ").split()]
        rings.append(list(zip(numbers[::2], numbers[1::2])))
    return rings



def test_route_points_bends_start_and_end():
    rng = random.Random(7)
    checked = 0
    for i in range(8):
        polygon = stretched(holed_polygon(rng), rng) if i % 2 else holed_polygon(rng)
        route = orthowatch.solve(polygon)
        svg = _parse(orthowatch.to_svg(polygon, route))
        exact = route.points.tolist()
        line = _one(svg, "route")
        assert line.tag == "{http://www.w3.org/2000/svg}polyline"
        assert json.loads(line.get("data-points")) == exact  # repr in JSON: exact
        assert [[float(v) for v in p.split(",")] for p in line.get("points").split()] == exact
        bends = svg.findall(".//*[@class='bend']")
        assert len(bends) == route.bends == max(len(exact) - 2, 0)
        for k, bend in enumerate(bends, 1):
            i_point = int(bend.get("data-index"))
            assert [float(bend.get("cx")), float(bend.get("cy"))] == exact[i_point]
            assert _title(bend).startswith(f"bend {k} at (")
        start, end = _one(svg, "start"), _one(svg, "end")
        assert [float(start.get("cx")), float(start.get("cy"))] == exact[0]
        assert [float(end.get("data-x")), float(end.get("data-y"))] == exact[-1]
        assert _title(start).startswith("start (") and _title(end).startswith("end (")
        assert start.tag != end.tag  # distinct markers
        assert f"{route.bends} bend" in _title(line)
        checked += route.bends
    assert checked >= 8


def test_polygon_and_its_holes():
    rng = random.Random(8)
    for _ in range(6):
        polygon = holed_polygon(rng)
        svg = _parse(orthowatch.to_svg(polygon))
        path = _one(svg, "polygon")
        assert path.get("fill-rule") == "evenodd"
        rings = _subpaths(path.get("d"))
        assert len(rings) == 1 + len(polygon["holes"])
        given = [polygon["vertices"], *polygon["holes"]]
        for drawn, ring in zip(rings, given):
            assert sorted(drawn) == sorted(map(tuple, map(lambda p: map(float, p), ring)))
        data = json.loads(path.get("data-rings"))
        assert [sorted(map(tuple, r[:-1])) for r in data] == [sorted(r) for r in rings]
        assert f"{len(polygon['holes'])} hole" in _title(path)
        assert svg.findall(".//*[@class='route']") == []  # no route given, none drawn


def test_unseen_region_vertices_are_in_the_picture():
    coverage = orthowatch.verify(PILLARED, [(0, 0)])
    assert not coverage.covers
    svg = _parse(orthowatch.to_svg(PILLARED, [(0, 0)], coverage))
    pieces = svg.findall(".//*[@class='uncovered']")
    assert len(pieces) == len(coverage.uncovered) >= 1
    drawn = {tuple(p) for e in pieces for r in json.loads(e.get("data-rings")) for p in r}
    drawn_d = {p for e in pieces for r in _subpaths(e.get("d")) for p in r}
    expected = {tuple(p) for piece in coverage.uncovered for r in piece["coordinates"]
                for p in r}
    assert drawn == drawn_d == expected
    warning = pieces[0].get("fill")
    assert warning == _svg.COLOURS["uncovered_fill"] != _one(svg, "polygon").get("fill")
    one_point = svg.findall(".//*[@class='start']") + svg.findall(".//*[@class='end']")
    assert len(one_point) == 2  # a one-point route still shows where it starts and ends


def test_unseen_region_of_a_cut_short_route_with_holes():
    rng = random.Random(9)
    found = 0
    for _ in range(10):
        polygon = stretched(holed_polygon(rng), rng)
        route = orthowatch.solve(polygon).points[:2]  # cut short
        coverage = orthowatch.verify(polygon, route)
        svg = _parse(orthowatch.to_svg(polygon, route, coverage))
        pieces = svg.findall(".//*[@class='uncovered']")
        assert len(pieces) == len(coverage.uncovered)
        drawn = {tuple(p) for e in pieces for r in json.loads(e.get("data-rings")) for p in r}
        assert drawn == {tuple(p) for piece in coverage.uncovered
                         for r in piece["coordinates"] for p in r}
        found += len(pieces)
    assert found >= 5


def test_y_axis_up_view_box_fits_and_strokes_scale():
    def stroke_and_box(scale, dx):
        polygon = [(x * scale + dx, y * scale) for x, y in U_POLY]
        svg = _parse(orthowatch.to_svg(polygon, [(dx, 0), (dx + 2 * scale, 0)]))
        group = svg.find("svg:g", NS)
        assert group.get("transform") == "scale(1 -1)"
        box = [float(v) for v in svg.get("viewBox").split()]
        return float(_one(svg, "polygon").get("stroke-width")), box

    small, box = stroke_and_box(1, 0)
    x0, y0, w, h = box
    # In the flipped frame the polygon's y in [0, 3] becomes [-3, 0]: inside the box.
    assert x0 < 0 and x0 + w > 3 and y0 < -3 and y0 + h > 0 and w < 4 and h < 4
    large, box = stroke_and_box(1000, 1e6)
    assert large == pytest.approx(1000 * small)
    assert box[0] < 1e6 < 1e6 + 3000 < box[0] + box[2]


def test_awkward_coordinates_are_written_exactly():
    values = (0.1, 1 / 3, 0.7 + 1e-16, 2.0**60 + 2**8)
    polygon = [(values[0], 0), (values[3], 0), (values[3], 1), (values[0], 1)]
    route = [(values[1], 0), (values[1], 1), (values[2], 1)]
    svg = _parse(orthowatch.to_svg(polygon, route))
    assert json.loads(_one(svg, "route").get("data-points")) == [list(p) for p in route]
    assert {p for r in _subpaths(_one(svg, "polygon").get("d")) for p in r} == \
        {(float(x), float(y)) for x, y in polygon}


def test_errors_are_typed():
    with pytest.raises(orthowatch.InvalidPolygonError):
        orthowatch.to_svg([(0, 0), (1, 0), (1, 1)])
    with pytest.raises(orthowatch.InvalidRouteError, match="not axis-parallel"):
        orthowatch.to_svg(U_POLY, [(0, 0), (1, 1)])
    with pytest.raises(orthowatch.InvalidArgumentError, match="Coverage"):
        orthowatch.to_svg(U_POLY, coverage=[])
    with pytest.raises(orthowatch.InvalidArgumentError, match="finite"):
        orthowatch.to_svg([(-1.7e308, 0), (1.7e308, 0), (1.7e308, 1), (-1.7e308, 1)])
