"""The output formats (python/orthowatch/_formats.py): GeoJSON, CSV waypoints, WKT out and in,
ROS poses and paths. Every format keeps the doubles exactly, and every writer and reader gives a
typed error on bad input."""

from __future__ import annotations

import json
import math
import random
from fractions import Fraction

import numpy as np
import pytest
import shapely.wkt
from shapely.geometry import shape

import orthowatch
from orthowatch import _formats
from tests.support.holed_shapes import holed_polygon, stretched
from tests.support.shapes import U_POLY

U = [list(p) for p in U_POLY]
SQUARE_WITH_PILLAR = {"vertices": [(0, 0), (3, 0), (3, 3), (0, 3)],
                      "holes": [[(1, 1), (2, 1), (2, 2), (1, 2)]]}
# Doubles that a decimal or float printer could get wrong: no exact binary form, huge, tiny,
# beyond 2^53, subnormal.
AWKWARD = [0.1, 1 / 3, 1e300, 2.0**60 + 2**8, 5e-324, -0.7, 123456789.123456789]


def _ring_area(ring) -> Fraction:
    """Twice the signed area, exactly (positive: counter-clockwise)."""
    pts = [(Fraction(x), Fraction(y)) for x, y in ring]
    return sum((a[0] * b[1] - b[0] * a[1] for a, b in zip(pts, pts[1:] + pts[:1])), Fraction(0))


def _awkward_polygon():
    """SQUARE_WITH_PILLAR with its grid values 0 < 1 < 2 < 3 mapped onto awkward doubles."""
    xs = dict(zip((0, 1, 2, 3), (-0.7, 0.1, 1 / 3, 1e300)))
    ys = dict(zip((0, 1, 2, 3), (5e-324, 0.1, 2.0**60 + 2**8, 1e301)))
    return {"vertices": [(xs[x], ys[y]) for x, y in SQUARE_WITH_PILLAR["vertices"]],
            "holes": [[(xs[x], ys[y]) for x, y in SQUARE_WITH_PILLAR["holes"][0]]]}



# ---------------------------------------------------------------------------------------------
# GeoJSON
# ---------------------------------------------------------------------------------------------


def test_geojson_feature_collection_of_a_route():
    route = orthowatch.solve(U, start=(0, 0), algorithm="paper")  # (0,0) (0,1) (2,1): 1 bend
    collection = json.loads(json.dumps(orthowatch.to_geojson(U, route)))  # plain JSON
    assert collection["type"] == "FeatureCollection"
    polygon, line = collection["features"]
    assert polygon["type"] == line["type"] == "Feature"
    assert polygon["properties"] == {"role": "polygon"}
    assert polygon["geometry"] == {"type": "Polygon", "coordinates": [U + [U[0]]]}
    assert line["geometry"] == {"type": "LineString", "coordinates": route.points.tolist()}
    assert line["properties"] == {
        "role": "route", "bends": 1, "length": 3, "bends_lower_bound": route.bends_lower_bound,
        "algorithm": "paper", "visibility": "rect", "orientation": "x",
        "solver": route.solver, "proven_optimal": False}


def test_geojson_round_trips_through_solve_and_verify():
    """The polygon feature is solve's input as it is, the route feature verify's, and shapely
    reads both back as the same geometries."""
    rng = random.Random(22)
    seen_holes = 0
    for i in range(12):
        polygon = holed_polygon(rng)
        if i % 2:
            polygon = stretched(polygon, rng)
        route = orthowatch.solve(polygon)
        collection = json.loads(json.dumps(orthowatch.to_geojson(polygon, route)))
        polygon_feature, route_feature = collection["features"]
        again = orthowatch.solve(polygon_feature)
        assert again.points.tolist() == route.points.tolist()
        assert orthowatch.verify(polygon_feature, route_feature).covers
        rings = polygon_feature["geometry"]["coordinates"]
        assert len(rings) == 1 + len(polygon["holes"])
        seen_holes += len(rings) - 1
        as_shapely = shape(polygon_feature["geometry"])
        assert as_shapely.is_valid
        assert as_shapely.equals(shape({"type": "Polygon", "coordinates":
                                        [polygon["vertices"], *polygon["holes"]]}))
        assert [tuple(p) for p in shape(route_feature["geometry"]).coords] == \
            [tuple(p) for p in route.points.tolist()]
    assert seen_holes >= 12


def test_geojson_rings_follow_the_right_hand_rule_and_keep_the_vertices():
    for polygon in (SQUARE_WITH_PILLAR,
                    {"vertices": SQUARE_WITH_PILLAR["vertices"][::-1],
                     "holes": [SQUARE_WITH_PILLAR["holes"][0][::-1]]}):
        rings = orthowatch.to_geojson(polygon)["features"][0]["geometry"]["coordinates"]
        assert _ring_area(rings[0][:-1]) > 0 and _ring_area(rings[1][:-1]) < 0
        assert all(r[0] == r[-1] for r in rings)
        assert sorted(map(tuple, rings[0][:-1])) == sorted(polygon["vertices"])
        assert sorted(map(tuple, rings[1][:-1])) == sorted(polygon["holes"][0])


def test_geojson_keeps_awkward_doubles_exactly():
    polygon = _awkward_polygon()
    rings = orthowatch.to_geojson(polygon)["features"][0]["geometry"]["coordinates"]
    values = {c for r in json.loads(json.dumps(rings)) for p in r for c in p}
    given = {c for r in [polygon["vertices"], *polygon["holes"]] for p in r for c in p}
    assert {float(v) for v in values} == given and len(given) == 7  # 0.1 is x and y
    assert 2**60 + 2**8 in values  # beyond 2^53: a double, not an int
    assert all(type(v) is float for v in values if abs(v) >= 2**53)


def test_geojson_one_point_route_and_coverage():
    polygon = {"vertices": [(0, 0), (9, 0), (9, 9), (0, 9)],
               "holes": [[(3, 3), (6, 3), (6, 6), (3, 6)]]}
    coverage = orthowatch.verify(polygon, [(0, 0)])
    collection = json.loads(json.dumps(orthowatch.to_geojson(polygon, [(0, 0)], coverage)))
    roles = [f["properties"]["role"] for f in collection["features"]]
    assert roles == ["polygon", "route"] + ["uncovered"] * len(coverage.uncovered) + ["witness"]
    polygon_props = collection["features"][0]["properties"]
    assert polygon_props == {"role": "polygon", "visibility": "rect", "covers": False,
                             "uncovered_area": int(coverage.uncovered_area)}
    route = collection["features"][1]
    assert route["geometry"] == {"type": "Point", "coordinates": [0, 0]}
    assert route["properties"] == {"role": "route", "bends": 0, "length": 0}
    for feature, piece in zip(collection["features"][2:], coverage.uncovered):
        assert shape(feature["geometry"]).equals(shape(piece))
    witness = collection["features"][-1]["geometry"]
    assert [Fraction(v) for v in witness["coordinates"]] == list(coverage.witness)


def test_geojson_errors_are_typed():
    with pytest.raises(orthowatch.InvalidPolygonError):
        orthowatch.to_geojson([(0, 0), (2, 0), (2, 2), (1, 3), (0, 2)])
    with pytest.raises(orthowatch.InvalidRouteError, match="not axis-parallel"):
        orthowatch.to_geojson(U, [(0, 0), (1, 1)])
    with pytest.raises(orthowatch.InvalidRouteError, match="no points"):
        orthowatch.to_geojson(U, [])
    with pytest.raises(orthowatch.InvalidArgumentError, match="Coverage"):
        orthowatch.to_geojson(U, coverage={"covers": True})


# ---------------------------------------------------------------------------------------------
# CSV waypoints and headings
# ---------------------------------------------------------------------------------------------


def _csv_rows(text):
    lines = text.split("\n")
    assert lines[0] == "x,y,heading" and lines[-1] == ""  # one header, newline-terminated
    return [tuple(map(float, line.split(","))) for line in lines[1:-1]]


def test_csv_headings_in_every_direction():
    route = [(0, 0), (2, 0), (2, 3), (-1, 3), (-1, 0.5), (4, 0.5)]
    rows = _csv_rows(orthowatch.to_csv(route))
    assert [r[:2] for r in rows] == [tuple(map(float, p)) for p in route]
    assert [r[2] for r in rows] == [0.0, math.pi / 2, math.pi, -math.pi / 2, 0.0, 0.0]


def test_csv_one_point_and_u_turn_and_repeated_points():
    assert _csv_rows(orthowatch.to_csv([(0.1, 2)])) == [(0.1, 2.0, 0.0)]
    # A U-turn, and a repeated point: it takes the heading of the next real segment.
    rows = _csv_rows(orthowatch.to_csv([(0, 0), (0, 2), (0, 2), (0, 1)]))
    assert [r[2] for r in rows] == [math.pi / 2, -math.pi / 2, -math.pi / 2, -math.pi / 2]


def test_csv_coordinates_are_exact():
    route = [(v, 0.0) for v in sorted(AWKWARD)]
    rows = _csv_rows(orthowatch.to_csv(route))
    assert [r[0] for r in rows] == sorted(AWKWARD)
    text = orthowatch.to_csv([(0, 0), (3, 0)])
    assert text == "x,y,heading\n0,0,0\n3,0,0\n"  # integral values print as integers


def test_csv_of_a_solved_route_matches_its_points():
    polygon = orthowatch.generate(30, kind="spiral", seed=3)
    route = orthowatch.solve(polygon)
    rows = _csv_rows(orthowatch.to_csv(route))
    assert [list(r[:2]) for r in rows] == route.points.tolist()
    assert len(rows) == len(route.points) and route.bends >= 2
    headings = [r[2] for r in rows]
    assert headings[-1] == headings[-2]
    assert sum(a != b for a, b in zip(headings, headings[1:])) == route.bends


def test_csv_errors_are_typed():
    with pytest.raises(orthowatch.InvalidRouteError, match="point 1"):
        orthowatch.to_csv([(0, 0), (1, 1)])
    with pytest.raises(orthowatch.InvalidRouteError, match="non-finite"):
        orthowatch.to_csv([(0, 0), (float("nan"), 0)])
    with pytest.raises(orthowatch.InvalidArgumentError):
        orthowatch.to_csv({"type": "Polygon", "coordinates": []})


# ---------------------------------------------------------------------------------------------
# WKT
# ---------------------------------------------------------------------------------------------


def test_wkt_polygon_round_trip_is_exact():
    polygon = _awkward_polygon()
    text = orthowatch.polygon_to_wkt(polygon)
    assert text.startswith("POLYGON ((") and "1e+300" in text and "0.1 " in text
    back = orthowatch.polygon_from_wkt(text)
    rings = back["coordinates"]
    assert sorted(rings[0][:-1]) == sorted(polygon["vertices"])
    assert sorted(rings[1][:-1]) == sorted(polygon["holes"][0])
    assert all(type(c) is float for r in rings for p in r for c in p)
    assert orthowatch.polygon_to_wkt(back) == text
    assert shapely.wkt.loads(text).equals(shape(back))  # and GEOS reads it


def test_wkt_route_round_trip_is_exact():
    route = [(0.1, 1e300), (0.1, 5e-324), (1 / 3, 5e-324)]
    text = orthowatch.route_to_wkt(route)
    assert text == "LINESTRING (0.1 1e+300, 0.1 5e-324, 0.3333333333333333 5e-324)"
    assert orthowatch.route_from_wkt(text)["coordinates"] == route
    big = 2.0**60 + 2**8
    assert orthowatch.route_to_wkt([(big, -0.7)]) == f"POINT ({big!r} -0.7)"
    assert orthowatch.route_from_wkt(f"POINT ({big!r} -0.7)") == \
        {"type": "Point", "coordinates": (big, -0.7)}


def _coords(geometry):
    return [list(geometry.exterior.coords)] + [list(r.coords) for r in geometry.interiors]


def test_wkt_reads_what_shapely_writes_as_geos_reads_it():
    """shapely (GEOS) may shorten a coordinate when it writes WKT; whatever the text says, our
    reader reads the same doubles as GEOS's."""
    rng = random.Random(5)
    for _ in range(6):
        polygon = stretched(holed_polygon(rng), rng)
        geometry = shape({"type": "Polygon", "coordinates": [polygon["vertices"],
                                                            *polygon["holes"]]})
        for text in (geometry.wkt, shapely.wkt.dumps(geometry, rounding_precision=-1)):
            read = orthowatch.polygon_from_wkt(text)
            assert [list(r) for r in read["coordinates"]] == _coords(shapely.wkt.loads(text))
        ours = orthowatch.polygon_to_wkt(polygon)  # and GEOS reads ours exactly
        assert _coords(shapely.wkt.loads(ours)) == \
            [list(r) for r in orthowatch.polygon_from_wkt(ours)["coordinates"]]
        assert orthowatch.solve(orthowatch.polygon_from_wkt(ours)).points.tolist() == \
            orthowatch.solve(polygon).points.tolist()


def test_wkt_multipolygon_of_one_piece_and_free_layout():
    text = "multipolygon (((0 0,3 0,3 3,0 3,0 0),(1 1,2 1,2 2,1 2,1 1)))"
    assert orthowatch.polygon_from_wkt(text)["coordinates"][1][2] == (2.0, 2.0)
    spaced = "  Polygon\n (\n ( 0 0 , 3 0 ,3 3, 0 3 , 0 0 )\t)  \n"
    assert len(orthowatch.polygon_from_wkt(spaced)["coordinates"][0]) == 5
    assert orthowatch.polygon_from_wkt("POLYGON ((+1 -2, 1.5E1 -2, 15. -.5, 1 -0.5, 1 -2))")[
        "coordinates"][0][1:3] == [(15.0, -2.0), (15.0, -0.5)]


@pytest.mark.parametrize("text, words", [
    ("POLYGON ((0 0, 1 0, 1 1, 0 1))", ["ring 0 is not closed", "line 1, column 10"]),
    ("POLYGON ((0 0, nan 0, 1 1, 0 0))", ["expected a number", "'nan'", "column 16"]),
    ("POLYGON ((0 0, inf 0, 1 1, 0 0))", ["expected a number"]),
    ("POLYGON ((0 0, 1e400 0, 1 1, 0 0))", ["1e400", "beyond the largest double"]),
    ("POLYGON ((0 0, 1_000 0, 1 1, 0 0))", ["expected a number"]),
    ("POLYGON ((0 0, 1.2.3 0, 1 1, 0 0))", ["expected a number"]),
    ("POLYGON ((0 0 1, 1 0 1, 1 1 1, 0 0 1))", ["3-D"]),
    ("POLYGON Z ((0 0 1, 1 0 1, 1 1 1, 0 0 1))", ["only 2-D"]),
    ("POLYGON EMPTY", ["EMPTY"]),
    ("POLYGON ((0 0, 1 0, 1 1, 0 0)) extra", ["unexpected text", "'extra'"]),
    ("POLYGON ((0 0, 1 0, 1 1, 0 0)", ["expected ')'", "the end of the text"]),
    ("LINESTRING (0 0, 1 0)", ["expected POLYGON or MULTIPOLYGON", "LINESTRING"]),
    ("SRID=4326;POLYGON ((0 0, 1 0, 1 1, 0 0))", ["expected POLYGON"]),
    ("", ["expected a WKT keyword"]),
    ("POLYGON ((0 0, 1 0,\n 1 1, 0 x))", ["line 2, column 9"]),
])
def test_wkt_syntax_errors_name_the_position(text, words):
    with pytest.raises(orthowatch.InvalidArgumentError) as info:
        orthowatch.polygon_from_wkt(text)
    message = str(info.value)
    assert message.startswith("WKT polygon: ")
    for w in words:
        assert w in message, message


def test_wkt_hole_ring_not_closed_names_its_ring():
    with pytest.raises(orthowatch.InvalidArgumentError, match="ring 1 is not closed"):
        orthowatch.polygon_from_wkt("POLYGON ((0 0, 3 0, 3 3, 0 3, 0 0), (1 1, 2 1, 2 2, 1 2))")


def test_wkt_refuses_several_pieces_and_non_strings():
    two = "MULTIPOLYGON (((0 0, 1 0, 1 1, 0 1, 0 0)), ((5 5, 6 5, 6 6, 5 6, 5 5)))"
    with pytest.raises(orthowatch.InvalidPolygonError, match="2 pieces") as info:
        orthowatch.polygon_from_wkt(two)
    assert info.value.defect == "multiple_pieces"
    with pytest.raises(orthowatch.InvalidArgumentError, match="str"):
        orthowatch.polygon_from_wkt(b"POLYGON ((0 0, 1 0, 1 1, 0 0))")
    with pytest.raises(orthowatch.InvalidArgumentError, match="a POINT has one point"):
        orthowatch.route_from_wkt("POINT (0 0, 1 0)")
    with pytest.raises(orthowatch.InvalidArgumentError, match="expected LINESTRING or POINT"):
        orthowatch.route_from_wkt("POLYGON ((0 0, 1 0, 1 1, 0 0))")


def test_a_wkt_polygon_that_is_no_orthogonal_polygon_is_refused_by_solve():
    triangle = orthowatch.polygon_from_wkt("POLYGON ((0 0, 1 0, 1 1, 0 0))")
    with pytest.raises(orthowatch.InvalidPolygonError):
        orthowatch.solve(triangle)


# ---------------------------------------------------------------------------------------------
# ROS poses and paths
# ---------------------------------------------------------------------------------------------


def _yaw(orientation):
    return 2 * math.atan2(orientation["z"], orientation["w"])


def test_pose_list_quaternions_match_the_headings():
    route = [(0, 0), (2, 0), (2, 3), (-1, 3), (-1, 0.5)]
    headings = [r[2] for r in _csv_rows(orthowatch.to_csv(route))]
    poses = orthowatch.to_pose_list(route)
    assert len(poses) == len(route)
    for pose, (x, y), heading in zip(poses, route, headings):
        assert set(pose) == {"position", "orientation"}
        assert pose["position"] == {"x": float(x), "y": float(y), "z": 0.0}
        q = pose["orientation"]
        assert set(q) == {"x", "y", "z", "w"} and q["x"] == q["y"] == 0.0
        assert all(type(v) is float for v in (*q.values(), *pose["position"].values()))
        assert abs(q["z"] ** 2 + q["w"] ** 2 - 1) < 1e-15
        assert abs(math.remainder(_yaw(q) - heading, 2 * math.pi)) < 1e-15
    assert poses[2]["orientation"] == {"x": 0.0, "y": 0.0, "z": 1.0, "w": 0.0}  # west, exactly


def test_route_to_pose_list_delegates():
    route = orthowatch.solve(orthowatch.generate(20, kind="spiral", seed=1))
    assert route.to_pose_list() == orthowatch.to_pose_list(route)
    assert [[p["position"]["x"], p["position"]["y"]] for p in route.to_pose_list()] == \
        route.points.tolist()
    single = orthowatch.to_pose_list([(1.5, 2)])
    assert single == [{"position": {"x": 1.5, "y": 2.0, "z": 0.0},
                       "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}]


def test_ros_path_shape():
    route = orthowatch.solve(U, start=(0, 0), algorithm="paper")
    path = orthowatch.to_ros_path(route)
    assert set(path) == {"header", "poses"} and path["header"] == {"frame_id": "map"}
    assert [p["header"] for p in path["poses"]] == [{"frame_id": "map"}] * 3
    assert [p["pose"] for p in path["poses"]] == route.to_pose_list()
    assert json.loads(json.dumps(path)) == path
    assert orthowatch.to_ros_path(route, frame_id="odom")["poses"][0]["header"] == \
        {"frame_id": "odom"}
    with pytest.raises(orthowatch.InvalidArgumentError, match="frame_id"):
        orthowatch.to_ros_path(route, frame_id=3)  # type: ignore[arg-type]


def test_headings_and_bends_helpers_agree_with_route_bends():
    for seed in range(5):
        route = orthowatch.solve(orthowatch.generate(24, kind="snake", seed=seed))
        points = np.asarray(route.points)
        assert len(_formats.bend_indices(points)) == route.bends
        assert _formats.bend_indices(points) == list(range(1, len(points) - 1))
