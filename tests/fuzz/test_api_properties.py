"""Hypothesis properties of orthowatch's Python API on generated and hostile input (issue 23).

The promise of docs/reference/hostile-inputs.md, checked on every generated input: a call either
raises one of orthowatch's typed errors (a subclass of OrthowatchError: the specific class, and
InvalidPolygonError's ``defect``, ``ring`` and ``vertex``, wherever the input's defect is known in
advance) or returns an answer that an independent check accepts. Never another exception type,
never a crash. The independent checks:

- the brute force of tests/oracles/brute_coverage.py, which shares no code with orthowatch,
  decides which generated rings are polygons (its own validation) and where a point lies
  (boundary, interior, outside or in a hole); orthowatch must accept exactly those polygons,
  refuse every start outside P and take every start in P;
- every route of ``orthowatch.solve`` covers P by ``orthowatch.verify`` (CGAL, exact), begins at
  the start it was given, is a route as returned (axis-parallel, no repeated or straight-through
  points, bends = points - 2, the length summed exactly and rounded once), and has at least
  ``orthowatch.bends_lower_bound(P, start)`` bends;
- a clearance route keeps its footprint inside P (``verify(..., clearance=r).keeps_clearance``)
  and covers P exactly when ``Route.unseen`` is empty; a ClearanceError's witness is a point of P;
- ``orthowatch.covers`` (CGAL-free) agrees with ``orthowatch.verify`` and with the brute force on
  arbitrary axis-parallel routes, in P or not (both refusing with InvalidRouteError is agreement);
- every container of the same polygon (lists, tuples, numpy arrays of every exact dtype, views,
  GeoJSON, ``__geo_interface__``) gives the same route, and every malformed one a typed error;
- the erosion's pieces are polygons the robot fits on; a grid's polygon is exactly its free
  cells; the writers' output reads back as the same points.

tests/conftest.py verifies every route ``orthowatch.solve`` returns as well; the checks here are
explicit anyway, and go further (start, bound, shape, length).

Inputs are small (up to 16 vertices a ring, up to 2 holes, small integer or half-integer
coordinates, plus hostile values: NaN, infinities, -0.0, 1e308, 5e-324, Python integers beyond
the doubles), and the exact programmes get ``max_steps=2000`` and ``time_limit=0.5``, so that no
example is slow. Settings are deterministic for CI (derandomize, no database);
ORTHOWATCH_SWEEP=full runs 20 times the examples (tests/support/sweep.py).

The defects these properties found are kept as plain regression tests at the end of the file,
each marked FOUND:, and their triggers are among the strategies' values too.
"""

from __future__ import annotations

import json
import math
import random
from collections import Counter
from decimal import Decimal
from fractions import Fraction
from typing import Any, Callable, List, Optional, Sequence, Tuple

import numpy as np
import pytest
import shapely.geometry
from hypothesis import HealthCheck, given, settings, strategies as st

import orthowatch
from tests.oracles import brute_coverage
from tests.oracles.polyominoes import point_in_polygon
from tests.support import floor_shapes, holed_shapes
from tests.support.sweep import examples

Point = Tuple[float, float]
Ring = List[Point]

# The exact programmes' limits in every call that takes them, so that no example is slow.
LIMITS = {"max_steps": 2000, "time_limit": 0.5}
GEOMETRIC_DEFECTS = {"too_few_vertices", "non_finite", "not_axis_parallel", "spike",
                     "self_intersection", "rings_touch", "hole_outside"}
SOLVER_FUNCTIONS = {row["function"] for row in orthowatch.solver_table()}


def fuzz(sample: int) -> Callable:
    # too_slow: drawing a case may call orthowatch.generate or solve, which Hypothesis times too
    return settings(max_examples=examples(sample), deadline=None, database=None,
                    derandomize=True, suppress_health_check=[HealthCheck.too_slow])


# ---------------------------------------------------------------------------------------------
# Calling, and what the oracles say
# ---------------------------------------------------------------------------------------------


def require(seen: Counter, *outcomes: str) -> None:
    """Each of these outcomes happened at least once: the property did not pass vacuously."""
    missing = [o for o in outcomes if not seen[o]]
    assert not missing, f"never seen: {missing}; seen: {dict(seen)}"


def label(error: Optional[Exception]) -> str:
    return "route" if error is None else type(error).__name__


def attempt(call: Callable, *args: Any, **kwargs: Any) -> Tuple[Any, Optional[Exception]]:
    """(result, None), or (None, the OrthowatchError raised). Any other exception propagates,
    which fails the test: that is the property."""
    try:
        return call(*args, **kwargs), None
    except orthowatch.OrthowatchError as error:
        return None, error


def oracle_rings(polygon: Any) -> Optional[list]:
    """The brute force's normalised rings of P (Fractions), or None when its own validation,
    independent of orthowatch, refuses P. It reads vertex lists and {"vertices", "holes"}; a
    GeoJSON Polygon is given to it as the latter."""
    if isinstance(polygon, dict) and "coordinates" in polygon:
        outer, *holes = polygon["coordinates"]
        polygon = {"vertices": outer, "holes": holes}
    try:
        return brute_coverage._parse_polygon(polygon)
    except ValueError:
        return None


def on_segment(p, a, b) -> bool:
    return (min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]))


def place(point: Sequence[float], rings: list) -> str:
    """Where an exact point lies in the closed P of the oracle's rings: "boundary", "interior"
    or "outside" (inside a hole is "outside"; its boundary is "boundary")."""
    p = (Fraction(point[0]), Fraction(point[1]))
    if any(on_segment(p, r[k], r[(k + 1) % len(r)]) for r in rings for k in range(len(r))):
        return "boundary"
    outer, *holes = rings
    if point_in_polygon(p, outer) and not any(point_in_polygon(p, h) for h in holes):
        return "interior"
    return "outside"


def rounded(value: Fraction) -> float:
    """The double nearest an exact value, infinite beyond the doubles (as Route.length is)."""
    try:
        return float(value)
    except OverflowError:
        return math.copysign(math.inf, value)


def exact_points(points: Any) -> List[Tuple[Fraction, Fraction]]:
    return [(Fraction(x), Fraction(y)) for x, y in np.asarray(points, dtype=np.float64).tolist()]


def direction(a, b) -> Tuple[int, int]:
    return ((b[0] > a[0]) - (b[0] < a[0]), (b[1] > a[1]) - (b[1] < a[1]))


def check_route(polygon: Any, route: orthowatch.Route, *, visibility: str,
                algorithm: str = "auto", start: Optional[Point] = None,
                clearance: Optional[float] = None) -> orthowatch.Coverage:
    """Every check an independent party can make of a returned route; returns verify's
    answer."""
    points = route.points
    assert points.dtype == np.float64 and points.ndim == 2 and points.shape[1] == 2
    assert len(points) >= 1 and np.isfinite(points).all()
    if start is not None:
        assert points[0].tolist() == [float(start[0]), float(start[1])], (start, points)
    pts = exact_points(points)
    for a, b in zip(pts, pts[1:]):  # axis-parallel, no repeated point
        assert a != b and (a[0] == b[0] or a[1] == b[1]), pts
    for a, b, c in zip(pts, pts[1:], pts[2:]):  # every middle point turns (a U-turn counts)
        assert direction(a, b) != direction(b, c), pts
    assert route.bends == max(len(pts) - 2, 0)
    exact_length = sum((abs(b[0] - a[0]) + abs(b[1] - a[1]) for a, b in zip(pts, pts[1:])),
                       Fraction(0))
    assert route.length == rounded(exact_length)
    assert route.visibility == visibility
    assert route.algorithm in ("paper", "heuristic", "optimal") and route.orientation in "xy"
    assert algorithm == "auto" or route.algorithm == algorithm
    assert route.solver in SOLVER_FUNCTIONS
    coverage = orthowatch.verify(polygon, route, visibility=visibility, clearance=clearance)
    if clearance is None:
        assert coverage.covers, (coverage.witness, points.tolist())
        assert route.clearance is None and route.unseen == ()
    else:
        assert route.clearance == clearance and not route.proven_optimal
        assert coverage.keeps_clearance is True, coverage.clearance_violation
        assert coverage.covers == (len(route.unseen) == 0), (coverage.witness, route.unseen)
    if coverage.covers:  # the bound holds for every covering route from the same start
        assert route.bends >= orthowatch.bends_lower_bound(polygon, start)
        assert 0 <= route.bends_lower_bound <= route.bends
    return coverage


def expected_solve_errors(algorithm: str, where: Optional[str]) -> tuple:
    """The typed errors solve may raise on a valid polygon, given where its start lies (None:
    no start). Everything else it must answer with a route."""
    allowed: List[type] = []
    if algorithm == "optimal":
        allowed.append(orthowatch.StepLimitError)  # max_steps=2000 stops most searches
    if algorithm == "paper":
        allowed.append(orthowatch.NotMonotoneError)  # its class: monotone and path polygons
        if where == "interior":
            allowed.append(orthowatch.InvalidStartError)  # the fixed variant: on the boundary
    if where == "outside":
        # A start outside P is always refused; paper may refuse the polygon first.
        allowed = [orthowatch.InvalidStartError] + (
            [orthowatch.NotMonotoneError] if algorithm == "paper" else [])
    return tuple(allowed)


def assert_solve_outcome(polygon: Any, rings: list, *, visibility: str, algorithm: str,
                         start: Optional[Point], **options: Any) -> str:
    """solve on a polygon the oracle accepts: a checked route, or one of the errors the
    algorithm and the start's place allow (an outside start must be refused). Returns what
    happened: "route" or the error's class name."""
    where = None if start is None else place(start, rings)
    limits = LIMITS if algorithm in ("auto", "optimal") else {}
    route, error = attempt(orthowatch.solve, polygon, visibility=visibility, algorithm=algorithm,
                           start=start, **limits, **options)
    allowed = expected_solve_errors(algorithm, where)
    if where == "outside":
        assert isinstance(error, allowed), (error, start)
    elif error is not None:
        assert isinstance(error, allowed), (error, algorithm, start, where)
    else:
        check_route(polygon, route, visibility=visibility, algorithm=algorithm, start=start)
    return label(error)


# ---------------------------------------------------------------------------------------------
# Strategies: rings, polygons with holes, starts
# ---------------------------------------------------------------------------------------------


def alternating(xs: Sequence[float], ys: Sequence[float]) -> Ring:
    """The axis-parallel closed walk through (x_k, y_k), (x_k+1, y_k): every edge alternates
    horizontal and vertical, so only simplicity (and degeneracy) can be wrong."""
    m = len(xs)
    ring: Ring = []
    for k in range(m):
        ring += [(xs[k], ys[k]), (xs[(k + 1) % m], ys[k])]
    return ring


def as_alternating(ring: Ring) -> Tuple[list, list]:
    """The (xs, ys) of a valid ring whose edges alternate, starting with a horizontal one."""
    if ring[0][1] != ring[1][1]:
        ring = ring[1:] + ring[:1]
    return [p[0] for p in ring[0::2]], [p[1] for p in ring[0::2]]


def scaled(values: Sequence[int], scale: int) -> List[float]:
    # scale 2 halves the integers: half-integers, exact doubles (Python ints stay ints at 1)
    return [v / 2 if scale == 2 else v for v in values]


@st.composite
def random_walk_rings(draw) -> Ring:
    m = draw(st.integers(2, 8))
    scale = draw(st.sampled_from([1, 2]))
    coordinate = st.integers(0, 8)
    xs = draw(st.lists(coordinate, min_size=m, max_size=m))
    ys = draw(st.lists(coordinate, min_size=m, max_size=m))
    return alternating(scaled(xs, scale), scaled(ys, scale))


@st.composite
def valid_rings(draw) -> Ring:
    """A valid polygon without holes: x-monotone (generate(slabs=...)), a small general floor
    (tests/support/floor_shapes.py) or a small office plan (generate(kind="office"))."""
    source = draw(st.sampled_from(["monotone", "monotone", "floor", "office"]))
    seed = draw(st.integers(0, 10**6))
    if source == "monotone":
        ring = orthowatch.generate(slabs=draw(st.integers(1, 6)), seed=seed).tolist()
    elif source == "floor":
        ring = floor_shapes.general_floor(random.Random(seed))[1]
    else:  # the "straight" layout keeps it small (4 to 20 vertices) and fast
        ring = orthowatch.generate(8, kind="office", layout="straight", seed=seed).tolist()
    if draw(st.booleans()):  # half-integer coordinates
        ring = [(x / 2, y / 2) for x, y in ring]
    return [tuple(p) for p in ring]


@st.composite
def mutated_rings(draw) -> Ring:
    """A valid ring with one of its x or y values moved: still axis-parallel, often no longer
    simple (a crossing, a touch, a spike, a collapse)."""
    xs, ys = as_alternating(draw(valid_rings()))
    values = draw(st.sampled_from([xs, ys]))
    k = draw(st.integers(0, len(values) - 1))
    values[k] = draw(st.sampled_from(sorted(set(xs + ys)) + [values[k] + 0.5, values[k] - 1]))
    return alternating(xs, ys)


@st.composite
def noisy_rings(draw) -> Ring:
    """A valid ring in another presentation that normalises back to it: turned around,
    started elsewhere, with repeated vertices, collinear middle vertices or a closing vertex."""
    ring = list(draw(valid_rings()))
    if draw(st.booleans()):
        ring.reverse()
    shift = draw(st.integers(0, len(ring) - 1))
    ring = ring[shift:] + ring[:shift]
    for _ in range(draw(st.integers(0, 2))):
        k = draw(st.integers(0, len(ring) - 1))
        a, b = ring[k], ring[(k + 1) % len(ring)]
        extra = draw(st.sampled_from(["repeat", "midpoint"]))
        middle = a if extra == "repeat" else ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
        ring.insert(k + 1, middle)
    if draw(st.booleans()):
        ring.append(ring[0])
    return ring


@st.composite
def diagonal_rings(draw) -> Ring:
    """A valid ring with one vertex moved off its two edges' lines: a diagonal edge."""
    ring = list(draw(valid_rings()))
    k = draw(st.integers(0, len(ring) - 1))
    ring[k] = (ring[k][0] + 0.25, ring[k][1] + 0.25)
    return ring


def walk_rings():
    return st.one_of(random_walk_rings(), mutated_rings(), noisy_rings(), valid_rings())


@st.composite
def pillar(draw, size: int) -> Tuple[int, int, int, int]:
    """A rectangular hole x0, y0, x1, y1: inside the square [0, size]^2 and off its boundary,
    or anywhere near it (touching, crossing, outside)."""
    w, h = draw(st.integers(1, 2)), draw(st.integers(1, 2))
    if draw(st.integers(0, 3)):  # mostly where a pillar belongs
        x0 = draw(st.integers(1, size - 1 - w))
        y0 = draw(st.integers(1, size - 1 - h))
    else:
        x0 = draw(st.integers(-3, size + 1))
        y0 = draw(st.integers(-3, size + 1))
    return x0, y0, x0 + w, y0 + h


def rectangle_ring(box, clockwise: bool, shift: int) -> Ring:
    x0, y0, x1, y1 = box
    ring = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    if clockwise:
        ring.reverse()
    return ring[shift:] + ring[:shift]


def closed_boxes_meet(a, b) -> bool:
    return a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]


def bad_pillars(size: int, boxes: list) -> set:
    """The ring numbers (1, 2) of the pillars that are not strictly inside the square or that
    meet another pillar (touching counts): the rings a refusal may name."""
    bad = {k for k, (x0, y0, x1, y1) in enumerate(boxes, start=1)
           if not (0 < x0 and x1 < size and 0 < y0 and y1 < size)}
    for j in range(len(boxes)):
        for k in range(j + 1, len(boxes)):
            if closed_boxes_meet(boxes[j], boxes[k]):
                bad |= {j + 1, k + 1}
    return bad


@st.composite
def pillared_squares(draw) -> Tuple[dict, int, list]:
    """(polygon, size, pillars): the square [0, size]^2 with 0 to 2 rectangular holes, as
    {"vertices", "holes"} or as a GeoJSON Polygon with closed rings."""
    size = draw(st.integers(4, 9))
    boxes = [draw(pillar(size)) for _ in range(draw(st.integers(0, 2)))]
    outer = rectangle_ring((0, 0, size, size), draw(st.booleans()), draw(st.integers(0, 3)))
    holes = [rectangle_ring(b, draw(st.booleans()), draw(st.integers(0, 3))) for b in boxes]
    if draw(st.booleans()):
        polygon = {"vertices": outer, "holes": holes}
    else:
        polygon = {"type": "Polygon", "coordinates": [r + r[:1] for r in [outer, *holes]]}
    return polygon, size, boxes


@st.composite
def holed_polygons(draw) -> dict:
    """A valid polygon with 1 or 2 holes from tests/support/holed_shapes.py."""
    return holed_shapes.holed_polygon(random.Random(draw(st.integers(0, 10**6))),
                                      holes=draw(st.integers(1, 2)))


def ring_lists(polygon: Any) -> List[list]:
    """The input rings of a polygon form used here (a vertex list, {"vertices", "holes"} or a
    GeoJSON Polygon)."""
    if isinstance(polygon, dict) and "coordinates" in polygon:
        return [list(r) for r in polygon["coordinates"]]
    return holed_shapes.rings_of(polygon)


@st.composite
def starts(draw, rings: List[list]) -> Optional[Point]:
    """No start, a vertex, an edge's midpoint, the centre of a ring's bounding box (inside a
    rectangular hole), a point on the half-integer grid over the bounding box and around it,
    or a point far away."""
    kind = draw(st.sampled_from(["none", "vertex", "edge", "centre", "grid", "grid", "far"]))
    if kind == "none":
        return None
    ring = draw(st.sampled_from(rings))
    if kind == "centre":
        return ((min(p[0] for p in ring) + max(p[0] for p in ring)) / 2,
                (min(p[1] for p in ring) + max(p[1] for p in ring)) / 2)
    if kind == "vertex":
        return tuple(draw(st.sampled_from(ring)))
    if kind == "edge":
        k = draw(st.integers(0, len(ring) - 1))
        a, b = ring[k], ring[(k + 1) % len(ring)]
        return ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
    if kind == "far":
        return draw(st.sampled_from([(1e300, 0.0), (-1e6, -1e6), (0.0, 5e-324 - 1e3)]))
    xs = [p[0] for r in rings for p in r]
    ys = [p[1] for r in rings for p in r]
    x = draw(st.integers(int(2 * min(xs)) - 2, int(2 * max(xs)) + 2)) / 2
    y = draw(st.integers(int(2 * min(ys)) - 2, int(2 * max(ys)) + 2)) / 2
    return (x, y)


visibilities = st.sampled_from(orthowatch.VISIBILITY_MODELS)
algorithms = st.sampled_from(orthowatch.ALGORITHMS)
orientations = st.sampled_from(orthowatch.ORIENTATIONS)


# ---------------------------------------------------------------------------------------------
# solve: which polygons it takes, and the routes it returns
# ---------------------------------------------------------------------------------------------
# Each test runs its property (an inner @given function) and then asserts that every kind of
# outcome it is about happened, so that it cannot pass vacuously.


@st.composite
def walk_cases(draw):
    ring = draw(walk_rings())
    return ring, draw(starts([ring]))


def test_solve_takes_exactly_the_rings_the_oracle_takes():
    seen: Counter = Counter()

    @fuzz(400)
    @given(case=walk_cases(), visibility=visibilities, algorithm=algorithms,
           orientation=orientations)
    def check(case, visibility, algorithm, orientation):
        ring, start = case
        rings = oracle_rings(ring)
        if rings is None:  # not a polygon: refused as one, naming a vertex of the input
            _, error = attempt(orthowatch.solve, ring, visibility=visibility,
                               algorithm=algorithm)
            assert isinstance(error, orthowatch.InvalidPolygonError), (ring, error)
            assert error.defect in GEOMETRIC_DEFECTS and error.ring == 0, error
            assert error.vertex is None or 0 <= error.vertex < len(ring), error
            seen["not a polygon"] += 1
            return
        seen[assert_solve_outcome(ring, rings, visibility=visibility, algorithm=algorithm,
                                  start=start, orientation=orientation)] += 1

    check()
    require(seen, "not a polygon", "route", "InvalidStartError")


@fuzz(40)
@given(ring=diagonal_rings())
def test_a_diagonal_edge_is_named_as_one(ring):
    _, error = attempt(orthowatch.solve, ring)
    assert isinstance(error, orthowatch.InvalidPolygonError), ring
    assert error.defect == "not_axis_parallel" and 0 <= error.vertex < len(ring), error


def test_pillars_are_holes_or_errors_naming_their_ring():
    seen: Counter = Counter()

    @fuzz(200)
    @given(case=pillared_squares(), data=st.data(), visibility=visibilities,
           algorithm=algorithms)
    def check(case, data, visibility, algorithm):
        polygon, size, boxes = case
        bad = bad_pillars(size, boxes)
        rings = oracle_rings(polygon)
        assert (rings is None) == bool(bad)  # the test's own geometry agrees with the oracle
        if bad:
            _, error = attempt(orthowatch.solve, polygon, visibility=visibility,
                               algorithm=algorithm)
            assert isinstance(error, orthowatch.InvalidPolygonError), (polygon, error)
            assert error.defect in {"rings_touch", "hole_outside"} and error.ring in bad, error
            assert error.vertex is None or 0 <= error.vertex < 5, error
            seen[error.defect] += 1
            return
        start = data.draw(starts(ring_lists(polygon)), label="start")
        seen[assert_solve_outcome(polygon, rings, visibility=visibility, algorithm=algorithm,
                                  start=start)] += 1
        if start is not None and any(b[0] < start[0] < b[2] and b[1] < start[1] < b[3]
                                     for b in boxes):
            _, error = attempt(orthowatch.solve, polygon, start=start)
            assert isinstance(error, orthowatch.InvalidStartError), error
            assert "hole" in str(error), error  # the refusal says why
            seen["start in a hole"] += 1

    check()
    require(seen, "rings_touch", "hole_outside", "route", "start in a hole")


def test_polygons_with_holes_get_covering_routes():
    seen: Counter = Counter()

    @fuzz(120)
    @given(polygon=holed_polygons(), data=st.data(), visibility=visibilities,
           algorithm=algorithms)
    def check(polygon, data, visibility, algorithm):
        rings = oracle_rings(polygon)
        assert rings is not None
        start = data.draw(starts(ring_lists(polygon)), label="start")
        seen[assert_solve_outcome(polygon, rings, visibility=visibility, algorithm=algorithm,
                                  start=start)] += 1

    check()
    # paper refuses every polygon with holes (it is never monotone nor a path polygon)
    require(seen, "route", "InvalidStartError", "NotPathPolygonError")


@fuzz(6)
@given(seed=st.integers(0, 10**6), holes=st.integers(0, 2), visibility=visibilities)
def test_office_plans_get_covering_routes(seed, holes, visibility):
    # Realistic and the slowest case (up to 0.7 s a solve): few examples.
    plan = (orthowatch.generate(8, kind="office", seed=seed) if holes == 0 else
            orthowatch.generate(40, kind="office", holes=holes, layout="straight", seed=seed))
    route, error = attempt(orthowatch.solve, plan, visibility=visibility, **LIMITS)
    assert error is None, error  # auto always returns a route for a valid polygon
    check_route(plan, route, visibility=visibility)


# ---------------------------------------------------------------------------------------------
# Clearance
# ---------------------------------------------------------------------------------------------


@st.composite
def two_rooms(draw) -> Ring:
    """Two rooms side by side joined by a door in their shared wall, 0.5 to 2 wide: a robot
    wider than the door cannot pass, so the far room stays unseen."""
    width, height = draw(st.integers(2, 4)), draw(st.integers(2, 4))
    door = draw(st.sampled_from([0.5, 1, 1.5, 2]))
    low = draw(st.integers(0, 2 * height - int(2 * door))) / 2  # the door's lower side
    return [(0, 0), (width, 0), (width, low), (width + 1, low), (width + 1, 0),
            (2 * width + 1, 0), (2 * width + 1, height), (width + 1, height),
            (width + 1, low + door), (width, low + door), (width, height), (0, height)]


@st.composite
def clearance_cases(draw):
    """A valid polygon (a square with pillars, two rooms and a door, or a ring without
    holes) and a start."""
    source = draw(st.sampled_from(["pillars", "rooms", "ring"]))
    if source == "pillars":
        polygon, size, boxes = draw(pillared_squares())
        if bad_pillars(size, boxes):  # keep the square, drop its pillars
            polygon = rectangle_ring((0, 0, size, size), False, 0)
    elif source == "rooms":
        polygon = draw(two_rooms())  # (a door flush with a corner: repeated vertices)
    else:
        polygon = draw(valid_rings())
    # half without a start: most starts are where a robot with a size does not fit
    return polygon, draw(st.none() | starts(ring_lists(polygon)))


def test_clearance_routes_keep_their_footprint_and_say_what_is_unseen():
    seen: Counter = Counter()

    @fuzz(300)
    @given(case=clearance_cases(), clearance=st.sampled_from([0, 0.25, 0.5, 0.25, 0.5, 1.5]),
           unseen=st.sampled_from(["report", "raise"]), visibility=visibilities,
           algorithm=algorithms)
    def check(case, clearance, unseen, visibility, algorithm):
        seen[clearance_outcome(*case, clearance, unseen, visibility, algorithm)] += 1

    check()
    require(seen, "covering route", "route with unseen parts", "InvalidArgumentError",
            "start refused", "ClearanceError does_not_fit", "ClearanceError unseeable",
            "ClearanceError part_unseen")


def clearance_outcome(polygon, start, clearance, unseen, visibility, algorithm) -> str:
    rings = oracle_rings(polygon)
    assert rings is not None
    limits = LIMITS if algorithm in ("auto", "optimal") else {}
    route, error = attempt(orthowatch.solve, polygon, visibility=visibility, algorithm=algorithm,
                           start=start, clearance=clearance, unseen=unseen, **limits)
    if clearance == 0:  # a clearance must be positive
        assert isinstance(error, orthowatch.InvalidArgumentError), error
        return label(error)
    where = None if start is None else place(start, rings)
    if where in ("outside", "boundary"):  # a robot with a size never fits on a wall
        assert isinstance(error, (orthowatch.InvalidStartError, orthowatch.ClearanceError)), error
        return "start refused"
    if isinstance(error, orthowatch.ClearanceError):
        assert error.reason in ("does_not_fit", "unseeable", "part_unseen"), error
        assert unseen == "raise" or error.reason == "does_not_fit", error
        assert (error.witness is None) == (error.reason == "does_not_fit"), error
        if error.witness is not None:  # the unseen point it names is a point of P
            assert place(error.witness, rings) != "outside", error.witness
        return f"ClearanceError {error.reason}"
    if error is not None:  # also: a start where the robot does not fit
        allowed = expected_solve_errors(algorithm, where) + (orthowatch.InvalidStartError,)
        assert isinstance(error, allowed), (error, start)
        return label(error)
    coverage = check_route(polygon, route, visibility=visibility, algorithm=algorithm,
                           start=start, clearance=clearance)
    assert unseen == "report" or coverage.covers  # "raise" never returns a partial route
    return "covering route" if coverage.covers else "route with unseen parts"


# ---------------------------------------------------------------------------------------------
# covers, verify and the brute force agree
# ---------------------------------------------------------------------------------------------


@st.composite
def axis_parallel_walks(draw, rings: List[list]) -> List[Point]:
    """A route of 1 to 7 points on the half-integer grid over P's bounding box and around it,
    each step horizontal or vertical: in P, along its boundary, across holes or outside."""
    xs = [p[0] for r in rings for p in r]
    ys = [p[1] for r in rings for p in r]
    xgrid = st.integers(int(2 * min(xs)) - 1, int(2 * max(xs)) + 1).map(lambda v: v / 2)
    ygrid = st.integers(int(2 * min(ys)) - 1, int(2 * max(ys)) + 1).map(lambda v: v / 2)
    route = [(draw(xgrid), draw(ygrid))]
    for _ in range(draw(st.integers(0, 6))):
        x, y = route[-1]
        route.append((draw(xgrid), y) if draw(st.booleans()) else (x, draw(ygrid)))
    return route


@st.composite
def cut_short_routes(draw, polygon: Any, visibility: str) -> List[Point]:
    """A prefix of the solver's own route, maybe ending halfway along its next segment: in P,
    and often no longer covering."""
    points = orthowatch.solve(polygon, visibility=visibility, **LIMITS).points.tolist()
    k = draw(st.integers(1, len(points)))
    route = [tuple(p) for p in points[:k]]
    if k < len(points) and draw(st.booleans()):
        (ax, ay), (bx, by) = points[k - 1], points[k]
        route.append(((ax + bx) / 2, (ay + by) / 2))
    return route


def _strided_route(route):
    wide = np.zeros((len(route), 4))
    wide[:, ::2] = route
    return wide[:, ::2]  # a non-contiguous view


ROUTE_FORMS = {
    "list": list,
    "float64 array": lambda r: np.array(r, dtype=np.float64),
    "float32 array": lambda r: np.array(r, dtype=np.float32),  # halves are exact in float32
    "strided view": _strided_route,
    "route dict": lambda r: {"route": [list(p) for p in r]},
    "GeoJSON": lambda r: ({"type": "Point", "coordinates": list(r[0])} if len(r) == 1 else
                          {"type": "LineString", "coordinates": [list(p) for p in r]}),
    "Feature": lambda r: {"type": "Feature", "geometry": {
        "type": "LineString", "coordinates": [list(p) for p in r + r[-1:]]}},
    "shapely": lambda r: (shapely.geometry.Point(r[0]) if len(r) == 1 else
                          shapely.geometry.LineString(r)),
}


@st.composite
def coverage_cases(draw):
    polygon = draw(st.one_of(valid_rings(), holed_polygons()))
    visibility = draw(visibilities)
    if draw(st.integers(0, 2)):
        route = draw(axis_parallel_walks(ring_lists(polygon)))
    else:
        route = draw(cut_short_routes(polygon, visibility))
    form = ROUTE_FORMS[draw(st.sampled_from(sorted(ROUTE_FORMS)))](route)
    return polygon, route, form, visibility


def test_covers_agrees_with_verify_and_the_brute_force():
    seen: Counter = Counter()

    @fuzz(400)
    @given(case=coverage_cases())
    def check(case):
        seen[coverage_agreement(*case)] += 1

    check()
    require(seen, "leaves P", "covers", "does not cover")


def coverage_agreement(polygon, route, form, visibility) -> str:
    fast, fast_error = attempt(orthowatch.covers, polygon, form, visibility)
    exact, exact_error = attempt(orthowatch.verify, polygon, form, visibility=visibility)
    if not brute_coverage.route_inside(polygon, route):  # both refuse it
        assert isinstance(fast_error, orthowatch.InvalidRouteError), (route, fast_error)
        assert isinstance(exact_error, orthowatch.InvalidRouteError), (route, exact_error)
        return "leaves P"
    assert fast_error is None and exact_error is None, (route, fast_error, exact_error)
    brute = brute_coverage.covers(polygon, route, visibility)
    assert fast is exact.covers is brute, (route, fast, exact.covers, brute)
    # The Coverage is consistent: nothing uncovered iff it covers, and the witness is in P.
    assert (exact.uncovered_area == 0) == exact.covers == (exact.uncovered == [])
    assert (exact.witness is None) == exact.covers
    if exact.witness is not None:
        assert place(exact.witness, oracle_rings(polygon)) != "outside", exact.witness
    return "covers" if brute else "does not cover"


# ---------------------------------------------------------------------------------------------
# Hostile values: coordinates, starts, routes, options
# ---------------------------------------------------------------------------------------------

# Values a double holds exactly: taken, and the polygon is then judged by its geometry.
EXACT_VALUES = [-0.0, 0.0, 1e308, -1e308, 5e-324, -5e-324, 1.7976931348623157e308, 2**53,
                2**60, -(2**62), Fraction(1, 2), Decimal("0.5"), np.float32(0.5), np.int8(3),
                np.uint64(7), np.float64(2.5)]
NON_FINITE = [math.nan, math.inf, -math.inf, np.float64("nan"), np.float32("-inf")]
# Values a double cannot hold, or no numbers at all: refused before any geometry.
UNREADABLE = [2**53 + 1, -(2**53 + 1), np.int64(2**53 + 1), np.uint64(2**64 - 1), 10**400,
              -(10**400), 2**1024, Fraction(1, 3),
              Decimal("0.1"), True, False, None, "1", "inf", b"1", [1], {}, 1j]
# The string "nan" is read by float() as NaN, and then refused as a non-finite coordinate
# (InvalidPolygonError) where every other string is an InvalidArgumentError: typed either way.
TEXT_NAN = "nan"


def value_kind(value: Any) -> str:
    if any(value is v for v in UNREADABLE):
        return "unreadable"
    if value is TEXT_NAN or any(value is v for v in NON_FINITE):
        return "non_finite"
    return "exact"


hostile_values = st.sampled_from(EXACT_VALUES + NON_FINITE + UNREADABLE + [TEXT_NAN])


def same_number(value: float) -> st.SearchStrategy:
    """The value in another type (all equal to it, all exact), so the polygon stays valid."""
    forms = [Fraction(value), Decimal(value), np.float32(value), np.float64(value)]
    if float(value).is_integer():
        forms += [int(value), np.int16(value)]
        if 0 <= value <= 255:
            forms.append(np.uint8(value))
    if value == 0:
        forms.append(-0.0)
    return st.sampled_from(forms)


@st.composite
def hostile_polygons(draw):
    """(polygon, ring number k, ring k): a valid polygon (with holes or not) with 1 to 3
    coordinates of ring k replaced by hostile values, or by the same number in another type."""
    if draw(st.booleans()):
        rings = [list(draw(valid_rings()))]
    else:
        rings = holed_shapes.rings_of(draw(holed_polygons()))
    k = draw(st.integers(0, len(rings) - 1))
    ring = [list(p) for p in rings[k]]
    for _ in range(draw(st.integers(1, 3))):
        i, axis = draw(st.integers(0, len(ring) - 1)), draw(st.integers(0, 1))
        ring[i][axis] = draw(hostile_values | same_number(rings[k][i][axis]))
    rings[k] = ring
    polygon = rings[0] if len(rings) == 1 else {"vertices": rings[0], "holes": rings[1:]}
    return polygon, k, ring


def as_list(polygon: Any) -> list:
    return [polygon] if isinstance(polygon, list) else [polygon["vertices"], *polygon["holes"]]


def as_exact_floats(polygon: Any) -> Any:
    """The polygon with every (exactly representable) value as a float, which the oracle
    reads (it takes no Decimal)."""
    def ring(r):
        return [(float(x), float(y)) for x, y in r]
    if isinstance(polygon, dict):
        return {"vertices": ring(polygon["vertices"]),
                "holes": [ring(h) for h in polygon["holes"]]}
    return ring(polygon)


def test_hostile_coordinates_are_named_errors_or_exact_polygons():
    seen: Counter = Counter()

    @fuzz(400)
    @given(case=hostile_polygons(), visibility=visibilities)
    def check(case, visibility):
        seen[hostile_polygon_outcome(*case, visibility)] += 1

    check()
    require(seen, "unreadable", "non_finite", "not a polygon", "route")


def hostile_polygon_outcome(polygon, k, ring, visibility) -> str:
    kinds = [value_kind(v) for p in ring for v in p]
    route, error = attempt(orthowatch.solve, polygon, visibility=visibility, **LIMITS)
    if "unreadable" in kinds:  # refused, never rounded or guessed
        assert isinstance(error, orthowatch.InvalidArgumentError), (ring, error)
        for call in (orthowatch.as_rings, orthowatch.bends_lower_bound):
            assert isinstance(attempt(call, polygon)[1], orthowatch.InvalidArgumentError)
        return "unreadable"
    if "non_finite" in kinds:  # refused before any other defect, naming the first such vertex
        first = next(i for i, p in enumerate(ring) if "non_finite" in map(value_kind, p))
        assert isinstance(error, orthowatch.InvalidPolygonError), (ring, error)
        assert (error.defect, error.ring, error.vertex) == ("non_finite", k, first), error
        _, verify_error = attempt(orthowatch.verify, polygon, [(0, 0)])
        assert isinstance(verify_error, orthowatch.InvalidPolygonError), verify_error
        return "non_finite"
    rings = oracle_rings(as_exact_floats(polygon))  # exact values: the geometry decides
    if rings is None:
        assert isinstance(error, orthowatch.InvalidPolygonError), (polygon, error)
        # (the ring named may be another one that the changed ring now meets)
        assert error.defect in GEOMETRIC_DEFECTS and 0 <= error.ring <= len(as_list(polygon))
        return "not a polygon"
    assert error is None, (polygon, error)
    check_route(polygon, route, visibility=visibility)
    return "route"


@st.composite
def hostile_points(draw) -> Any:
    """A start or route point with hostile values, or of a hostile shape."""
    shape = draw(st.sampled_from(["pair", "pair", "pair", "scalar", "triple", "nested",
                                  "string", "vertex"]))
    if shape == "pair":
        return (draw(hostile_values), draw(hostile_values))
    if shape == "scalar":
        return draw(hostile_values)
    if shape == "triple":
        return (1, 1, 1)
    if shape == "nested":
        return [[1, [1]]]
    if shape == "vertex":  # a readable point on the boundary, in another container
        return draw(st.sampled_from([np.array([0.0, 0.0]), [Fraction(0), Decimal(0)],
                                     (np.int8(0), -0.0)]))
    return "1 1"


def test_hostile_starts_and_route_points_are_typed_errors():
    seen: Counter = Counter()

    @fuzz(300)
    @given(point=hostile_points(), algorithm=algorithms)
    def check(point, algorithm):
        seen[hostile_point_outcome(point, algorithm)] += 1

    check()
    require(seen, "route", "InvalidArgumentError", "InvalidStartError")


# A ring with (0, 0) on its boundary, so that the readable hostile points can be in P.
SQUARE = [(0, 0), (4, 0), (4, 4), (0, 4)]


def hostile_point_outcome(point, algorithm) -> str:
    limits = LIMITS if algorithm in ("auto", "optimal") else {}
    route, error = attempt(orthowatch.solve, SQUARE, start=point, algorithm=algorithm, **limits)
    if error is None and point is None:  # start=None is no start
        check_route(SQUARE, route, visibility="rect", algorithm=algorithm)
    elif error is None:  # a readable point: then it is in P, and the route begins there
        start = tuple(float(v) for v in np.asarray(point, dtype=np.float64).reshape(-1))
        assert place(start, oracle_rings(SQUARE)) != "outside", start
        check_route(SQUARE, route, visibility="rect", algorithm=algorithm, start=start)
    bound, _ = attempt(orthowatch.bends_lower_bound, SQUARE, point)  # a typed error or a number
    assert bound is None or (isinstance(bound, int) and bound >= 0)
    fast, fast_error = attempt(orthowatch.covers, SQUARE, [point])
    exact, exact_error = attempt(orthowatch.verify, SQUARE, [point])
    if fast_error is not None or exact_error is not None:  # the same refusal from both
        assert type(fast_error) is type(exact_error), (point, fast_error, exact_error)
    else:
        assert fast is exact.covers
    return label(error)


# Each option: values it takes, values it refuses (InvalidArgumentError).
GOOD_OPTIONS = {
    "visibility": ["rect", "axis"], "algorithm": list(orthowatch.ALGORITHMS),
    "orientation": ["auto", "x", "y"], "unseen": ["raise", "report"],
    "max_steps": [None, 1, 2000, np.int64(50), 2**63 - 1],
    "time_limit": [None, 0.5, 1, 5e-324, np.float32(0.25)],
    "clearance": [None, 0.25, 0.5, np.float64(0.25)],
}
BAD_OPTIONS = {
    "visibility": ["RECT", "", None, 1, ["rect"]], "algorithm": ["fast", None, "Auto"],
    "orientation": ["z", None, 0], "unseen": ["ignore", None, True],
    "max_steps": [0, -1, 2**63, 1.5, True, "10", np.float64(10)],
    "time_limit": [0, -1.0, math.nan, -math.inf, True, "1", -(10**400)],
    "clearance": [0, -0.5, math.nan, math.inf, True, "1", 10**400, 1j],
}


# Values either taken or refused (InvalidArgumentError), a choice the API may make either way:
# an infinite time limit is no limit, or is refused in favour of None.
EITHER_OPTIONS = {"time_limit": [math.inf, 10**400]}


def option_verdict(name: str, value: Any, algorithm: str) -> str:
    """"good", "bad" or "either" (see EITHER_OPTIONS)."""
    if any(value is v for v in EITHER_OPTIONS.get(name, [])):
        verdict = "either"
    elif any(value is v for v in GOOD_OPTIONS[name]):
        verdict = "good"
    else:
        return "bad"
    # the step and time limits bound the exact programmes: optimal and auto only
    limits_other = name in ("max_steps", "time_limit") and algorithm not in ("optimal", "auto")
    return "bad" if value is not None and limits_other else verdict


@st.composite
def option_sets(draw) -> dict:
    """Every option drawn, each from its good values and (one time in six) its bad ones."""
    options = {}
    for name in GOOD_OPTIONS:
        pool = GOOD_OPTIONS[name] + EITHER_OPTIONS.get(name, []) + (
            BAD_OPTIONS[name] if draw(st.integers(0, 5)) == 0 else [])
        options[name] = draw(st.sampled_from(pool))
    return options


def test_bad_options_are_invalid_arguments_and_good_ones_give_routes():
    seen: Counter = Counter()

    @fuzz(400)
    @given(ring=valid_rings(), options=option_sets())
    def check(ring, options):
        seen[options_outcome(ring, options)] += 1

    check()
    require(seen, "bad option", "route", "StepLimitError")


def options_outcome(ring, options) -> str:
    verdicts = {option_verdict(n, v, options["algorithm"]) for n, v in options.items()}
    route, error = attempt(orthowatch.solve, ring, **options)
    if "bad" in verdicts:
        assert isinstance(error, orthowatch.InvalidArgumentError), (options, error)
        return "bad option"
    if "either" in verdicts and isinstance(error, orthowatch.InvalidArgumentError):
        return "refused either way"
    if error is not None:
        allowed = expected_solve_errors(options["algorithm"], None)
        if options["clearance"] is not None:
            allowed += (orthowatch.ClearanceError,)
        assert isinstance(error, allowed), (options, error)
        return label(error)
    clearance = None if options["clearance"] is None else float(options["clearance"])
    check_route(ring, route, visibility=options["visibility"], algorithm=options["algorithm"],
                clearance=clearance)
    return "route"


# ---------------------------------------------------------------------------------------------
# Containers
# ---------------------------------------------------------------------------------------------


def _strided(ring):
    wide = np.zeros((len(ring), 3))
    wide[:, [0, 2]] = ring
    return wide[:, ::2]  # a non-contiguous (n, 2) view


class _Geo:
    """Anything with __geo_interface__ (a geometry of another library)."""

    def __init__(self, mapping):
        self.__geo_interface__ = mapping


def _closed(ring):
    return [list(p) for p in ring] + [list(ring[0])]


def _nested_features(ring, depth: int) -> dict:
    geometry: dict = {"type": "Polygon", "coordinates": [_closed(ring)]}
    for _ in range(depth):
        geometry = {"type": "Feature", "geometry": geometry}
    return geometry


# Forms of the same polygon that must give the same route: name -> (build, integers only).
SAME_POLYGON = {
    "list of tuples": (lambda r: [tuple(p) for p in r], False),
    "tuple of lists": (lambda r: tuple(list(p) for p in r), False),
    "float64": (lambda r: np.array(r, dtype=np.float64), False),
    "float32": (lambda r: np.array(r, dtype=np.float32), False),
    "float16": (lambda r: np.array(r, dtype=np.float16), False),
    "longdouble": (lambda r: np.array(r, dtype=np.longdouble), False),
    "object": (lambda r: np.array(r, dtype=object), False),
    "int8": (lambda r: np.array(r, dtype=np.int8), True),
    "int64": (lambda r: np.array(r, dtype=np.int64), True),
    "uint16": (lambda r: np.array(r, dtype=np.uint16), True),
    "fortran": (lambda r: np.asfortranarray(np.array(r, dtype=np.float64)), False),
    "strided view": (_strided, False),
    "every other row": (lambda r: np.repeat(np.array(r, dtype=np.float64), 2, axis=0)[::2],
                        False),
    "vertices dict": (lambda r: {"vertices": r}, False),
    "vertices and no holes": (lambda r: {"vertices": np.array(r), "holes": []}, False),
    "GeoJSON Polygon": (lambda r: {"type": "Polygon", "coordinates": [_closed(r)]}, False),
    "GeoJSON Feature": (lambda r: {"type": "Feature", "properties": {"name": "x"},
                                   "geometry": {"type": "Polygon",
                                                "coordinates": [_closed(r)]}}, False),
    "FeatureCollection of one": (lambda r: {"type": "FeatureCollection", "features": [
        {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [_closed(r)]}}]},
        False),
    "MultiPolygon of one": (lambda r: {"type": "MultiPolygon", "coordinates": [[_closed(r)]]},
                            False),
    "Features nested 8 deep": (lambda r: _nested_features(r, 8), False),
    "__geo_interface__": (lambda r: _Geo({"type": "Polygon", "coordinates": [_closed(r)]}),
                          False),
    "shapely": (lambda r: shapely.geometry.Polygon(r), False),
}

# Malformed forms: name -> (build, the typed error). "no rows" is read by as_rings (it reads;
# the solvers judge the geometry); every other one is refused by as_rings too.
MALFORMED = {
    "bool array": (lambda r: np.array(r, dtype=np.float64) > 1, orthowatch.InvalidArgumentError),
    "complex array": (lambda r: np.array(r, dtype=complex), orthowatch.InvalidArgumentError),
    "string array": (lambda r: np.array(r).astype(str), orthowatch.InvalidArgumentError),
    "flat": (lambda r: np.array(r, dtype=np.float64).reshape(-1),
             orthowatch.InvalidArgumentError),
    "3-D": (lambda r: np.array(r, dtype=np.float64).reshape(-1, 1, 2),
            orthowatch.InvalidArgumentError),
    "one level too deep": (lambda r: [[list(p) for p in r]], orthowatch.InvalidArgumentError),
    "transposed": (lambda r: np.array(r, dtype=np.float64).T, orthowatch.InvalidArgumentError),
    "ragged": (lambda r: [list(p) for p in r[:-1]] + [list(r[-1]) + [0]],
               orthowatch.InvalidArgumentError),
    "a point": (lambda r: list(r[0]), orthowatch.InvalidArgumentError),
    "empty list": (lambda r: [], orthowatch.InvalidArgumentError),
    "no rows": (lambda r: np.zeros((0, 2)), orthowatch.InvalidPolygonError),
    "unknown key": (lambda r: {"vertices": r, "name": "hall"}, orthowatch.InvalidArgumentError),
    "holes but no vertices": (lambda r: {"holes": [r]}, orthowatch.InvalidArgumentError),
    "holes not a list": (lambda r: {"vertices": r, "holes": np.array([r])},
                         orthowatch.InvalidArgumentError),
    "GeoJSON of no type": (lambda r: {"type": "Polygn", "coordinates": [r]},
                           orthowatch.InvalidArgumentError),
    "GeoJSON without rings": (lambda r: {"type": "Polygon", "coordinates": []},
                              orthowatch.InvalidArgumentError),
    "Features nested 40 deep": (lambda r: _nested_features(r, 40),
                                orthowatch.InvalidArgumentError),
    "MultiPolygon of two": (lambda r: {"type": "MultiPolygon", "coordinates": [[_closed(r)]] * 2},
                            orthowatch.InvalidPolygonError),
    "geo_interface of a list": (lambda r: _Geo([r]), orthowatch.InvalidArgumentError),
    "None": (lambda r: None, orthowatch.InvalidArgumentError),
    "WKT text": (lambda r: "POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))",
                 orthowatch.InvalidArgumentError),
    "generator": (lambda r: (p for p in r), orthowatch.InvalidArgumentError),
}


def integral(ring) -> bool:
    return all(float(v).is_integer() and 0 <= v <= 127 for p in ring for v in p)


def test_every_container_of_a_polygon_reads_the_same_and_malformed_ones_are_refused():
    seen: Counter = Counter()

    @fuzz(200)
    @given(ring=valid_rings(), form=st.sampled_from(sorted(SAME_POLYGON)),
           bad=st.sampled_from(sorted(MALFORMED)), visibility=visibilities)
    def check(ring, form, bad, visibility):
        reference = orthowatch.solve(ring, visibility=visibility, **LIMITS)
        build, integers_only = SAME_POLYGON[form]
        if not integers_only or integral(ring):  # an int dtype cannot hold 0.5, uint no -1
            polygon = build(ring)
            route = orthowatch.solve(polygon, visibility=visibility, **LIMITS)
            check_route(polygon, route, visibility=visibility)
            assert route.points.tolist() == reference.points.tolist(), form
            assert orthowatch.bends_lower_bound(polygon) == orthowatch.bends_lower_bound(ring)
            seen["same route"] += 1
        build, expected = MALFORMED[bad]
        calls = [orthowatch.solve, orthowatch.bends_lower_bound,
                 lambda p: orthowatch.verify(p, [ring[0]]),
                 lambda p: orthowatch.covers(p, [ring[0]])]
        if bad != "no rows":
            calls.append(orthowatch.as_rings)
        for call in calls:
            _, error = attempt(call, build(ring))
            assert isinstance(error, expected), (bad, call, error)
        seen["refused"] += 1

    check()
    require(seen, "same route", "refused")


# ---------------------------------------------------------------------------------------------
# The erosion, occupancy grids, and the writers
# ---------------------------------------------------------------------------------------------


def test_the_erosion_is_polygons_the_robot_fits_on():
    seen: Counter = Counter()

    @fuzz(150)
    @given(polygon=st.one_of(valid_rings(), holed_polygons()),
           clearance=st.sampled_from([0, 0.25, 0.5, 1, 5e-324, 1e308, -0.25, math.nan, "1",
                                      np.float64(0.5), None, 10**400, True, math.inf]))
    def check(polygon, clearance):
        seen[erosion_outcome(polygon, clearance)] += 1

    check()
    require(seen, "refused", "pieces", "fits nowhere")


def erosion_outcome(polygon, clearance) -> str:
    pieces, error = attempt(orthowatch.eroded, polygon, clearance)
    if not finite_non_negative(clearance):
        assert isinstance(error, orthowatch.InvalidArgumentError), (clearance, error)
        return "refused"
    assert error is None, error
    rings = oracle_rings(polygon)
    for piece in pieces:
        as_mapping = {"vertices": piece["vertices"].tolist(),
                      "holes": [h.tolist() for h in piece["holes"]]}
        assert oracle_rings(as_mapping) is not None, piece  # each piece is a polygon
        for ring in [piece["vertices"], *piece["holes"]]:
            for vertex in ring.tolist():
                assert place(vertex, rings) != "outside", vertex
                if clearance > 0:  # the robot's square fits at every vertex (CGAL's check)
                    fit = orthowatch.verify(polygon, [vertex], clearance=clearance)
                    assert fit.keeps_clearance, (vertex, clearance)
    return "pieces" if pieces else "fits nowhere"


def finite_non_negative(value: Any) -> bool:
    """A number (not a boolean) that is a finite double >= 0."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    try:
        as_float = float(value)
    except OverflowError:  # an int beyond the doubles
        return False
    return as_float >= 0 and math.isfinite(as_float)


def polygon_area(rings: list) -> Fraction:
    def ring_area(r):
        return abs(sum(Fraction(a[0]) * Fraction(b[1]) - Fraction(b[0]) * Fraction(a[1])
                       for a, b in zip(r, r[1:] + r[:1]))) / 2
    outer, *holes = rings
    return ring_area(outer) - sum(ring_area(h) for h in holes)


@st.composite
def occupancy_grids(draw) -> np.ndarray:
    """A grid of up to 6 x 6 cells: free (0, 25), occupied (100, 26), unknown (-1)."""
    rows, columns = draw(st.integers(1, 6)), draw(st.integers(1, 6))
    values = draw(st.lists(st.sampled_from([0, 0, 0, 100, -1, 25, 26]), min_size=rows * columns,
                           max_size=rows * columns))
    dtype = draw(st.sampled_from([np.int8, np.int16, np.float32, np.float64]))
    grid = np.array(values, dtype=dtype).reshape(rows, columns)
    return grid if draw(st.booleans()) else np.asfortranarray(grid)


def test_a_grid_polygon_is_exactly_its_free_cells():
    seen: Counter = Counter()

    @fuzz(150)
    @given(grid=occupancy_grids(),
           resolution=st.sampled_from([1, 0.5, 0.05, 5e-324, 1e308, 0, -1, math.nan, True]),
           origin=st.sampled_from([(0, 0), (-1.5, 2.0), (1e20, 0), (math.inf, 0), "ab", (1,),
                                   {"a": 1, "b": 2}, {0: 1, 1: 2}, (10**400, 0)]))
    def check(grid, resolution, origin):
        seen[grid_outcome(grid, resolution, origin)] += 1

    check()
    require(seen, "refused", "polygon")


def grid_outcome(grid, resolution, origin) -> str:
    plan, error = attempt(orthowatch.from_occupancy_grid, grid, resolution, origin)
    if error is not None:
        assert isinstance(error, orthowatch.InvalidArgumentError), error
        return "refused"
    rings = oracle_rings(plan.as_dict())
    assert rings is not None  # a valid polygon with holes
    if resolution in (1, 0.5):  # cell boundaries origin + k * resolution exact: the area is
        assert polygon_area(rings) == plan.cells * Fraction(plan.resolution) ** 2
    x0, y0 = map(Fraction, plan.origin)
    res = Fraction(plan.resolution)
    inside = 0
    for i in range(grid.shape[0]):
        for j in range(grid.shape[1]):
            centre = (x0 + (j + Fraction(1, 2)) * res, y0 + (i + Fraction(1, 2)) * res)
            if place(centre, rings) == "interior":
                inside += 1
                assert 0 <= grid[i, j] <= 25, (i, j, grid[i, j])  # only free cells are in P
    assert inside == plan.cells
    route = orthowatch.solve(plan, **LIMITS)
    check_route(plan, route, visibility="rect")
    return "polygon"


def vertex_set(polygon) -> set:
    return {tuple(p) for ring in orthowatch.as_rings(polygon) for p in ring.tolist()}


def test_the_writers_read_back_or_refuse():
    seen: Counter = Counter()

    @fuzz(200)
    @given(polygon=st.one_of(valid_rings(), holed_polygons()), data=st.data())
    def check(polygon, data):
        route = data.draw(axis_parallel_walks(ring_lists(polygon)) | st.sampled_from(
            [[(0.0, 0.0), (1.0, 1.0)], [(math.nan, 0.0)], [], [(1e308, 0), (-1e308, 0)]]),
            label="route")
        seen[writers_outcome(polygon, route)] += 1

    check()
    require(seen, "read back", "refused")


def writers_outcome(polygon, route) -> str:
    wkt, error = attempt(orthowatch.route_to_wkt, route)
    if error is not None:  # no points, a non-finite one or a diagonal segment
        assert isinstance(error, (orthowatch.InvalidRouteError, orthowatch.InvalidArgumentError))
        for writer in (orthowatch.to_csv, orthowatch.to_pose_list, orthowatch.to_ros_path):
            assert type(attempt(writer, route)[1]) is type(error), writer
        return "refused"
    expected = np.array(route, dtype=np.float64).tolist()
    assert orthowatch.as_route_array(orthowatch.route_from_wkt(wkt)).tolist() == expected
    rows = orthowatch.to_csv(route).splitlines()
    assert rows[0] == "x,y,heading" and len(rows) == len(route) + 1
    assert [[float(v) for v in row.split(",")[:2]] for row in rows[1:]] == expected
    assert len(orthowatch.to_ros_path(route)["poses"]) == len(route)
    # The polygon goes out and comes back as the same doubles, in GeoJSON and in WKT (closed
    # rings, maybe turned around: the same vertices).
    vertices = vertex_set(polygon)
    geojson = json.loads(json.dumps(orthowatch.to_geojson(polygon, route)))
    assert vertex_set(geojson["features"][0]["geometry"]) == vertices
    assert vertex_set(orthowatch.polygon_from_wkt(orthowatch.polygon_to_wkt(polygon))) == vertices
    return "read back"


# ---------------------------------------------------------------------------------------------
# FOUND: defects these properties found, each fixed and kept as a plain regression test
# ---------------------------------------------------------------------------------------------

U_SHAPE = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]


def test_found_a_time_limit_beyond_the_doubles_is_no_limit_or_an_invalid_argument():
    # FOUND: solve(U, time_limit=10**400) raised OverflowError ("int too large to convert to
    # float") from float(time_limit) in _api._checked_time_limit; so did time_limit=-10**400
    # (found by the full sweep of the options property). Fixed: beyond the doubles is as long
    # as infinity, which is no limit; below them, not positive.
    assert orthowatch.solve(U_SHAPE, time_limit=10**400).proven_optimal
    with pytest.raises(orthowatch.InvalidArgumentError):
        orthowatch.solve(U_SHAPE, time_limit=-(10**400))


def test_found_an_erosion_clearance_beyond_the_doubles_is_an_invalid_argument():
    # FOUND: eroded(U, 10**400) raised OverflowError from float(clearance) in _api.eroded
    # (solve and verify refused the same clearance with InvalidArgumentError).
    with pytest.raises(orthowatch.InvalidArgumentError):
        orthowatch.eroded(U_SHAPE, 10**400)


def test_found_a_numpy_integer_beyond_2_53_in_a_list_is_refused_not_rounded():
    # FOUND: a numpy integer inside a list (read as an object array) was rounded silently:
    # as_rings([(np.int64(2**53 + 1), 0), ...]) returned 9007199254740992.0, and
    # solve(U, start=(np.int64(2**53 + 1), 0)) reported "start point (9007199254740992, 0)".
    # _rings._exact_from_objects tested float(value) != value, which numpy evaluates in
    # float64, so the rounded value compared equal. A Python int, or an int64 array, was
    # refused.
    big = np.int64(2**53 + 1)
    with pytest.raises(orthowatch.InvalidArgumentError):
        orthowatch.as_rings([(big, 0), (0, 0), (0, 1), (big, 1)])
    with pytest.raises(orthowatch.InvalidArgumentError):
        orthowatch.as_route_array([(big, 0)])


def test_found_a_mapping_as_a_grid_origin_or_start_is_a_typed_error():
    # FOUND: from_occupancy_grid(grid, 1.0, origin={"a": 1, "b": 2}) raised KeyError: 0
    # (_grid._pair took any sized object of length 2 and indexed it with 0 and 1); so did
    # start={"a": 1, "b": 2}.
    grid = np.zeros((3, 3))
    with pytest.raises(orthowatch.InvalidArgumentError):
        orthowatch.from_occupancy_grid(grid, 1.0, origin={"a": 1, "b": 2})
    with pytest.raises(orthowatch.OrthowatchError):
        orthowatch.from_occupancy_grid(grid, 1.0, start={"a": 1, "b": 2})


def small_map(folder) -> str:
    (folder / "map.pgm").write_bytes(b"P5 3 3 255\n" + bytes([254] * 9))
    (folder / "map.yaml").write_text("image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n"
                                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return str(folder / "map.yaml")


def test_found_read_map_options_beyond_the_doubles_are_invalid_arguments(tmp_path):
    # FOUND: read_map(path, start=(10**400, 0)) and read_map(path, simplify=10**400) raise
    # OverflowError ("int too large to convert to float"): _map_files._checked_start catches
    # TypeError and ValueError only, and _checked_length calls float(simplify) unguarded.
    path = small_map(tmp_path)
    with pytest.raises(orthowatch.InvalidArgumentError):
        orthowatch.read_map(path, start=(10**400, 0))
    with pytest.raises(orthowatch.InvalidArgumentError):
        orthowatch.read_map(path, simplify=10**400)


def test_found_arguments_of_the_wrong_type_are_typed_errors():
    # FOUND: read_map(5) and read_map(None) raise TypeError (from pathlib.Path), and
    # to_csv(route, map_frame=...) with something that is not a GridPolygon raises ValueError
    # (an "angle" that is no number) or AttributeError (no to_map_frame).
    for path in (5, None):
        with pytest.raises(orthowatch.InvalidArgumentError):
            orthowatch.read_map(path)
    for frame in (type("Frame", (), {"angle": "x"})(), type("Frame", (), {"angle": 90.0})()):
        with pytest.raises(orthowatch.InvalidArgumentError):
            orthowatch.to_csv([(0, 0), (1, 0)], map_frame=frame)
