"""Typed errors of orthowatch: the hierarchy, defect names, vertex indices and robustness.

Every invalid polygon raises InvalidPolygonError (NotMonotoneError for a simple polygon that is
not x-monotone) whose ``defect`` names what is wrong and whose ``vertex`` is an index into the
caller's input (docs/definitions.md, "How orthowatch applies them").
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely.geometry as sg
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import orthowatch
from orthowatch import (
    InvalidArgumentError,
    InvalidPolygonError,
    InvalidStartError,
    NotMonotoneError,
    NotPathPolygonError,
    OrthowatchError,
    reference,
)

from tests.oracles.brute_coverage import covers  # independent exact checker, no orthowatch code
from tests.support.shapes import NEITHER

U = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
NAN, INF = float("nan"), float("inf")

# A word each message must contain for its defect.
KEYWORD = {
    "too_few_vertices": "at least 4",
    "non_finite": "non-finite",
    "not_axis_parallel": "not axis-parallel",
    "spike": "spike",
    "self_intersection": "not simple",
    "not_monotone": "not x-monotone",
    "not_path_polygon": "not a path polygon",
}


# ---------------------------------------------------------------------------------------------
# Hierarchy
# ---------------------------------------------------------------------------------------------


def test_exception_hierarchy():
    assert issubclass(OrthowatchError, Exception)
    for cls in (InvalidPolygonError, NotMonotoneError, InvalidStartError, InvalidArgumentError):
        assert issubclass(cls, OrthowatchError)
        assert issubclass(cls, ValueError)
    assert issubclass(NotMonotoneError, InvalidPolygonError)
    assert not issubclass(InvalidStartError, InvalidPolygonError)
    assert not issubclass(InvalidArgumentError, InvalidPolygonError)
    assert not issubclass(InvalidPolygonError, NotMonotoneError)
    assert NotMonotoneError.defect == "not_monotone"
    # all exported at the top level, and the same objects as in orthowatch._errors
    from orthowatch import _errors

    for name in ("OrthowatchError", "InvalidPolygonError", "NotMonotoneError",
                 "InvalidStartError", "InvalidArgumentError"):
        assert getattr(orthowatch, name) is getattr(_errors, name)
        assert name in orthowatch.__all__


# ---------------------------------------------------------------------------------------------
# Independent helpers
# ---------------------------------------------------------------------------------------------


def _fmt(v: float) -> str:
    return format(float(v), ".17g")


def _contact_endpoints(verts):
    """Indices of the endpoints of all pairs of non-adjacent edges that share a point (brute
    force over closed axis-parallel segments; the ring has no repeated or collinear vertices)."""
    n = len(verts)
    edges = [(verts[i], verts[(i + 1) % n]) for i in range(n)]

    def meet(e, f):
        (ax, ay), (bx, by) = e
        (cx, cy), (dx, dy) = f
        return (max(min(ax, bx), min(cx, dx)) <= min(max(ax, bx), max(cx, dx))
                and max(min(ay, by), min(cy, dy)) <= min(max(ay, by), max(cy, dy)))

    out = set()
    for i in range(n):
        for j in range(i + 1, n):
            if (i + 1) % n == j or (j + 1) % n == i:
                continue
            if meet(edges[i], edges[j]):
                out |= {i, (i + 1) % n, j, (j + 1) % n}
    return out


def _catch(verts, **kw):
    """The error of the paper's method, which takes only path polygons and monotone ones (auto
    and the heuristic take every simple polygon, so they raise only for the other defects)."""
    kw.setdefault("algorithm", "paper")
    with pytest.raises(InvalidPolygonError) as info:
        orthowatch.solve(verts, **kw)
    return info.value


def _check_error(err, verts, defect):
    assert err.defect == defect
    msg = str(err)
    assert KEYWORD[defect] in msg, msg
    if defect == "not_monotone":
        assert type(err) is NotMonotoneError
    elif defect == "not_path_polygon":
        assert type(err) is NotPathPolygonError and isinstance(err, NotMonotoneError)
    else:
        assert type(err) is InvalidPolygonError
    assert isinstance(err, ValueError) and isinstance(err, OrthowatchError)
    if defect == "too_few_vertices":
        assert err.vertex is None
        return
    assert type(err.vertex) is int and 0 <= err.vertex < len(verts)
    assert f"vertex {err.vertex}" in msg, msg
    if defect not in ("non_finite", "self_intersection"):  # these print the index only
        x, y = verts[err.vertex]
        assert f"({_fmt(x)}, {_fmt(y)})" in msg, msg  # the message shows the caller's vertex


# ---------------------------------------------------------------------------------------------
# Each invalid input of the issue
# ---------------------------------------------------------------------------------------------

DIAGONAL = [(0, 0), (2, 0), (2, 2), (1, 3), (0, 2)]  # only edge 2-3 is diagonal
# Two crossing rectangles drawn as one ring: edges 0-1 and 3-4 cross at (1, 0), and more.
CROSSING = [(0, 0), (2, 0), (2, 2), (1, 2), (1, -1), (3, -1), (3, 1), (0, 1)]
# Two squares that touch at the corner (2, 2): vertices 2 and 6 are the same point.
PINCH = [(0, 0), (2, 0), (2, 2), (4, 2), (4, 4), (2, 4), (2, 2), (0, 2)]
# A square with an inner loop whose corner (2, 2) (vertices 4 and 8) touches itself.
LOOP_TOUCH = [(0, 0), (4, 0), (4, 4), (2, 4), (2, 2), (3, 2), (3, 3), (2, 3), (2, 2),
              (1, 2), (1, 4), (0, 4)]
# A zero-width spike: the boundary goes out to (3, 1) (vertex 3) and straight back.
SPIKE = [(0, 0), (2, 0), (2, 1), (3, 1), (2, 1), (2, 2), (0, 2)]
SPIKE_UP = [(0, 0), (2, 0), (2, 2), (1, 2), (1, 3), (1, 2), (0, 2)]  # tip (1, 3), vertex 4
# C shapes: a notch cut into one side; a vertical line through the notch meets P twice.
C_RIGHT = [(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (3, 2), (3, 3), (0, 3)]
C_LEFT = [(0, 0), (3, 0), (3, 3), (0, 3), (0, 2), (2, 2), (2, 1), (0, 1)]
# A simple spiral (checked in test_spiral_and_c_shapes_are_simple_but_not_monotone).
SPIRAL = [(0, 0), (5, 0), (5, 5), (1, 5), (1, 2), (3, 2), (3, 3), (2, 3), (2, 4), (4, 4),
          (4, 1), (0, 1)]
# C shapes and spirals are path polygons, which solve accepts; these are not: a spine with three
# arms (to the right, or mirrored), whose spine rectangle has three neighbours.
E_RIGHT = [(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (3, 2), (3, 3), (1, 3), (1, 4), (3, 4),
           (3, 5), (0, 5)]
E_LEFT = [(-x, y) for x, y in E_RIGHT][::-1]


def _vertical_line_pieces(verts, x):
    """Number of pieces in which the vertical line at x meets P (shapely, independent)."""
    cut = sg.Polygon(verts).intersection(sg.LineString([(x, -100), (x, 100)]))
    return len(getattr(cut, "geoms", [cut]))


def test_spiral_and_c_shapes_are_simple_but_not_monotone():
    # So that "not x-monotone" (and not "not simple") is the right answer for them.
    for verts, x in ((SPIRAL, 1.5), (C_RIGHT, 2), (C_LEFT, 1)):
        assert _contact_endpoints(verts) == set()
        assert sg.Polygon(verts).is_valid
        assert _vertical_line_pieces(verts, x) >= 2
    assert _vertical_line_pieces(U, 1.5) == 1  # while U is x-monotone


def test_too_few_vertices():
    for verts in ([(0, 0), (1, 0), (1, 1)], [], [(0, 0)], [(0, 0)] * 5,
                  [(0, 0), (1, 0), (2, 0), (3, 0)]):
        err = _catch(np.array(verts, dtype=np.float64).reshape(-1, 2))
        _check_error(err, verts, "too_few_vertices")


def test_diagonal_edge():
    err = _catch(DIAGONAL)
    _check_error(err, DIAGONAL, "not_axis_parallel")
    assert err.vertex in (2, 3)  # an end of the only diagonal edge


def test_diagonal_closing_edge():
    verts = [(0, 0), (2, 0), (2, 2), (1, 2)]  # the closing edge 3-0 is diagonal
    err = _catch(verts)
    _check_error(err, verts, "not_axis_parallel")
    assert err.vertex in (3, 0)


@pytest.mark.parametrize("verts", [CROSSING, PINCH, LOOP_TOUCH], ids=["crossing", "pinch", "loop"])
def test_self_intersection(verts):
    err = _catch(verts)
    _check_error(err, verts, "self_intersection")
    assert err.vertex in _contact_endpoints(verts)


@pytest.mark.parametrize("verts,dup", [(PINCH, {2, 6}), (LOOP_TOUCH, {4, 8})], ids=["pinch", "loop"])
def test_duplicate_vertex_touching_another_edge_is_named(verts, dup):
    # The touching point is a vertex used twice; the error names one of the two occurrences.
    err = _catch(verts)
    assert err.defect == "self_intersection" and err.vertex in dup


@pytest.mark.parametrize("value", [NAN, INF, -INF], ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("index,coord", [(0, 0), (2, 1), (7, 0), (7, 1)])
def test_non_finite(value, index, coord):
    verts = [list(map(float, p)) for p in U]
    verts[index][coord] = value
    err = _catch(np.array(verts))
    _check_error(err, verts, "non_finite")
    assert err.vertex == index


def test_non_finite_is_reported_before_other_defects():
    verts = [list(map(float, p)) for p in DIAGONAL]
    verts[4][1] = NAN
    err = _catch(verts)
    assert err.defect == "non_finite" and err.vertex == 4


@pytest.mark.parametrize("verts,tip", [(SPIKE, 3), (SPIKE_UP, 4)], ids=["right", "up"])
def test_zero_width_spike(verts, tip):
    err = _catch(verts)
    _check_error(err, verts, "spike")
    assert err.vertex == tip


@pytest.mark.parametrize("shift", range(len(SPIKE)))
def test_spike_at_every_position_including_the_seam(shift):
    verts = SPIKE[shift:] + SPIKE[:shift]
    tip = (3 - shift) % len(SPIKE)
    assert verts[tip] == (3, 1)
    err = _catch(verts)
    _check_error(err, verts, "spike")
    assert err.vertex == tip


@pytest.mark.parametrize("verts", [E_RIGHT, E_LEFT], ids=["E_right", "E_left"])
def test_not_monotone_and_not_a_path_polygon(verts):
    # The E is y-monotone (orientation="auto" solves it with x and y swapped, see
    # test_orientation.py); in the frame as given its vertical decomposition is not a path.
    for form in (verts, verts[::-1], np.array(verts, dtype=np.float64)):
        err = _catch(form, orientation="x")
        _check_error(err, list(form), "not_path_polygon")


def test_neither_frame_applies():
    err = _catch(NEITHER)
    x_err = _catch(NEITHER, orientation="x")
    y_err = _catch(NEITHER, orientation="y")
    for e in (err, x_err, y_err):
        assert isinstance(e, NotPathPolygonError) and e.defect == "not_path_polygon"
    assert err.vertex == x_err.vertex
    assert str(err).startswith(str(x_err)) and "nor is it y-monotone" in str(err)
    assert "of its horizontal decomposition has 3 neighbours" in str(y_err)
    assert str(err).endswith(str(y_err))


def test_not_path_polygon_vertex_is_on_the_spine():
    # The spine [0,1] x [0,5] (mirrored: [-1,0] x [0,5]) has the three arms as neighbours; the
    # named vertex lies on its boundary.
    for verts in (E_RIGHT, E_LEFT):
        x, y = verts[_catch(verts, orientation="x").vertex]
        assert abs(x) <= 1 and 0 <= y <= 5


@pytest.mark.parametrize("verts", [C_RIGHT, C_LEFT, SPIRAL], ids=["C_right", "C_left", "spiral"])
def test_path_polygons_that_are_not_monotone_are_solved(verts):
    for visibility in ("rect", "axis"):
        route = orthowatch.solve(verts, visibility=visibility)
        assert covers(verts, route.points.tolist(), visibility)


# ---------------------------------------------------------------------------------------------
# Vertex indices are indices in the caller's input, also after normalisation
# ---------------------------------------------------------------------------------------------

NAMED_CASES = {
    "diagonal": (DIAGONAL, "not_axis_parallel"),
    "crossing": (CROSSING, "self_intersection"),
    "pinch": (PINCH, "self_intersection"),
    "loop": (LOOP_TOUCH, "self_intersection"),
    "spike": (SPIKE, "spike"),
    "spike_up": (SPIKE_UP, "spike"),
    "E_right": (E_RIGHT, "not_path_polygon"),
    "E_left": (E_LEFT, "not_path_polygon"),
}


def _variants(verts):
    """Inputs with the same polygon, each with a map from an original index to the indices of the
    same vertex (its copies) in the new input."""
    n = len(verts)
    mid = tuple((a + b) / 2 for a, b in zip(verts[0], verts[1]))
    return {
        # a repeated first vertex: every later vertex moves up by one (the first copy is kept)
        "repeat_first": ([verts[0]] + list(verts), lambda i: {0, 1} if i == 0 else {i + 1}),
        # the GeoJSON closing vertex
        "closed": (list(verts) + [verts[0]], lambda i: {0, n} if i == 0 else {i}),
        # a collinear middle vertex on edge 0-1
        "collinear": ([verts[0], mid] + list(verts[1:]), lambda i: {0} if i == 0 else {i + 1}),
        # every vertex twice
        "doubled": ([p for p in verts for _ in (0, 1)], lambda i: {2 * i, 2 * i + 1}),
        # repeats at the end and a closing vertex
        "tail": (list(verts) + [verts[-1], verts[-1], verts[0]],
                 lambda i: {0, n + 2} if i == 0 else ({n - 1, n, n + 1} if i == n - 1 else {i})),
    }, n


@pytest.mark.parametrize("variant", ["repeat_first", "closed", "collinear", "doubled", "tail"])
@pytest.mark.parametrize("case", sorted(NAMED_CASES))
def test_vertex_index_is_in_the_callers_input(case, variant):
    verts, defect = NAMED_CASES[case]
    base = _catch(verts, orientation="x")  # the E's are y-monotone: pin the frame as given
    variants, _ = _variants(verts)
    new_verts, index_map = variants[variant]
    err = _catch(new_verts, orientation="x")
    assert err.defect == defect == base.defect
    assert type(err) is type(base)
    assert err.vertex in index_map(base.vertex), (base.vertex, err.vertex)
    assert tuple(new_verts[err.vertex]) == tuple(verts[base.vertex])
    _check_error(err, new_verts, defect)


# ---------------------------------------------------------------------------------------------
# Start point and options
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "start",
    [(0.5, 0.5), (1.5, 2), (10, 10), (-1, 0), (1.5, 3), (3, 3.5)],
    ids=["interior", "in_notch", "far", "left_of_P", "notch_top", "above_corner"],
)
def test_start_not_on_boundary(start):
    """The paper's method takes boundary starts; the exact programmes, auto and the heuristic
    take any point of P, so they raise only for a start outside P. Every message names the
    point."""
    point = f"({_fmt(start[0])}, {_fmt(start[1])})"
    inside = start == (0.5, 0.5)
    with pytest.raises(InvalidStartError) as info:
        orthowatch.solve(U, start=start, algorithm="paper")
    expected = " is not on the boundary of the polygon (it is inside)" if inside else \
        " is not in the polygon"
    assert str(info.value) == f"start point {point}{expected}"
    assert isinstance(info.value, ValueError)
    for algorithm in ("optimal", "auto", "heuristic"):
        if inside:
            route = orthowatch.solve(U, start=start, algorithm=algorithm)
            assert route.points[0].tolist() == list(start)
            assert covers(U, route.points.tolist(), "rect")
            continue
        with pytest.raises(InvalidStartError) as info:
            orthowatch.solve(U, start=start, algorithm=algorithm)
        assert f"start point {point} is not in the polygon" == str(info.value)


@pytest.mark.parametrize(
    "start", [(NAN, 0), (0, NAN), (NAN, NAN), (INF, 0), (0, -INF), (np.nan, 3)],
    ids=["nan_x", "nan_y", "nan_both", "inf_x", "-inf_y", "np_nan"],
)
def test_start_not_finite(start):
    with pytest.raises(InvalidStartError) as info:
        orthowatch.solve(U, start=start)
    assert "non-finite" in str(info.value)


@pytest.mark.parametrize("start", [(1, 2, 3), (1,), ()], ids=["three", "one", "empty"])
def test_start_not_a_point(start):
    with pytest.raises(InvalidStartError):
        orthowatch.solve(U, start=start)


def test_start_on_boundary_is_accepted():
    # Vertices, edge interiors, the notch's edges, and a removed collinear vertex's position.
    for start in [(0, 0), (3, 3), (1.5, 0), (3, 1.5), (1.5, 1), (1, 2), (2, 2.5), (0, 3)]:
        r = orthowatch.solve(U, start=start)
        assert r.points[0].tolist() == [float(start[0]), float(start[1])]


@pytest.mark.parametrize("visibility", ["RECT", "r", "weak", "", None, 1])
def test_unknown_visibility(visibility):
    with pytest.raises(InvalidArgumentError) as info:
        orthowatch.solve(U, visibility=visibility)
    assert "visibility" in str(info.value)


@pytest.mark.parametrize("algorithm", ["Paper", "exact", "", None])
def test_unknown_algorithm(algorithm):
    with pytest.raises(InvalidArgumentError) as info:
        orthowatch.solve(U, algorithm=algorithm)
    assert "algorithm" in str(info.value)


# ---------------------------------------------------------------------------------------------
# A large non-monotone polygon is classified in O(n log n)
# ---------------------------------------------------------------------------------------------


def _comb(teeth: int, ragged: bool = False, tips=None) -> np.ndarray:
    """A comb with a spine [0, 1] x [0, 2 teeth - 1] and teeth [1, tip_j] x [2j, 2j + 1] open to
    the right (4 * teeth vertices, counter-clockwise). tip_j = 3, or 3 + j % 7 when ragged, or
    the given tips (each >= 2)."""
    j = np.arange(teeth, dtype=np.int64)
    if tips is not None:
        tip = np.array(tips, dtype=np.int64)
    else:
        tip = 3 + (j % 7 if ragged else 0 * j)
    pts = np.empty((4 * teeth, 2), dtype=np.int64)
    pts[0] = (0, 0)
    pts[1] = (tip[0], 0)
    k = np.arange(teeth - 1, dtype=np.int64)
    body = np.empty((teeth - 1, 4, 2), dtype=np.int64)
    body[:, 0] = np.stack([tip[k], 2 * k + 1], axis=1)  # up the tip of tooth k
    body[:, 1] = np.stack([np.ones_like(k), 2 * k + 1], axis=1)  # back to the spine
    body[:, 2] = np.stack([np.ones_like(k), 2 * k + 2], axis=1)  # up the gap
    body[:, 3] = np.stack([tip[k + 1], 2 * k + 2], axis=1)  # out along tooth k + 1
    pts[2:-2] = body.reshape(-1, 2)
    pts[-2] = (tip[-1], 2 * teeth - 1)
    pts[-1] = (0, 2 * teeth - 1)
    return pts


def test_comb_helper_is_a_simple_comb():
    small = _comb(3)
    assert small.tolist() == [[0, 0], [3, 0], [3, 1], [1, 1], [1, 2], [3, 2], [3, 3], [1, 3],
                              [1, 4], [3, 4], [3, 5], [0, 5]]
    for c in (_comb(3), _comb(5, ragged=True)):
        assert _contact_endpoints([tuple(p) for p in c.tolist()]) == set()


@pytest.mark.parametrize("ragged", [False, True], ids=["even", "ragged"])
@pytest.mark.parametrize("mirror", [False, True], ids=["open_right", "open_left"])
def test_large_comb_is_rejected_as_not_monotone(ragged, mirror):
    comb = _comb(25_000, ragged=ragged)  # 10^5 vertices
    assert len(comb) == 10**5
    if mirror:
        comb = np.ascontiguousarray(comb * np.array([-1, 1]))
    with pytest.raises(NotMonotoneError) as info:  # a NotPathPolygonError: the spine has 25k arms
        orthowatch.solve(comb, orientation="x", algorithm="paper")  # (it is y-monotone)
    err = info.value
    assert err.defect == "not_path_polygon" and 0 <= err.vertex < len(comb)
    x, y = comb[err.vertex]
    assert f"vertex {err.vertex} ({_fmt(x)}, {_fmt(y)})" in str(err)


def test_large_comb_with_a_crossing_is_a_self_intersection():
    comb = _comb(25_000)
    # Move the spine's edge from x = 0 to x = 2: the bottom and top edges now start at x = 2 and
    # the closing edge x = 2 (still vertical) cuts through every tooth.
    comb[0, 0] = comb[-1, 0] = 2
    with pytest.raises(InvalidPolygonError) as info:
        orthowatch.solve(comb)
    assert type(info.value) is InvalidPolygonError
    assert info.value.defect == "self_intersection"
    assert 0 <= info.value.vertex < len(comb)


# ---------------------------------------------------------------------------------------------
# Robustness: random axis-parallel walks
# ---------------------------------------------------------------------------------------------

COORD = st.integers(-4, 4)


@st.composite
def alternating_walks(draw):
    """Rings whose edges alternate horizontal and vertical (4-12 vertices), any shape."""
    k = draw(st.integers(2, 6))
    xs = draw(st.lists(COORD, min_size=k, max_size=k))
    ys = draw(st.lists(COORD, min_size=k, max_size=k))
    pts = []
    for j in range(k):
        pts.append((xs[j], ys[j]))
        pts.append((xs[(j + 1) % k], ys[j]))
    rot = draw(st.integers(0, 2 * k - 1))
    return pts[rot:] + pts[:rot]


@st.composite
def free_walks(draw):
    """4-12 vertices, each step along a random axis (repeats, collinear points, spikes)."""
    n = draw(st.integers(4, 12))
    pts = [(draw(COORD), draw(COORD))]
    for _ in range(n - 2):
        x, y = pts[-1]
        pts.append((draw(COORD), y) if draw(st.booleans()) else (x, draw(COORD)))
    (lx, ly), (fx, fy) = pts[-1], pts[0]
    pts.append(draw(st.sampled_from([(lx, fy), (fx, ly)])))  # closes axis-parallel
    return pts


_SMALL_VALID = [
    [tuple(int(c) for c in p) for p in orthowatch.generate(slabs=m, seed=s)]
    for m in range(1, 5) for s in range(40)
]
_SMALL_VALID = [p for p in _SMALL_VALID if len(p) <= 12]


@st.composite
def moved_edges(draw):
    """A valid x-monotone polygon with one edge shifted sideways (stays axis-parallel)."""
    pts = list(draw(st.sampled_from(_SMALL_VALID)))
    n = len(pts)
    i = draw(st.integers(0, n - 1))
    j = (i + 1) % n
    delta = draw(st.integers(-4, 4))
    axis = 1 if pts[i][1] == pts[j][1] else 0  # a horizontal edge moves in y, a vertical in x
    for v in (i, j):
        p = list(pts[v])
        p[axis] += delta
        pts[v] = tuple(p)
    return pts


@st.composite
def small_combs(draw):
    """Combs of 1-3 teeth (4-12 vertices), mirrored and/or transposed: open to the right or left
    (simple, not x-monotone), or teeth up/down after transposing (x-monotone)."""
    teeth = draw(st.integers(1, 3))
    tips = draw(st.lists(st.integers(2, 5), min_size=teeth, max_size=teeth))
    c = _comb(teeth, tips=tips)
    if draw(st.booleans()):
        c = c * np.array([-1, 1])
    if draw(st.booleans()):
        c = c[:, ::-1]
    rot = draw(st.integers(0, len(c) - 1))
    return [tuple(int(v) for v in p) for p in np.roll(c, rot, axis=0)]


@settings(max_examples=1000, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(alternating_walks(), free_walks(), moved_edges(), small_combs()),
       st.sampled_from(["rect", "axis"]))
def test_random_walks_solve_or_raise_invalid_polygon(verts, visibility):
    assert 4 <= len(verts) <= 12
    try:
        route = orthowatch.solve(verts, visibility=visibility, algorithm="paper")
    except InvalidPolygonError as err:  # NotMonotoneError included
        assert err.defect in KEYWORD
        assert isinstance(err, NotMonotoneError) == (err.defect in ("not_monotone",
                                                                    "not_path_polygon"))
        _check_error(err, verts, err.defect)
        with pytest.raises(ValueError):  # the independent reference rejects it too
            reference.solve(verts, visibility=visibility)
        return
    # Accepted: the route must cover P (exact brute force); where the frame it was found in is a
    # monotone one it must also be the reference's route in that frame (path polygons that are
    # not monotone have no reference).
    assert covers(verts, route.points.tolist(), visibility)
    try:
        ref = reference.solve(verts, visibility=visibility, orientation=route.orientation)
    except ValueError as err:
        assert "not x-monotone" in str(err)
        return
    assert route.points.tolist() == [list(p) for p in ref.points]
    assert route.bends == ref.bends and route.length == float(ref.length)
    assert covers(verts, route.points.tolist(), visibility)
