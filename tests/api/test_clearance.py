"""Clearance (issue 22): the erosion against the brute force, the clearance route's promises
checked by the independent verifier, its errors, and the command line's --clearance."""

from __future__ import annotations

import json
import random
from fractions import Fraction

import numpy as np
import pytest

import orthowatch
from tests.oracles.brute_clearance import (STEPS, fine_erosion, has_corner_contact,
                                           sample_centres)
from tests.oracles.polyominoes import random_polyomino, trace, valid_polyomino
from tests.support import cli, maps
from tests.support.holed_shapes import corners, holed_cells, in_polygon
from tests.support.sweep import seeds

CLEARANCES = [Fraction(1, 4), Fraction(1, 2), Fraction(3, 4)]


# Two 4 x 4 rooms joined by a corridor 2 long and h high, at heights 1.5 .. 1.5 + h.
def two_rooms(h: float) -> list:
    return [(0, 0), (4, 0), (4, 1.5), (6, 1.5), (6, 0), (10, 0), (10, 4), (6, 4), (6, 1.5 + h),
            (4, 1.5 + h), (4, 4), (0, 4)]


def _polyomino_cases(count: int):
    rng = random.Random(2212)
    out = []
    while len(out) < count:
        if len(out) % 2:
            polygon, cells = holed_cells(rng)
        else:
            cells = random_polyomino(rng)
            if not valid_polyomino(cells):
                continue
            polygon = {"vertices": corners(trace(cells)), "holes": []}
        out.append((polygon, cells))
    return out


def _piece_rings(piece) -> dict:
    as_fractions = lambda ring: [(Fraction(x), Fraction(y)) for x, y in ring.tolist()]
    return {"vertices": as_fractions(piece["vertices"]),
            "holes": [as_fractions(h) for h in piece["holes"]]}


@pytest.mark.slow
@pytest.mark.parametrize("r", CLEARANCES, ids=str)
def test_the_erosion_equals_the_brute_force(r):
    """Every sample centre is in a piece iff the robot's square fits there (the brute force);
    where the brute region pinches at a corner, the pieces lie inside it (cells removed)."""
    for polygon, cells in _polyomino_cases(len(seeds(12, 80))):
        pieces = [_piece_rings(p) for p in orthowatch.eroded(polygon, float(r))]
        brute = fine_erosion(cells, r)
        pinched = has_corner_contact(brute)
        half = Fraction(1, 2 * STEPS)
        for cx, cy in sample_centres(cells):
            fits = (int((cx - half) * STEPS), int((cy - half) * STEPS)) in brute
            held = any(in_polygon((cx, cy), p) for p in pieces)
            assert held <= fits, (polygon, r, (cx, cy))
            if not pinched:
                assert held == fits, (polygon, r, (cx, cy))


def _rectangle_area(geometry) -> Fraction:
    xs = [Fraction(x) for x, _ in geometry["coordinates"][0]]
    ys = [Fraction(y) for _, y in geometry["coordinates"][0]]
    return (max(xs) - min(xs)) * (max(ys) - min(ys))


@pytest.mark.slow
@pytest.mark.parametrize("visibility", orthowatch.VISIBILITY_MODELS)
def test_clearance_routes_keep_the_square_inside_and_cover_or_report(visibility):
    """The independent verifier accepts the footprint of every route, and the route covers P
    exactly when no unseen part is reported; the reported parts are exactly what is unseen."""
    for polygon, _ in _polyomino_cases(len(seeds(16, 120))):
        for r in (0.25, 0.5):
            try:
                route = orthowatch.solve(polygon, visibility=visibility, clearance=r,
                                         unseen="report")
            except orthowatch.ClearanceError as e:
                assert e.reason == "does_not_fit" and e.witness is None
                assert orthowatch.eroded(polygon, r) == []
                continue
            c = orthowatch.verify(polygon, route, visibility=visibility, clearance=r)
            assert c.keeps_clearance and c.clearance_violation is None
            assert c.covers == (route.unseen == ())
            assert c.uncovered_area == sum((_rectangle_area(u) for u in route.unseen),
                                           Fraction(0))
            assert not route.proven_optimal and route.clearance == r
            assert route.bends_lower_bound == orthowatch.bends_lower_bound(polygon)
            reachable = _piece_rings(route.reachable)
            assert all(in_polygon((Fraction(x), Fraction(y)), reachable)
                       for x, y in route.points.tolist())


def test_clearance_must_be_positive_and_finite():
    square = [(0, 0), (4, 0), (4, 4), (0, 4)]
    for bad in (0, -1, float("nan"), float("inf"), "1", True):
        with pytest.raises(orthowatch.InvalidArgumentError, match="clearance"):
            orthowatch.solve(square, clearance=bad)
    with pytest.raises(orthowatch.InvalidArgumentError, match="clearance"):
        orthowatch.verify(square, [(2, 2)], clearance=-0.5)
    with pytest.raises(orthowatch.InvalidArgumentError, match="unseen"):
        orthowatch.solve(square, clearance=1, unseen="ignore")  # type: ignore[arg-type]
    with pytest.raises(orthowatch.InvalidArgumentError, match="clearance"):
        orthowatch.eroded(square, float("nan"))


def test_a_start_where_the_robot_does_not_fit_is_an_invalid_start():
    with pytest.raises(orthowatch.InvalidStartError, match="does not fit"):
        orthowatch.solve(two_rooms(1.5), clearance=0.5, start=(0.25, 2))
    with pytest.raises(orthowatch.InvalidStartError, match="not in the polygon"):
        orthowatch.solve(two_rooms(1.5), clearance=0.5, start=(5, 0.5))


def test_a_robot_that_fits_nowhere_is_a_clearance_error():
    with pytest.raises(orthowatch.ClearanceError, match="fits nowhere") as info:
        orthowatch.solve(two_rooms(1.5), clearance=2)
    assert info.value.reason == "does_not_fit" and info.value.witness is None
    assert isinstance(info.value, orthowatch.OrthowatchError)


def test_a_closed_door_leaves_the_far_room_unseen_or_raises():
    """A door exactly 2r wide is closed: the robot keeps to its room; the far room beyond the
    corridor's band stays unseen, as an error naming a point there, or reported."""
    door = two_rooms(1.0)
    assert len(orthowatch.eroded(door, 0.5)) == 2
    with pytest.raises(orthowatch.ClearanceError, match="2 pieces") as info:
        orthowatch.solve(door, clearance=0.5, start=(2, 2))
    e = info.value
    assert e.reason == "part_unseen" and e.pieces == 2 and e.witness[0] > 6
    route = orthowatch.solve(door, clearance=0.5, start=(2, 2), unseen="report")
    assert route.points[0].tolist() == [2, 2] and route.unseen
    assert all(min(x for x, _ in u["coordinates"][0]) >= 6 for u in route.unseen)
    assert not orthowatch.verify(door, route, clearance=0.5).covers
    wider = orthowatch.solve(two_rooms(1.25), clearance=0.5, start=(2, 2))
    assert orthowatch.verify(two_rooms(1.25), wider, clearance=0.5).covers


def test_under_axis_the_corners_are_seen_from_nowhere_the_robot_goes():
    with pytest.raises(orthowatch.ClearanceError, match="seen from nowhere") as info:
        orthowatch.solve(two_rooms(1.5), visibility="axis", clearance=0.5)
    assert info.value.reason == "unseeable"
    route = orthowatch.solve(two_rooms(1.5), visibility="axis", clearance=0.5, unseen="report")
    for u in route.unseen:  # only squares of side at most r, in convex corners
        xs = [x for x, _ in u["coordinates"][0]]
        ys = [y for _, y in u["coordinates"][0]]
        assert max(xs) - min(xs) <= 0.5 and max(ys) - min(ys) <= 0.5


def test_verify_names_the_segment_whose_footprint_leaves_the_polygon():
    room = [(0, 0), (4, 0), (4, 4), (0, 4)]
    scraping = [(1, 1), (1, 3), (3.75, 3)]  # the last segment runs 0.25 from the right wall
    c = orthowatch.verify(room, scraping, clearance=0.5)
    assert c.covers and c.keeps_clearance is False and c.clearance_violation == 1
    assert orthowatch.verify(room, scraping, clearance=0.25).keeps_clearance
    assert orthowatch.verify(room, scraping).keeps_clearance is None


def test_clearance_routes_of_maps_keep_clear_of_walls_and_pillars(tmp_path):
    """read_map's polygon (rooms, doors 0.9 wide, pillars) and a 0.3 robot: the route covers
    and keeps the square clear, checked by the verifier."""
    grid = maps.rasterise(maps.office(), 0.1)
    plan = orthowatch.read_map(maps.write_map(tmp_path, grid, 0.1))
    route = orthowatch.solve(plan, clearance=0.3)
    c = orthowatch.verify(plan, route, clearance=0.3)
    assert c.covers and c.keeps_clearance


def _write_json(tmp_path, name, data):
    return cli.write(tmp_path, name, data)


def test_cli_solve_and_verify_with_a_clearance(tmp_path):
    plan = _write_json(tmp_path, "rooms.json", {"vertices": two_rooms(1.5)})
    proc = cli.run("solve", plan, "--clearance", "0.5", "--format", "json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["clearance"] == 0.5 and out["unseen"] == [] and not out["proven_optimal"]
    route = _write_json(tmp_path, "route.json", out)
    checked = cli.run("verify", plan, route, "--clearance", "0.5", "--check", "--format", "json")
    assert checked.returncode == 0, checked.stderr
    assert json.loads(checked.stdout)["keeps_clearance"] is True
    too_wide = cli.run("verify", plan, route, "--clearance", "1.75", "--check")
    assert too_wide.returncode == 1 and "leaves the polygon" in too_wide.stdout


def test_cli_clearance_errors_are_one_line(tmp_path):
    door = _write_json(tmp_path, "door.json", {"vertices": two_rooms(1.0)})
    cli.assert_bad_input(cli.run("solve", door, "--clearance", "0.5", "--start", "2", "2"),
                         "unseen", "2 pieces")
    cli.assert_bad_input(cli.run("solve", door, "--clearance", "-1"), "clearance")
    reported = cli.run("solve", door, "--clearance", "0.5", "--start", "2", "2",
                       "--unseen", "report", "--format", "json")
    assert reported.returncode == 0 and json.loads(reported.stdout)["unseen"]


def test_cli_solves_a_ros_map_for_a_robot(tmp_path):
    grid = maps.rasterise(maps.office(), 0.1)
    yaml = maps.write_map(tmp_path, grid, 0.1)
    proc = cli.run("solve", yaml, "--start", "2.2", "2.2", "--clearance", "0.3",
                   "--format", "ros-path")
    assert proc.returncode == 0, proc.stderr
    path = json.loads(proc.stdout)
    first = path["poses"][0]["pose"]["position"]
    assert (first["x"], first["y"]) == (2.2, 2.2)
    plan = orthowatch.read_map(yaml)
    points = np.array([[p["pose"]["position"]["x"], p["pose"]["position"]["y"]]
                       for p in path["poses"]])
    assert orthowatch.verify(plan, points, clearance=0.3).keeps_clearance


def test_cli_prints_a_turned_map_s_route_in_the_map_frame(tmp_path):
    """A map whose origin has a yaw: the plan is in the grid's axes, the ROS path and CSV in
    the map's frame (headings turned by the yaw), and formats that draw the planning frame are
    refused in one line."""
    grid = maps.rasterise(maps.office(), 0.1)
    yaml = maps.write_map(tmp_path, grid, 0.1, origin=(0.0, 0.0, 0.5))
    plan = orthowatch.read_map(yaml)
    assert plan.angle != 0
    start = plan.to_map_frame([(2.2, 2.2)])[0].tolist()
    proc = cli.run("solve", yaml, "--start", *start, "--clearance", "0.3", "--format",
                   "ros-path")
    assert proc.returncode == 0, proc.stderr
    poses = json.loads(proc.stdout)["poses"]
    first = poses[0]["pose"]["position"]
    assert abs(first["x"] - start[0]) < 1e-9 and abs(first["y"] - start[1]) < 1e-9
    route = orthowatch.solve(plan, start=(2.2, 2.2), clearance=0.3)
    expected = orthowatch.to_ros_path(route, map_frame=plan)["poses"]
    assert [p["pose"] for p in poses] == [p["pose"] for p in expected]
    yaw = [2 * np.arctan2(p["pose"]["orientation"]["z"], p["pose"]["orientation"]["w"])
           for p in poses]
    assert all(abs(np.remainder(y - 0.5 + np.pi / 4, np.pi / 2) - np.pi / 4) < 1e-9 for y in yaw)
    cli.assert_bad_input(cli.run("solve", yaml, "--start", *start, "--clearance", "0.3",
                                 "--format", "wkt"), "turned", "planning frame")
