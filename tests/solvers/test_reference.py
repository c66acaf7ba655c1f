"""Tests of orthowatch.reference, the pure-Python reference of docs/theory/paper-method.md.

The hand cases below were worked out on paper from docs/theory/paper-method.md; the comment at
each case gives the slabs, groups, heights and cuts that lead to the expected route.
"""

from __future__ import annotations

import functools
import time
from fractions import Fraction

import numpy as np
import pytest

from orthowatch import reference
from orthowatch._generate import generate

# These tests pin the x-frame contract (docs/theory/paper-method.md sections 1-6); the choice of
# frame (section 8) is tested in test_orientation.py.
solve = functools.partial(reference.solve, orientation="x")

# ---------------------------------------------------------------------------------------------
# Polygons
# ---------------------------------------------------------------------------------------------

RECTANGLE = [(0, 0), (3, 0), (3, 1), (0, 1)]
U = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
PLUS = [(1, 0), (2, 0), (2, 1), (3, 1), (3, 2), (2, 2), (2, 3), (1, 3), (1, 2), (0, 2), (0, 1),
        (1, 1)]
# Upper chain climbs in three steps: slabs [0,1], [0,2], [0,3].
STAIRCASE = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 2), (1, 2), (1, 1), (0, 1)]
# Both chains climb: slabs [0,2], [1,3], [2,4]; one group with corridor [2,2] (zero height).
THICK_STAIRCASE = [(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (3, 2), (3, 4), (2, 4), (2, 3),
                   (1, 3), (1, 2), (0, 2)]
# Slabs [0,2], [1,3], [2,4], [3,5]: groups {0,1,2} with corridor [2,2] and {3} with [3,5].
THICK_STAIRCASE_4 = [(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (3, 2), (3, 3), (4, 3), (4, 5),
                     (3, 5), (3, 4), (2, 4), (2, 3), (1, 3), (1, 2), (0, 2)]
# Slabs [0,2], [1,4], [3,5], [1,4], [0,2]: groups [1,2] | [3,4] | [0,2]; the middle is a peak.
PEAK = [(0, 0), (1, 0), (1, 1), (2, 1), (2, 3), (3, 3), (3, 1), (4, 1), (4, 0), (5, 0), (5, 2),
        (4, 2), (4, 4), (3, 4), (3, 5), (2, 5), (2, 4), (1, 4), (1, 2), (0, 2)]
VALLEY = [(x, -y) for x, y in PEAK]
# Slabs [0,2], [1,3], [2,4], [3,5], [4,6], [4,7], [6,8]: groups [2,2] | [4,5] | [6,8], rising.
RISING = [(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (3, 2), (3, 3), (4, 3), (4, 4), (6, 4), (6, 6),
          (7, 6), (7, 8), (6, 8), (6, 7), (5, 7), (5, 6), (4, 6), (4, 5), (3, 5), (3, 4), (2, 4),
          (2, 3), (1, 3), (1, 2), (0, 2)]
# Slabs [2,3], [1,4], [0,5], [1,4]: one group [2,3]; left cut i = 2 (a = 3), right cut j = 2.
FUNNEL = [(0, 2), (1, 2), (1, 1), (2, 1), (2, 0), (3, 0), (3, 1), (4, 1), (4, 4), (3, 4), (3, 5),
          (2, 5), (2, 4), (1, 4), (1, 3), (0, 3)]
# Slabs [1,2], [0,3], [1,3]: one group [1,2]; i = 1, j = 2, so a = b = 2.
A_EQUALS_B = [(0, 1), (1, 1), (1, 0), (2, 0), (2, 1), (3, 1), (3, 3), (1, 3), (1, 2), (0, 2)]

# (polygon, visibility, expected points, expected length); bends = len(points) - 2.
HAND_CASES = {
    # One slab, k = 1, y = M_1 = 1. rect: i = 0 so a = 3, j = 0 so b = 0; a > b -> (b, y_1).
    "rectangle-rect": (RECTANGLE, "rect", [(0, 1)], 0),
    "rectangle-axis": (RECTANGLE, "axis", [(0, 1), (3, 1)], 3),
    # Slabs [0,3], [0,1], [0,3]: one group [0,1], y = 1. i = 0 (hi_0 >= hi_1): a = 1;
    # j = 2 (hi_2 >= hi_1): b = 2.
    "U-rect": (U, "rect", [(1, 1), (2, 1)], 1),
    "U-axis": (U, "axis", [(0, 1), (3, 1)], 3),
    # Slabs [0,1], [0,3], [2,3]: groups slabs 0-1 [0,1] and slab 2 [2,3]. y_1 = M_1 = 1
    # (M_1 < M_2), y_2 = m_2 = 2. a = x_1 = 1 (lo_0 <= lo_1), b = x_2 = 2, b' = max(2, 2).
    "Z-rect": (Z, "rect", [(1, 1), (2, 1), (2, 2)], 2),
    "Z-axis": (Z, "axis", [(0, 1), (2, 1), (2, 2), (3, 2)], 4),
    # Slabs [1,2], [0,3], [1,2]: one group [1,2], y = 2; i = 1 (a = 2), j = 1 (b = 1): a > b.
    "plus-rect": (PLUS, "rect", [(1, 2)], 0),
    "plus-axis": (PLUS, "axis", [(0, 2), (3, 2)], 3),
    # One group [0,1], y = 1; i = 0 (lo_0 <= lo_1): a = 1; j = 2 (hi_2 >= hi_1): b = 2.
    "staircase-rect": (STAIRCASE, "rect", [(1, 1), (2, 1)], 1),
    "staircase-axis": (STAIRCASE, "axis", [(0, 1), (3, 1)], 3),
    "thick-staircase-rect": (THICK_STAIRCASE, "rect", [(1, 2), (2, 2)], 1),
    "thick-staircase-axis": (THICK_STAIRCASE, "axis", [(0, 2), (3, 2)], 3),
    # y_1 = 2 (M_1 = 2 < M_2 = 5), y_2 = m_2 = 3. a = 1, b = x_3 = 3, b' = max(3, 3) = 3.
    "thick-staircase-4-rect": (THICK_STAIRCASE_4, "rect", [(1, 2), (3, 2), (3, 3)], 3),
    "thick-staircase-4-axis": (THICK_STAIRCASE_4, "axis", [(0, 2), (3, 2), (3, 3), (4, 3)], 5),
    # M = 2, 4, 2: y_1 = M_1 = 2, peak y_2 = m_2 = 3, y_3 = M_3 = 2. a = 1, b = x_4 = 4.
    "peak-rect": (PEAK, "rect", [(1, 2), (2, 2), (2, 3), (4, 3), (4, 2)], 5),
    "peak-axis": (PEAK, "axis", [(0, 2), (2, 2), (2, 3), (4, 3), (4, 2), (5, 2)], 7),
    # Mirrored: M = -1, -3, 0: y_1 = m_1 = -2, valley y_2 = M_2 = -3, y_3 = m_3 = -2.
    "valley-rect": (VALLEY, "rect", [(1, -2), (2, -2), (2, -3), (4, -3), (4, -2)], 5),
    "valley-axis": (VALLEY, "axis", [(0, -2), (2, -2), (2, -3), (4, -3), (4, -2), (5, -2)], 7),
    # M = 2, 5, 8: y_1 = 2, middle (not a peak) y_2 = M_2 = 5, y_3 = m_3 = 6. a = 1, b = 6.
    "rising-rect": (RISING, "rect", [(1, 2), (3, 2), (3, 5), (6, 5), (6, 6)], 9),
    "rising-axis": (RISING, "axis", [(0, 2), (3, 2), (3, 5), (6, 5), (6, 6), (7, 6)], 11),
    "funnel-rect": (FUNNEL, "rect", [(2, 3)], 0),
    "funnel-axis": (FUNNEL, "axis", [(0, 3), (4, 3)], 4),
    "a-equals-b-rect": (A_EQUALS_B, "rect", [(2, 2)], 0),
}


def as_float_points(points):
    return [(float(x), float(y)) for x, y in points]


@pytest.mark.parametrize("name", sorted(HAND_CASES))
def test_hand_cases(name):
    polygon, visibility, points, length = HAND_CASES[name]
    route = solve(polygon, visibility=visibility)
    assert isinstance(route, reference.ReferenceRoute)
    assert route.points == as_float_points(points)
    assert route.bends == max(len(points) - 2, 0)
    assert route.length == Fraction(length) and isinstance(route.length, Fraction)
    assert all(type(c) is float for p in route.points for c in p)


def test_default_visibility_is_rect():
    assert solve(Z) == solve(Z, visibility="rect")


# Fixed variant. Z under rect: T = (1,1), (2,1), (2,2), so A = (1,1), B = (2,2); Pi = (0,1),
# (2,1), (2,2), (3,2) with the connector at x = 2 climbing from y_1 = 1 to y_2 = 2.
FIXED_CASES = {
    # s.x = x_0: p = (0, y_1) before A -> s, p, Pi forwards to B.
    "before-A": (Z, "rect", (0, 0), [(0, 0), (0, 1), (2, 1), (2, 2)], 4),
    "before-A-float": (Z, "rect", (0.5, 0), [(0.5, 0), (0.5, 1), (2, 1), (2, 2)], Fraction(7, 2)),
    # p = (1, 1) = A ("at or before A").
    "at-A": (Z, "rect", (1, 0), [(1, 0), (1, 1), (2, 1), (2, 2)], 3),
    # s.x = x_m: p = (3, y_2) after B -> s, p, Pi backwards to A.
    "after-B": (Z, "rect", (3, 3), [(3, 3), (3, 2), (2, 2), (2, 1), (1, 1)], 4),
    # s = p on the last align, after B.
    "after-B-on-Pi": (Z, "rect", (2.5, 2), [(2.5, 2), (2, 2), (2, 1), (1, 1)], Fraction(5, 2)),
    # s.x = X_1^end: connector column, p = (2, clamp(3, [1, 2])) = (2, 2) = B; the vertical
    # s-p continues down the connector, so (2, 2) is not a bend.
    "at-B-connector": (Z, "rect", (2, 3), [(2, 3), (2, 1), (1, 1)], 3),
    # Strictly between, (i) wins on bends: (i) has 3 bends (U-turn at A), (ii) has 4.
    "between-i-bends": (Z, "rect", (1.5, 0),
                        [(1.5, 0), (1.5, 1), (1, 1), (2, 1), (2, 2)], Fraction(7, 2)),
    # Strictly between on the connector, (ii) wins on bends: p = (2, clamp(0)) = (2, 1);
    # (ii) = s, (2,2), U-turn, (2,1), (1,1) has 2 bends, (i) has 3.
    "between-ii-bends": (Z, "rect", (2, 0), [(2, 0), (2, 2), (2, 1), (1, 1)], 4),
    # Rectangle under axis: T = Pi = (0,1), (3,1); both candidates have 2 bends.
    # s.x = 1: (i) length 1 + 1 + 3 = 5 beats (ii) 1 + 2 + 3 = 6.
    "between-i-length": (RECTANGLE, "axis", (1, 0), [(1, 0), (1, 1), (0, 1), (3, 1)], 5),
    # s.x = 2: (ii) length 5 beats (i) 6.
    "between-ii-length": (RECTANGLE, "axis", (2, 0), [(2, 0), (2, 1), (3, 1), (0, 1)], 5),
    # s.x = 1.5: equal bends and length, (i) wins the tie.
    "between-tie": (RECTANGLE, "axis", (1.5, 0),
                    [(1.5, 0), (1.5, 1), (0, 1), (3, 1)], Fraction(11, 2)),
    # Rectangle under rect: T is the single point (0, 1) = A = B.
    "single-point-T-after": (RECTANGLE, "rect", (3, 0), [(3, 0), (3, 1), (0, 1)], 4),
    "single-point-T-at": (RECTANGLE, "rect", (0, 0), [(0, 0), (0, 1)], 1),
    "single-point-T-is-s": (RECTANGLE, "rect", (0, 1), [(0, 1)], 0),
    "start-on-top-edge": (RECTANGLE, "rect", (2, 1), [(2, 1), (0, 1)], 2),
}


@pytest.mark.parametrize("name", sorted(FIXED_CASES))
def test_fixed_variant_cases(name):
    polygon, visibility, start, points, length = FIXED_CASES[name]
    route = solve(polygon, visibility=visibility, start=start)
    assert route.points == as_float_points(points)
    assert route.bends == max(len(points) - 2, 0)
    assert route.length == Fraction(length)


def test_fixed_start_forms():
    expected = solve(Z, start=(1.5, 0))
    assert solve(Z, start=np.array([1.5, 0.0])) == expected
    assert solve(Z, start=[np.float64(1.5), np.int64(0)]) == expected


# ---------------------------------------------------------------------------------------------
# Exactness and input forms
# ---------------------------------------------------------------------------------------------


def test_float_lengths_are_exact():
    polygon = [(0.1, 0.0), (0.4, 0.0), (0.4, 0.7), (0.1, 0.7)]
    route = solve(polygon, visibility="axis")
    assert route.points == [(0.1, 0.7), (0.4, 0.7)]
    assert route.length == Fraction(0.4) - Fraction(0.1)  # not Fraction(3, 10)
    assert route.length != Fraction(3, 10)


def test_large_integers_are_compared_exactly():
    big = 2**60
    # x = big and big + 1 are equal as doubles but distinct here: two slabs.
    polygon = [(0, 0), (big + 1, 0), (big + 1, 1), (big, 1), (big, 2), (0, 2)]
    route = solve(polygon, visibility="axis")
    assert route.length == Fraction(big + 1)
    assert route.points == [(0.0, 1.0), (float(big + 1), 1.0)]


def test_input_forms_agree():
    P = generate(slabs=25, seed=5)
    expected = solve(P)
    assert solve(P.tolist()) == expected
    assert solve([tuple(p) for p in P.tolist()]) == expected
    assert solve(P.astype(np.float64)) == expected
    assert solve(P.astype(np.float32)) == expected
    assert solve(P.astype(object)) == expected
    assert solve([(float(x), int(y)) for x, y in P.tolist()]) == expected


@pytest.mark.parametrize("seed", range(40))
def test_normalisation_and_orientation_invariance(seed):
    P = generate(slabs=1 + seed % 15, seed=seed).tolist()
    rng = np.random.default_rng(seed)
    for visibility in ("rect", "axis"):
        expected = solve(P, visibility=visibility)
        assert solve(P[::-1], visibility=visibility) == expected  # clockwise
        shift = int(rng.integers(len(P)))
        assert solve(P[shift:] + P[:shift], visibility=visibility) == expected
        assert solve(P + [P[0]], visibility=visibility) == expected  # closing vertex
        doubled = [q for p in P for q in (p, p)]
        assert solve(doubled, visibility=visibility) == expected
        # Collinear middle vertex: the midpoint of every edge (halved in floats, exact).
        with_mid = []
        for p, q in zip(P, P[1:] + P[:1]):
            with_mid += [tuple(p), ((p[0] + q[0]) / 2, (p[1] + q[1]) / 2)]
        assert solve(with_mid, visibility=visibility) == expected


@pytest.mark.parametrize("seed", range(40))
def test_translation_scaling_and_mirror(seed):
    P = np.array(generate(slabs=2 + seed % 20, seed=seed))
    for visibility in ("rect", "axis"):
        route = solve(P, visibility=visibility)
        moved = solve(P + np.array([7, -3]), visibility=visibility)
        assert moved.points == [(x + 7, y - 3) for x, y in route.points]
        assert moved.length == route.length
        half = solve(P / 2, visibility=visibility)
        assert half.points == [(x / 2, y / 2) for x, y in route.points]
        assert half.length == route.length / 2
        # Mirroring y swaps the roles of the chains: the align heights may differ, but the
        # rules are symmetric in bends and in length.
        mirrored = solve(P * np.array([1, -1]), visibility=visibility)
        assert (mirrored.bends, mirrored.length) == (route.bends, route.length)


# ---------------------------------------------------------------------------------------------
# Structural properties on generated polygons (checked independently)
# ---------------------------------------------------------------------------------------------


def slab_table(P):
    """Distinct x-coordinates and (lo, hi) of each slab, from the horizontal edges."""
    P = [tuple(map(Fraction, p)) for p in P]
    edges = [(min(p[0], q[0]), max(p[0], q[0]), p[1]) for p, q in zip(P, P[1:] + P[:1])
             if p[1] == q[1]]
    xs = sorted({p[0] for p in P})
    table = []
    for a, b in zip(xs, xs[1:]):
        ys = sorted(y for x0, x1, y in edges if x0 <= a and b <= x1)
        assert len(ys) == 2
        table.append(tuple(ys))
    return xs, table


def column(xs, table, x):
    """The interval of P on the vertical line at x (an x-monotone polygon: one interval)."""
    intervals = [table[t] for t in range(len(table)) if xs[t] <= x <= xs[t + 1]]
    return min(lo for lo, _ in intervals), max(hi for _, hi in intervals)


def inside(xs, table, p, q):
    """Whether the axis-parallel segment pq lies in P."""
    (x0, y0), (x1, y1) = p, q
    if x0 == x1:
        lo, hi = column(xs, table, x0)
        return lo <= min(y0, y1) and max(y0, y1) <= hi
    a, b = min(x0, x1), max(x0, x1)
    for t in range(len(table)):
        if xs[t] < b and a < xs[t + 1] and not table[t][0] <= y0 <= table[t][1]:
            return False
    return all(column(xs, table, x)[0] <= y0 <= column(xs, table, x)[1] for x in (a, b))


def check_route(P, route, start=None):
    points = [tuple(map(Fraction, p)) for p in route.points]
    assert points, "a route has at least one point"
    assert route.bends == max(len(points) - 2, 0)
    for p, q in zip(points, points[1:]):
        assert p != q and (p[0] == q[0]) != (p[1] == q[1])  # distinct, axis-parallel
    for p, q, r in zip(points, points[1:], points[2:]):
        same_line = (p[0] == q[0] == r[0]) or (p[1] == q[1] == r[1])
        if same_line:  # only a U-turn may keep the line: q is not between p and r
            assert (q[0] - p[0]) * (r[0] - q[0]) + (q[1] - p[1]) * (r[1] - q[1]) < 0
    length = sum(abs(q[0] - p[0]) + abs(q[1] - p[1]) for p, q in zip(points, points[1:]))
    assert route.length == length
    xs, table = slab_table(P)
    for p, q in zip(points, points[1:] or points):
        assert inside(xs, table, p, q)
    if start is not None:
        assert points[0] == tuple(map(Fraction, start))


def on_route(point, points):
    (x, y) = point
    if len(points) == 1:
        return points[0] == point
    return any(min(p[0], q[0]) <= x <= max(p[0], q[0]) and min(p[1], q[1]) <= y <= max(p[1], q[1])
               for p, q in zip(points, points[1:]))


def boundary_points(P, rng, count):
    """Some boundary points of P: vertices and edge midpoints."""
    out = []
    for _ in range(count):
        i = int(rng.integers(len(P)))
        p, q = P[i], P[(i + 1) % len(P)]
        out.append(tuple(p) if rng.random() < 0.5 else ((p[0] + q[0]) / 2, (p[1] + q[1]) / 2))
    return out


@pytest.mark.parametrize("seed", range(150))
def test_routes_are_well_formed(seed):
    P = generate(slabs=1 + seed % 30, seed=seed).tolist()
    rng = np.random.default_rng(seed)
    xs, _ = slab_table(P)
    for visibility in ("rect", "axis"):
        T = solve(P, visibility=visibility)
        check_route(P, T)
        if visibility == "axis":
            # Pi: x-monotone from x_0 to x_m, alternating horizontal aligns and connectors.
            assert T.points[0][0] == xs[0] and T.points[-1][0] == xs[-1]
            assert len(T.points) % 2 == 0 and T.bends == len(T.points) - 2
            assert all(a[1] == b[1] for a, b in zip(T.points[::2], T.points[1::2]))
            assert all(a[0] <= b[0] for a, b in zip(T.points, T.points[1:]))
        for s in boundary_points(P, rng, 4):
            route = solve(P, visibility=visibility, start=s)
            check_route(P, route, start=s)
            # The route contains T: every vertex of T lies on the route.
            assert all(on_route(p, route.points) for p in T.points)


def test_axis_route_is_untrimmed_rect_route_is_a_part_of_it():
    for seed in range(200):
        P = generate(slabs=2 + seed % 30, seed=seed)
        pi = solve(P, visibility="axis")
        t = solve(P, visibility="rect")
        assert t.length <= pi.length
        assert t.bends <= pi.bends
        # Interior points of T are points of Pi.
        assert set(t.points[1:-1]) <= set(pi.points)


# ---------------------------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "polygon, match",
    [
        ([(0, 0), (1, 0), (1, 1)], "at least 4"),
        ([(0, 0), (0, 0), (0, 0), (0, 0)], "at least 4"),
        ([(0, 0), (2, 0), (2, 1), (1, 2), (0, 1)], "axis-parallel"),
        ([(0, 0), (3, 0), (3, 1), (1, 1), (5, 1), (5, 2), (0, 2)], "spike|simple|monotone"),
        ([(0, 0), (2, 0), (2, 1), (2, 0), (3, 0), (3, 2), (0, 2)], "spike"),
        ([(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (3, 2), (3, 3), (0, 3)], "monotone"),
        ([(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (1, 2), (1, 1), (0, 1)], "simple|monotone"),
        ([(0, 0), (2, 0), (2, 3), (1, 3), (1, 1), (3, 1), (3, 2), (0, 2)], "simple|monotone"),
        ([(0, 0), (1, 0), (1, float("nan")), (0, 1)], "finite"),
        ([(0, 0), (1, 0), (1, "a"), (0, 1)], "int or a float"),
        ([(0, 0), (1, 0, 5), (1, 1), (0, 1)], r"\(x, y\) pair"),
        (np.zeros((4, 3)), "shape"),
    ],
)
def test_unusable_polygons_raise(polygon, match):
    with pytest.raises(ValueError, match=match):
        solve(polygon)


def test_nan_in_array_raises():
    P = np.array(RECTANGLE, dtype=float)
    P[2, 1] = np.inf
    with pytest.raises(ValueError, match="finite"):
        solve(P)


def test_bad_arguments_raise():
    with pytest.raises(ValueError, match="visibility"):
        solve(Z, visibility="weak")
    for start in [(1.5, 0.5), (5, 0), (0, 2), (2.5, 2.5), (1, 0.5)]:  # inside or outside P
        with pytest.raises(ValueError, match="boundary"):
            solve(Z, start=start)
    with pytest.raises(ValueError):
        solve(Z, start=(1, 2, 3))
    # Boundary points are accepted, including on vertical edges at interior columns.
    for start in [(0, 0.5), (3, 2.5), (1, 2), (2, 1.5), (2, 0.5), (1, 0), (1, 3)]:
        assert solve(Z, start=start).points[0] == tuple(map(float, start))


# ---------------------------------------------------------------------------------------------
# Speed
# ---------------------------------------------------------------------------------------------


def test_speed_at_100k_vertices():
    P = generate(10**5, seed=1)
    begin = time.perf_counter()
    route = solve(P)
    solve(P, visibility="axis", start=(0.5, float(P[0, 1])))
    elapsed = time.perf_counter() - begin
    assert route.bends > 1000  # many groups
    assert elapsed < 10, f"two solves at 10^5 vertices took {elapsed:.2f} s"
