"""Input forms, exactness, zero-copy, GIL release and the Route object of orthowatch.solve.

Every accepted input form must give the same route as the (n, 2) float64 array of the same
vertices. Routes asserted literally are worked out from docs/theory/paper-method.md in comments.
"""

from __future__ import annotations

import sys
import threading
import time
import tracemalloc
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
import shapely.geometry as sg
from shapely.geometry.polygon import orient

import orthowatch
from orthowatch import InvalidArgumentError, InvalidPolygonError, Route

from tests.support.paper_solve import paper_solve

# The U polygon of the README, and its route by the paper's method (algorithm="paper").
# Distinct x: 0 < 1 < 2 < 3, so m = 3 slabs:
#   slab 0 = [0,1] x [0,3], slab 1 = [1,2] x [0,1], slab 2 = [2,3] x [0,3].
# Section 2: the corridor starts [0,3]; slab 1 meets it -> [0,1]; slab 2 meets it -> [0,1].
#   One group (k = 1), corridor [m_1, M_1] = [0, 1].
# Section 3, k = 1: y_1 = M_1 = 1. Section 4: Pi = (0,1), (3,1).
# Section 5 ("rect"): left cut i = 0 (hi_0 = 3 >= hi_1 = 1), a = x_1 = 1; right cut j = 2
#   (hi_2 = 3 >= hi_1 = 1), b = x_2 = 2; k = 1 and a <= b: route (1,1), (2,1).
U = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
U_RECT_ROUTE = [[1.0, 1.0], [2.0, 1.0]]

# The rectangle [0,2] x [0,1]: one slab, one group, y_1 = M_1 = 1. Left cut: i = m-1 = 0, so
# a = x_1 = 2; right cut: j = 0, b = x_0 = 0. k = 1 and a > b: the single point (b, y_1) = (0, 1).
RECT = [(0, 0), (2, 0), (2, 1), (0, 1)]
RECT_ROUTE = [[0.0, 1.0]]


def _test_polygons():
    """(name, int vertex list) pairs: U, RECT and small generated x-monotone polygons."""
    polys = [("U", U), ("rect", RECT)]
    for seed in range(6):
        g = orthowatch.generate(slabs=3 + 2 * seed, seed=seed)
        polys.append((f"gen{seed}", [tuple(int(c) for c in p) for p in g]))
    return polys


POLYGONS = _test_polygons()
POLY_IDS = [name for name, _ in POLYGONS]


def _same(route: Route, reference: Route) -> None:
    np.testing.assert_array_equal(route.points, reference.points)
    assert route.points.dtype == np.float64
    assert route.bends == reference.bends
    assert route.length == reference.length
    assert (route.visibility, route.algorithm) == (reference.visibility, reference.algorithm)


def _closed(verts):
    """The GeoJSON ring: the first vertex repeated at the end, as lists."""
    ring = [list(p) for p in verts]
    return ring + [ring[0]]


class _GeoThing:
    """Any object with __geo_interface__ (like a GeoPandas geometry or a GDAL/Fiona object)."""

    def __init__(self, mapping):
        self._mapping = mapping

    @property
    def __geo_interface__(self):
        return self._mapping


# ---------------------------------------------------------------------------------------------
# Literal routes (worked out above)
# ---------------------------------------------------------------------------------------------


def test_u_and_rectangle_routes():
    assert paper_solve(np.array(U, dtype=np.float64)).points.tolist() == U_RECT_ROUTE
    assert paper_solve(np.array(RECT, dtype=np.float64)).points.tolist() == RECT_ROUTE


# ---------------------------------------------------------------------------------------------
# Every accepted form gives the route of the (n, 2) float64 array
# ---------------------------------------------------------------------------------------------

FORMS = {
    "list_of_tuples": lambda v: [tuple(p) for p in v],
    "list_of_lists": lambda v: [list(p) for p in v],
    "tuple_of_tuples": lambda v: tuple(tuple(p) for p in v),
    "list_closed_ring": lambda v: [tuple(p) for p in v] + [tuple(v[0])],
    "int64_array": lambda v: np.array(v, dtype=np.int64),
    "int32_array": lambda v: np.array(v, dtype=np.int32),
    "int16_array": lambda v: np.array(v, dtype=np.int16),
    "float32_array": lambda v: np.array(v, dtype=np.float32),
    "fortran_float64": lambda v: np.asfortranarray(np.array(v, dtype=np.float64)),
    "strided_float64": lambda v: np.array(v, dtype=np.float64).repeat(2, axis=0)[::2],
    "big_endian_float64": lambda v: np.array(v, dtype=">f8"),
    "readonly_float64": lambda v: _readonly(np.array(v, dtype=np.float64)),
    "list_of_numpy_rows": lambda v: list(np.array(v, dtype=np.float64)),
    "exact_objects": lambda v: [(Fraction(x), Decimal(y)) for x, y in v],
    "shapely": lambda v: sg.Polygon(v),
    "shapely_cw": lambda v: orient(sg.Polygon(v), sign=-1.0),
    "shapely_ccw": lambda v: orient(sg.Polygon(v), sign=1.0),
    "geojson_polygon": lambda v: {"type": "Polygon", "coordinates": [_closed(v)]},
    "geojson_feature": lambda v: {
        "type": "Feature",
        "properties": {"name": "floor"},
        "geometry": {"type": "Polygon", "coordinates": [_closed(v)]},
    },
    "geo_interface_polygon": lambda v: _GeoThing({"type": "Polygon", "coordinates": [_closed(v)]}),
    "geo_interface_feature": lambda v: _GeoThing(
        {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": (tuple(_closed(v)),)}}
    ),
    "vertices_mapping_list": lambda v: {"vertices": [list(p) for p in v]},
    "vertices_mapping_array": lambda v: {"vertices": np.array(v, dtype=np.int64)},
}


def _readonly(a):
    a.setflags(write=False)
    return a


@pytest.mark.parametrize("visibility", ["rect", "axis"])
@pytest.mark.parametrize("form", sorted(FORMS))
@pytest.mark.parametrize("name,verts", POLYGONS, ids=POLY_IDS)
def test_every_form_gives_the_float64_route(name, verts, form, visibility):
    expected = orthowatch.solve(np.array(verts, dtype=np.float64), visibility=visibility)
    got = orthowatch.solve(FORMS[form](verts), visibility=visibility)
    _same(got, expected)


def test_shapely_ring_really_repeats_the_first_vertex():
    # The shapely form above is only a test of the closing vertex if shapely closes the ring.
    ring = list(sg.Polygon(U).exterior.coords)
    assert len(ring) == len(U) + 1 and ring[0] == ring[-1]
    assert paper_solve(sg.Polygon(U)).points.tolist() == U_RECT_ROUTE


def test_float32_values_are_used_exactly():
    # 0.1f is not 0.1: the float32 form must give the route of its own (exact) values.
    scaled = np.array(U, dtype=np.float32) * np.float32(0.1) + np.float32(0.3)
    exact64 = scaled.astype(np.float64)
    assert not np.array_equal(exact64, np.array(U) * 0.1 + 0.3)  # the values really differ
    _same(paper_solve(scaled), paper_solve(exact64))
    # and the route points are among the exact float32 values: (1,1)-(2,1) scaled
    np.testing.assert_array_equal(
        paper_solve(scaled).points, exact64[[5, 4]]  # vertices (1,1) and (2,1)
    )


def test_vertices_and_geojson_keys_together_are_refused():
    """Nothing is ignored: a mapping with "vertices" and GeoJSON's keys is ambiguous."""
    mapping = {"type": "Polygon", "coordinates": [_closed(RECT)], "vertices": U}
    with pytest.raises(InvalidArgumentError, match="unknown key.*'coordinates', 'type'"):
        orthowatch.solve(mapping)


# ---------------------------------------------------------------------------------------------
# Orientation and starting vertex do not matter
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("visibility", ["rect", "axis"])
@pytest.mark.parametrize("name,verts", POLYGONS, ids=POLY_IDS)
def test_orientation_and_rotation_give_the_same_route(name, verts, visibility):
    a = np.array(verts, dtype=np.float64)
    expected = orthowatch.solve(a, visibility=visibility)
    _same(orthowatch.solve(a[::-1], visibility=visibility), expected)
    _same(orthowatch.solve(np.ascontiguousarray(a[::-1]), visibility=visibility), expected)
    for shift in range(1, len(a)):
        _same(orthowatch.solve(np.roll(a, shift, axis=0), visibility=visibility), expected)
        _same(orthowatch.solve(np.roll(a[::-1], shift, axis=0), visibility=visibility), expected)


def test_fixed_variant_is_orientation_independent():
    a = np.array(U, dtype=np.float64)
    for start in [(0, 0), (3, 3), (1.5, 1), (2, 2), (0, 1.25)]:
        expected = orthowatch.solve(a, start=start)
        _same(orthowatch.solve(a[::-1], start=start), expected)
        _same(orthowatch.solve(sg.Polygon(U), start=start), expected)


# ---------------------------------------------------------------------------------------------
# Exactness of coordinates
# ---------------------------------------------------------------------------------------------


def _rect_with(x):
    return [(0, 0), (x, 0), (x, 1), (0, 1)]


@pytest.mark.parametrize(
    "vertices",
    [
        np.array(_rect_with(2**53 + 1), dtype=np.int64),
        np.array(_rect_with(-(2**53) - 1), dtype=np.int64),
        np.array(_rect_with(2**63 + 1), dtype=np.uint64),
        _rect_with(2**53 + 1),  # Python ints -> int64 array
        _rect_with(2**70 + 1),  # Python ints beyond int64 -> object array
        _rect_with(-(2**70) - 1),
        np.array(_rect_with(2**53 + 1), dtype=object),
        {"vertices": _rect_with(2**53 + 1)},
    ],
    ids=["int64", "int64_neg", "uint64", "pyint", "pyint_2^70+1", "pyint_neg",
         "object_array", "mapping"],
)
def test_integers_above_2_53_that_a_double_cannot_hold_are_rejected(vertices):
    with pytest.raises(InvalidArgumentError) as info:
        orthowatch.solve(vertices)
    assert isinstance(info.value, ValueError)
    assert "2**53" in str(info.value) or "exactly representable" in str(info.value)


def test_integers_up_to_2_53_are_accepted_exactly():
    big = 2**53
    r = paper_solve(np.array(_rect_with(big), dtype=np.int64), visibility="axis",
                         orientation="x")
    # One slab, y_1 = M_1 = 1, no trimming under "axis": Pi = (0, 1), (2**53, 1).
    assert r.points.tolist() == [[0.0, 1.0], [float(big), 1.0]]
    assert int(r.points[1, 0]) == big and r.length == float(big)


def test_big_exact_integer_is_treated_the_same_in_every_container():
    outcomes = []
    for verts in (
        np.array(_rect_with(2**62), dtype=np.int64),
        np.array(_rect_with(2**62), dtype=object),
        [(0, 0), (2**70, 0), (2**70, 1), (0, 1)],  # Python ints beyond int64: object array
        [(0, 0), (2**62, 0), (2**62, 1), (0, 1)],  # Python ints within int64: int64 array
    ):
        try:
            orthowatch.solve(verts)
            outcomes.append("accepted")
        except InvalidArgumentError:
            outcomes.append("rejected")
    assert outcomes == ["accepted"] * 4, outcomes  # 2**62 and 2**70 are doubles exactly


@pytest.mark.parametrize(
    "value", [Fraction(1, 3), Decimal("0.1"), Fraction(2**53 + 1, 1)], ids=["1/3", "dec0.1", "F(2^53+1)"]
)
def test_non_representable_objects_are_rejected(value):
    verts = [(0, 0), (value, 0), (value, 1), (0, 1)]
    with pytest.raises(InvalidArgumentError) as info:
        orthowatch.solve(verts)
    assert isinstance(info.value, ValueError)
    assert "exactly representable" in str(info.value)


def test_representable_objects_are_accepted():
    half = [(0, 0), (Fraction(1, 2), 0), (Fraction(1, 2), Decimal("0.25")), (0, Decimal("0.25"))]
    floats = [(0, 0), (0.5, 0), (0.5, 0.25), (0, 0.25)]
    _same(orthowatch.solve(half), orthowatch.solve(np.array(floats)))


def test_non_numbers_are_rejected():
    for bad in (
        [(0, 0), ("a", 0), (1, 1), (0, 1)],
        [(0, 0), (None, 0), (1, 1), (0, 1)],
        np.array(RECT, dtype=np.complex128),
        np.ones((4, 2), dtype=bool),
        np.zeros((4, 3)),
        np.zeros(8),
        [(0, 0), (1, 0, 5), (1, 1), (0, 1)],
        "rectangle",
        42,
    ):
        with pytest.raises(InvalidArgumentError):
            orthowatch.solve(bad)


def test_big_integer_mixed_with_floats_is_rejected():
    verts = [(0, 0), (2**53 + 1, 0.5), (2**53 + 1, 1), (0, 1)]
    with pytest.raises(InvalidArgumentError):
        orthowatch.as_vertex_array(verts)


_LONGDOUBLE_IS_WIDER = np.finfo(np.longdouble).nmant > np.finfo(np.float64).nmant


def test_long_double_values_are_used_exactly():
    tenth = np.longdouble(1) / np.longdouble(10)
    verts = np.array(RECT, dtype=np.longdouble) * tenth
    if np.longdouble(np.float64(tenth)) == tenth:  # long double is double on this platform
        _same(orthowatch.solve(verts), orthowatch.solve(verts.astype(np.float64)))
    else:
        with pytest.raises(InvalidArgumentError):
            orthowatch.solve(verts)


def test_polygon_with_holes_is_read_in_every_geometry_form():
    """Holes used to be refused (and, in our own format, dropped); now they are P's holes, and
    every form gives the route of the {"vertices", "holes"} mapping (tests/api/
    test_holes_input.py has the rest)."""
    holed = sg.Polygon([(0, 0), (10, 0), (10, 10), (0, 10)], [[(2, 2), (3, 2), (3, 3), (2, 3)]])
    expected = orthowatch.solve({"vertices": [(0, 0), (10, 0), (10, 10), (0, 10)],
                                 "holes": [[(2, 2), (3, 2), (3, 3), (2, 3)]]})
    assert expected.bends >= 1  # the pillar hides something from every single segment
    for form in (
        holed,
        holed.__geo_interface__,
        {"type": "Feature", "geometry": holed.__geo_interface__},
        _GeoThing(holed.__geo_interface__),
    ):
        _same(orthowatch.solve(form), expected)


def test_other_geometries_are_rejected():
    for form in (
        sg.LineString(U),
        {"type": "Point", "coordinates": [0, 0]},
        {"type": "Feature", "geometry": None},
        {"type": "Polygon", "coordinates": []},
        {},
    ):
        with pytest.raises(InvalidArgumentError):
            orthowatch.solve(form)


@pytest.mark.parametrize("coordinates", [5, {"a": 1}], ids=["number", "object"])
def test_malformed_geojson_coordinates_raise_invalid_argument(coordinates):
    with pytest.raises(orthowatch.OrthowatchError):
        orthowatch.solve({"type": "Polygon", "coordinates": coordinates})


# ---------------------------------------------------------------------------------------------
# Zero copy
# ---------------------------------------------------------------------------------------------


def test_as_vertex_array_returns_c_contiguous_float64_as_is():
    a = np.array(U, dtype=np.float64)
    assert orthowatch.as_vertex_array(a) is a
    ro = _readonly(np.array(U, dtype=np.float64))
    assert orthowatch.as_vertex_array(ro) is ro
    view = np.array(U + U, dtype=np.float64)[len(U):]  # a C-contiguous view into another buffer
    out = orthowatch.as_vertex_array(view)
    assert out is view and np.shares_memory(out, view.base)


def test_as_vertex_array_converts_other_forms():
    for form in ("int64_array", "float32_array", "fortran_float64", "strided_float64", "shapely"):
        out = orthowatch.as_vertex_array(FORMS[form](U))
        assert out.dtype == np.float64 and out.flags["C_CONTIGUOUS"] and out.shape[1] == 2
    np.testing.assert_array_equal(orthowatch.as_vertex_array(sg.Polygon(U)), _closed(U))


@pytest.fixture(scope="module")
def million():
    a = orthowatch.generate(10**6, seed=1).astype(np.float64)  # converted once
    assert a.flags["C_CONTIGUOUS"] and a.dtype == np.float64 and a.nbytes == 16 * 10**6
    return a


def _peak_traced(fn):
    tracemalloc.start()
    try:
        result = fn()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return result, peak


def test_solve_makes_no_python_copy_of_a_c_contiguous_float64_array(million):
    """No Python-side copy (tracemalloc sees Python's allocations only): the array reaches the
    bindings as it is, and they copy it once in C++ (test_threads.py shows why)."""
    assert orthowatch.as_vertex_array(million) is million
    route, peak = _peak_traced(lambda: orthowatch.solve(million))
    # The only large Python allocation is the returned route itself.
    assert peak < million.nbytes / 4, (peak, million.nbytes, route.points.nbytes)
    assert peak < route.points.nbytes + million.nbytes / 16

    # The measurement can see a copy: a Fortran-ordered array must be copied on its way to C++.
    fortran = np.asfortranarray(million)
    route_f, peak_f = _peak_traced(lambda: orthowatch.solve(fortran))
    assert peak_f >= million.nbytes
    _same(route_f, route)


# ---------------------------------------------------------------------------------------------
# GIL release
# ---------------------------------------------------------------------------------------------


def _iterations_while_inside(fn, switch_interval):
    """Runs fn in a thread; counts main-thread loop iterations made while the thread is in fn.

    With a switch interval far longer than fn takes, a thread that keeps the GIL runs fn to the
    end without ever being preempted, so the main loop cannot make a single iteration while the
    worker is inside fn. Only a released GIL lets it run. The main loop sleeps briefly every few
    thousand iterations (releasing the GIL) so that a worker waiting to take the GIL back after
    fn's C code returns does not wait for the long switch interval.
    """
    state = {"inside": False, "done": False, "result": None, "error": None}

    def work():
        try:
            state["inside"] = True
            state["result"] = fn()
        except BaseException as exc:  # pragma: no cover - reported by the caller
            state["error"] = exc
        finally:
            state["inside"] = False
            state["done"] = True

    old_interval = sys.getswitchinterval()
    sys.setswitchinterval(switch_interval)
    try:
        worker = threading.Thread(target=work)
        during = 0
        worker.start()
        spins = 0
        while not state["done"]:
            if state["inside"]:
                during += 1
            spins += 1
            if spins % 4096 == 0:
                time.sleep(1e-4)
        worker.join()
    finally:
        sys.setswitchinterval(old_interval)
    assert state["error"] is None
    return during, state["result"]


def _timed(fn):
    t0 = time.perf_counter()
    result = fn()
    return result, time.perf_counter() - t0


def test_solve_releases_the_gil():
    verts = orthowatch.generate(2 * 10**6, seed=1).astype(np.float64)
    expected, solo = _timed(lambda: orthowatch.solve(verts))
    # Control: a C call that keeps the GIL (sorting floats runs no bytecode) of similar length.
    floats = np.random.default_rng(0).random(300_000).tolist()
    _, control_solo = _timed(lambda: sorted(floats))
    interval = max(10.0, 20 * max(solo, control_solo))  # robust to the OS descheduling the worker

    during, route = _iterations_while_inside(lambda: orthowatch.solve(verts), interval)
    _same(route, expected)
    assert during >= 5000, (during, solo)  # some thousands of iterations while inside solve

    gil_enabled = getattr(sys, "_is_gil_enabled", lambda: True)()
    control_during, _ = _iterations_while_inside(lambda: sorted(floats), interval)
    if gil_enabled:  # the harness really tells a GIL-holding call apart
        assert control_during == 0, control_during


# ---------------------------------------------------------------------------------------------
# The Route object
# ---------------------------------------------------------------------------------------------


def _exact_length(points) -> Fraction:
    pts = [(Fraction(float(x)), Fraction(float(y))) for x, y in points]
    return sum(
        (abs(b[0] - a[0]) + abs(b[1] - a[1]) for a, b in zip(pts, pts[1:])), Fraction(0)
    )


def _float_polygon(verts, scale, offset):
    """The polygon with coordinates scale * c + offset (order-preserving, so still valid)."""
    return np.array(verts, dtype=np.float64) * scale + offset


def _route_cases():
    for name, verts in POLYGONS:
        for vis in ("rect", "axis"):
            yield f"{name}-{vis}", np.array(verts, dtype=np.float64), vis, None
            yield f"{name}-{vis}-float", _float_polygon(verts, 0.1, 1 / 3), vis, None
            a = np.array(verts, dtype=np.float64)
            yield f"{name}-{vis}-start", a, vis, tuple(a[len(a) // 2])
            f = _float_polygon(verts, 0.7, -0.01)
            mid = (f[0] + f[1]) / 2  # on the edge 0-1 (axis-parallel, so exactly on it)
            yield f"{name}-{vis}-float-start", f, vis, tuple(mid)


ROUTE_CASES = list(_route_cases())


@pytest.mark.parametrize("polygon,visibility,start", [c[1:] for c in ROUTE_CASES],
                         ids=[c[0] for c in ROUTE_CASES])
def test_route_object(polygon, visibility, start):
    r = orthowatch.solve(polygon, visibility=visibility, start=start)
    assert isinstance(r, Route)
    pts = r.points
    assert isinstance(pts, np.ndarray) and pts.dtype == np.float64
    assert pts.ndim == 2 and pts.shape[1] == 2 and len(pts) >= 1
    assert not pts.flags.writeable
    with pytest.raises(ValueError):
        pts[0, 0] = 123.0
    assert r.visibility == visibility and r.algorithm == "optimal"  # the default, on monotone P
    assert type(r.bends) is int and r.bends == max(len(pts) - 2, 0)
    assert type(r.length) is float
    assert r.length == float(_exact_length(pts))  # float(Fraction) is correctly rounded
    if start is not None:
        assert tuple(pts[0]) == tuple(map(float, start))
    # definitions.md, "Route as returned": orthogonal, no repeated consecutive points, and every
    # middle point is a direction change.
    for a, b in zip(pts, pts[1:]):
        assert (a[0] == b[0]) != (a[1] == b[1])
    for a, b, c in zip(pts, pts[1:], pts[2:]):
        same_axis = (a[1] == b[1]) == (b[1] == c[1])
        same_sign = np.sign(b - a).tolist() == np.sign(c - b).tolist()
        assert not (same_axis and same_sign)

    geo = r.__geo_interface__
    coords = [list(map(float, p)) for p in pts]
    if len(pts) == 1:
        assert geo == {"type": "Point", "coordinates": tuple(coords[0])}
        shape = sg.shape(geo)
        assert shape.geom_type == "Point" and [shape.x, shape.y] == coords[0]
    else:
        assert geo["type"] == "LineString"
        assert [list(p) for p in geo["coordinates"]] == coords
        shape = sg.shape(geo)
        assert shape.geom_type == "LineString"
        assert np.array(shape.coords).tolist() == coords
        assert shape.length == pytest.approx(r.length, rel=1e-12)


def test_route_is_frozen():
    r = orthowatch.solve(U)
    with pytest.raises(AttributeError):
        r.points = np.zeros((1, 2))  # type: ignore[misc]
    assert "bends=0" in repr(r) and "'rect'" in repr(r)


def test_single_point_route_geo_interface_round_trips():
    r = paper_solve(RECT)
    assert r.points.tolist() == RECT_ROUTE and r.bends == 0 and r.length == 0.0
    assert r.__geo_interface__ == {"type": "Point", "coordinates": (0.0, 1.0)}
    assert sg.shape(r.__geo_interface__).equals(sg.Point(0, 1))


def test_line_route_geo_interface_round_trips():
    r = paper_solve(U)
    assert r.__geo_interface__ == {"type": "LineString", "coordinates": [(1.0, 1.0), (2.0, 1.0)]}
    assert sg.shape(r.__geo_interface__).equals(sg.LineString(U_RECT_ROUTE))


def test_length_of_an_inexact_float_route_is_the_rounded_exact_sum():
    # U scaled by 0.1 and shifted by 1/3: the route is (0.1*1 + 1/3, 0.1*1 + 1/3) to
    # (0.1*2 + 1/3, ...) in the rounded values, one segment; its length is one exact difference.
    f = _float_polygon(U, 0.1, 1 / 3)
    r = orthowatch.solve(f, start=tuple(f[0]))
    assert r.length == float(_exact_length(r.points))


def test_length_is_correctly_rounded_for_an_adversarial_route():
    # Rectangle [x0, x1] x [0, H] with x0 = 2**-160, x1 = 2**-53, H = 1 + 2**-52.
    # One slab, one group, y_1 = M_1 = H; under "axis" no trimming, so T = Pi = (x0,H), (x1,H).
    # Fixed variant from s = (x0, 0): the attach point is p = (x0, H) = A ("p at or before A"),
    # so the route is s, p, then Pi to B: (x0, 0), (x0, H), (x1, H).
    # Exact length = H + (x1 - x0) = 1 + 2**-52 + 2**-53 - 2**-160, just below the midpoint
    # between 1 + 2**-52 and 1 + 2**-51, so the rounded exact length is 1 + 2**-52.
    x0, x1, h = 2.0**-160, 2.0**-53, 1 + 2.0**-52
    r = paper_solve([(x0, 0), (x1, 0), (x1, h), (x0, h)], visibility="axis", start=(x0, 0))
    assert r.points.tolist() == [[x0, 0.0], [x0, h], [x1, h]]
    exact = Fraction(h) + Fraction(x1) - Fraction(x0)
    assert float(exact) == 1 + 2.0**-52
    assert r.length == float(exact)


_DBL_MAX = float(np.finfo(np.float64).max)


def _square_route_from_quarter():
    """The square [0, M]^2 (M = DBL_MAX) under "axis" from s = (M/4, 0).

    One slab, one group, y_1 = M_1 = M, no trimming: T = Pi = A, B = (0, M), (M, M). The attach
    point p = (M/4, M) is strictly between A and B, so (section 6) the candidates are
    (i) s, p, A, B (length M + M/4 + M) and (ii) s, p, B, A (length M + 3M/4 + M), both with 2
    bends; (i) is shorter, so the route is (i). Its exact length 2.25 M exceeds DBL_MAX, so
    rounded to a double it is +inf.
    """
    m = _DBL_MAX
    square = [(0.0, 0.0), (m, 0.0), (m, m), (0.0, m)]
    return paper_solve(square, visibility="axis", start=(m / 4, 0.0), orientation="x")


def test_length_beyond_dbl_max_is_infinite():
    r = _square_route_from_quarter()
    assert r.length == float("inf")


def test_fixed_variant_picks_the_shorter_candidate_beyond_dbl_max():
    m = _DBL_MAX
    r = _square_route_from_quarter()
    assert r.points.tolist() == [[m / 4, 0.0], [m / 4, m], [0.0, m], [m, m]]
