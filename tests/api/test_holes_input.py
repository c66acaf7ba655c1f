"""Polygons with holes in every input form (issue 21), their errors, the CLI and decompose.

Every form of the same polygon must give the same route as ``{"vertices", "holes"}`` of float64
arrays; keys orthowatch would not read, and collections of several pieces, are errors; every
defect of a hole names its ring and its vertex in the caller's input. The pillared square
[0, 3]^2 minus [1, 2]^2 is worked out by hand in tests/solvers/test_holes.py.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import shapely.geometry as sg

import orthowatch
from orthowatch import InvalidArgumentError, InvalidPolygonError

from tests.support.cli import assert_bad_input, closed, parse_json_output, run, write
from tests.support.holed_shapes import holed_polygon

SQUARE = [(0, 0), (3, 0), (3, 3), (0, 3)]
PILLAR = [(1, 1), (1, 2), (2, 2), (2, 1)]
PILLARED = {"vertices": SQUARE, "holes": [PILLAR]}
ROUTE = [[1.0, 2.0], [2.0, 2.0], [2.0, 1.0]]  # "rect": round the pillar's upper right corner


def _forms():
    geojson = {"type": "Polygon", "coordinates": [closed(SQUARE), closed(PILLAR)]}
    return {
        "mapping": PILLARED,
        "arrays": {"vertices": np.array(SQUARE, float), "holes": [np.array(PILLAR, float)]},
        "int arrays": {"vertices": np.array(SQUARE), "holes": [np.array(PILLAR)]},
        "geojson": geojson,
        "feature": {"type": "Feature", "geometry": geojson, "properties": {"name": "hall"}},
        "collection of one": {"type": "FeatureCollection",
                              "features": [{"type": "Feature", "geometry": geojson,
                                            "properties": {}}]},
        "multipolygon of one": {"type": "MultiPolygon",
                                "coordinates": [[closed(SQUARE), closed(PILLAR)]]},
        "shapely": sg.Polygon(SQUARE, [PILLAR]),
        "reversed rings": {"vertices": SQUARE[::-1], "holes": [PILLAR[::-1]]},
    }


@pytest.mark.parametrize("form", sorted(_forms()))
def test_every_form_gives_the_same_route(form):
    polygon = _forms()[form]
    for visibility in orthowatch.VISIBILITY_MODELS:
        route = orthowatch.solve(polygon, visibility=visibility)
        reference = orthowatch.solve(PILLARED, visibility=visibility)
        np.testing.assert_array_equal(route.points, reference.points)
        assert route.proven_optimal and route.bends == 1
    assert orthowatch.solve(polygon).points.tolist() == ROUTE
    assert orthowatch.verify(polygon, ROUTE).covers
    assert not orthowatch.verify(polygon, [(0, 0)]).covers
    assert orthowatch.bends_lower_bound(polygon) <= 1
    rings = orthowatch.as_rings(polygon)
    assert len(rings) == 2 and all(r.dtype == np.float64 and r.flags.c_contiguous for r in rings)


def test_holes_are_not_dropped_any_more():
    """The reproducer of issue 21: the corner (0, 0) was returned and accepted."""
    route = orthowatch.solve(PILLARED)
    assert route.points.tolist() != [[0.0, 0.0]]
    coverage = orthowatch.verify(PILLARED, [(0, 0)])
    # Unseen from (0, 0): the L behind the pillar, [1, 3] x [2, 3] and [2, 3] x [1, 2].
    assert not coverage.covers and coverage.uncovered_area == 3
    x, y = coverage.witness
    assert (1 < x < 3 and 2 < y < 3) or (2 < x < 3 and 1 < y < 3)


def test_float64_rings_reach_the_core_without_a_copy():
    outer, hole = np.array(SQUARE, np.float64), np.array(PILLAR, np.float64)
    rings = orthowatch.as_rings({"vertices": outer, "holes": [hole]})
    assert rings[0] is outer and rings[1] is hole


UNKNOWN_KEYS = {
    "our format": {"vertices": SQUARE, "holes": [PILLAR], "pillars": []},
    "our format, a label": {"vertices": SQUARE, "name": "hall"},
    "polygon": {"type": "Polygon", "coordinates": [closed(SQUARE)], "holes": [PILLAR]},
    "feature": {"type": "Feature", "geometry": {"type": "Polygon",
                                                "coordinates": [closed(SQUARE)]}, "holes": []},
}


@pytest.mark.parametrize("case", sorted(UNKNOWN_KEYS))
def test_unknown_keys_are_errors_never_ignored(case):
    with pytest.raises(InvalidArgumentError, match="unknown key"):
        orthowatch.solve(UNKNOWN_KEYS[case])
    with pytest.raises(InvalidArgumentError, match="unknown key"):
        orthowatch.verify(UNKNOWN_KEYS[case], [(0, 0)])


def test_several_pieces_are_refused_by_name():
    other = [(5, 0), (6, 0), (6, 1), (5, 1)]
    multi = {"type": "MultiPolygon", "coordinates": [[closed(SQUARE)], [closed(other)]]}
    with pytest.raises(InvalidPolygonError, match=r"2 pieces \(polygon 0, polygon 1\)") as info:
        orthowatch.solve(multi)
    assert info.value.defect == "multiple_pieces"
    features = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "id": "east", "geometry": {"type": "Polygon",
                                                       "coordinates": [closed(SQUARE)]}},
        {"type": "Feature", "properties": {"name": "west"},
         "geometry": {"type": "Polygon", "coordinates": [closed(other)]}}]}
    with pytest.raises(InvalidPolygonError, match=r"feature 0 \(id 'east'\), feature 1 \('west'\)"):
        orthowatch.solve(features)
    with pytest.raises(InvalidPolygonError, match="pieces"):
        orthowatch.solve(sg.MultiPolygon([sg.Polygon(SQUARE), sg.Polygon(other)]))


DEFECTS = {
    # name: (hole, defect, vertex); the hole is ring 2, after the pillar
    "crosses the wall": ([(1, 0.25), (4, 0.25), (4, 0.75), (1, 0.75)], "rings_touch", 0),
    "on the wall": ([(1, 0.25), (3, 0.25), (3, 0.75), (1, 0.75)], "rings_touch", 1),
    "touches the pillar": ([(2, 2), (2.5, 2), (2.5, 2.5), (2, 2.5)], "rings_touch", 0),
    "outside": ([(5, 5), (6, 5), (6, 6), (5, 6)], "hole_outside", 0),
    "inside the pillar": ([(1.25, 1.25), (1.5, 1.25), (1.5, 1.5), (1.25, 1.5)],
                          "hole_outside", 0),
    "diagonal": ([(0.25, 0.25), (0.75, 0.25), (0.75, 0.75), (0.5, 0.8)], "not_axis_parallel",
                 2),
    "too few": ([(0.25, 0.25), (0.75, 0.25), (0.75, 0.75)], "too_few_vertices", None),
}


@pytest.mark.parametrize("case", sorted(DEFECTS))
def test_each_defect_names_the_ring_and_the_vertex(case):
    hole, defect, vertex = DEFECTS[case]
    polygon = {"vertices": SQUARE, "holes": [PILLAR, hole]}
    for call in (orthowatch.solve, orthowatch.bends_lower_bound, orthowatch.decompose,
                 lambda p: orthowatch.verify(p, [(0, 0)])):
        with pytest.raises(InvalidPolygonError, match=r"^hole 2 \(ring 2\)") as info:
            call(polygon)
        assert (info.value.defect, info.value.ring, info.value.vertex) == (defect, 2, vertex)


def test_a_hole_of_the_wrong_shape_is_named():
    with pytest.raises(InvalidArgumentError, match=r"hole 1 \(ring 1\) must have shape"):
        orthowatch.solve({"vertices": SQUARE, "holes": [[1, 2, 3]]})
    with pytest.raises(InvalidArgumentError, match="list of rings"):
        orthowatch.solve({"vertices": SQUARE, "holes": PILLAR[0]})


def test_errors_of_the_outer_ring_say_ring_0():
    with pytest.raises(InvalidPolygonError) as info:
        orthowatch.solve({"vertices": [(0, 0), (3, 0), (3, 3), (1, 2), (0, 3)], "holes": [PILLAR]})
    assert (info.value.defect, info.value.ring, info.value.vertex) == ("not_axis_parallel", 0, 2)


def test_as_vertex_array_refuses_holes():
    with pytest.raises(InvalidArgumentError, match="as_rings"):
        orthowatch.as_vertex_array(PILLARED)
    assert orthowatch.as_vertex_array({"vertices": SQUARE, "holes": []}).shape == (4, 2)


def test_deep_geojson_nesting_is_a_typed_error():
    nested = {"type": "Polygon", "coordinates": [closed(SQUARE)]}
    for _ in range(1000):
        nested = {"type": "Feature", "geometry": nested}
    with pytest.raises(InvalidArgumentError, match="nested too deeply"):
        orthowatch.solve(nested)
    route = {"type": "LineString", "coordinates": [[1, 0], [2, 0]]}
    for _ in range(1000):
        route = {"type": "Feature", "geometry": route}
    with pytest.raises(InvalidArgumentError, match="nested too deeply"):
        orthowatch.verify(SQUARE, route)


@pytest.mark.parametrize("seed", range(40))
def test_the_dual_graph_has_one_cycle_per_hole(seed):
    """Lemma H2: cells - 1 + holes edges; the cells tile P (their areas sum to P's)."""
    import random

    for polygon in (holed_polygon(random.Random(seed)),
                    orthowatch.generate(200 + 20 * seed, kind="office", holes=1 + seed % 5,
                                        seed=seed)):
        d = orthowatch.decompose(polygon)
        holes = len(polygon["holes"])
        assert sum(map(len, d.right_neighbours)) == len(d.cells) - 1 + holes
        assert not d.is_path
        with pytest.raises(orthowatch.NotPathPolygonError, match="holes"):
            d.path()
        shape = sg.Polygon(polygon["vertices"], polygon["holes"])
        widths = d.cells[:, 1] - d.cells[:, 0]
        heights = d.cells[:, 3] - d.cells[:, 2]
        assert float(np.sum(widths * heights)) == shape.area


def test_the_cli_reads_holes_from_files(tmp_path):
    for name, data in (("plan.json", {"vertices": SQUARE, "holes": [PILLAR]}),
                       ("plan.geojson", {"type": "Feature", "properties": {}, "geometry": {
                           "type": "Polygon", "coordinates": [closed(SQUARE), closed(PILLAR)]}})):
        path = write(tmp_path, name, data)
        obj = parse_json_output(run("solve", path, "--json"))
        assert obj["route"] == [[1, 2], [2, 2], [2, 1]] and obj["proven_optimal"]
        route = write(tmp_path, "route.json", {"route": [[0, 0]]})
        verdict = json.loads(run("verify", path, route, "--json").stdout)
        assert verdict["covers"] is False and verdict["uncovered_area"] > 0
    bad = write(tmp_path, "bad.json", {"vertices": SQUARE,
                                       "holes": [PILLAR, [(2, 2), (2.5, 2), (2.5, 2.5), (2, 2.5)]]})
    assert_bad_input(run("solve", bad), "hole 2 (ring 2) meets hole 1 at (2, 2)")
    labelled = write(tmp_path, "labelled.json", {"vertices": SQUARE, "name": "hall"})
    assert_bad_input(run("solve", labelled), "unknown key(s) 'name'")
