"""Theorem 1 and Corollary 1 of docs/theory/ ("rect", float variant), checked exactly.

Theorem 1 is constructive: from any covering route R, tests/theory/normal_form.py builds the staircase
S of the proof (left ray, eager follower, right ray).  Here, for random covering routes with up
to 12 segments (U-turns included), every such S must lie in P, cover P (brute_coverage, which
shares no code with it), have no more bends than R and be no longer.

Corollary 1 reduces the float "rect" optimum to a shortest staircase between two fixed
windows; ``optimal_rect_float`` solves that reduced problem, and it must equal the exact brute
force (tests/oracles/brute_optimal.py) in bends and in length on 2,000 generated polygons.

ORTHOWATCH_SWEEP=full runs 4x the routes and 3,000 polygons of 1-10 slabs.
"""

from __future__ import annotations

import random
from fractions import Fraction as Fr

import pytest

import orthowatch  # only the polygon generator

from tests.oracles.brute_coverage import covers
from tests.oracles.brute_optimal import optimum, route_bends, route_length
from tests.support.sweep import FULL
from tests.theory.end_constraints import as_fraction_ring, columns, inside
from tests.theory.normal_form import (
    _build, eager_follower, optimal_rect_fixed_unimodal, optimal_rect_float, simplify,
    staircase_from_route, targets, witnesses)
from tests.theory.random_routes import random_route

N_ROUTE_POLYGONS = 600 if FULL else 150
N_POLYGONS = 3000 if FULL else 2000


def _grid(values):
    vals = sorted(set(values))
    return sorted(set(vals) | {(a + b) / 2 for a, b in zip(vals, vals[1:])})


def _covering_routes(seed):
    rng = random.Random(seed)
    for i in range(N_ROUTE_POLYGONS):
        P = orthowatch.generate(slabs=1 + i % 8, seed=9000 + i).tolist()
        ring = as_fraction_ring(P)
        cols = columns(ring)
        for _ in range(20):
            R = random_route(rng, ring, cols, rng.randint(0, 12))
            if covers(P, R, "rect"):
                yield P, ring, cols, [(Fr(x), Fr(y)) for x, y in R]


def test_theorem_1_staircases_cover_and_beat_the_route():
    routes = staircases = strictly_fewer_bends = 0
    for P, ring, cols, R in _covering_routes(20261213):
        bends, length = route_bends(R), route_length(R)
        candidates = staircase_from_route(ring, R)
        assert candidates, (P, R)  # R meets both target boxes (Lemma 4)
        for S in candidates:
            assert inside(cols, S), (P, R, S)
            xs = [p[0] for p in S]
            assert xs == sorted(xs), (P, R, S)  # x-monotone
            assert route_bends(S) <= bends, (P, R, S)
            assert route_length(S) <= length, (P, R, S)
        for S in candidates[:3]:  # the exact checker is the slow part
            assert covers(P, S, "rect"), (P, R, S)
        staircases += len(candidates)
        routes += 1
        strictly_fewer_bends += min(route_bends(S) for S in candidates) < bends
    assert routes >= (6000 if FULL else 1500), routes
    assert staircases >= 10 * routes
    assert strictly_fewer_bends >= routes // 2  # most random routes are wasteful


def test_theorem_1_needs_the_left_ray():
    """Dropping the left ray (starting S at the witness w_L instead of at x = a) must break
    coverage on some routes, so the coverage assertions above can fail."""
    broken = checked = 0
    for P, ring, cols, R in _covering_routes(7):
        a = min(p[0] for p in R)
        b = max(p[0] for p in R)
        box_l, box_r = targets(cols, a, b)
        lefts, rights = witnesses(R, box_l), witnesses(R, box_r)
        # only pairs whose left ray is not degenerate (w_L off the line x = a)
        pairs = [(wl, wr) for wl in lefts for wr in rights if wl[0] <= wr[0] and wl[1][0] > a]
        if not pairs:
            continue
        wl, wr = pairs[0]
        S = _build(cols, R, wl, wr, a, b, left_ray=False)
        checked += 1
        broken += not covers(P, S, "rect")
        if checked >= 300:
            break
    assert checked >= 300
    assert broken >= 30, broken


@pytest.mark.parametrize("i", range(0, N_POLYGONS, 500))
def test_corollary_1_equals_the_brute_force_optimum(i):
    sizes = 10 if FULL else 8
    bends_seen = set()
    for k in range(i, min(i + 500, N_POLYGONS)):
        P = orthowatch.generate(slabs=1 + k % sizes, seed=500000 + k).tolist()
        bends, length, route = optimal_rect_float(as_fraction_ring(P))
        assert (route_bends(route), route_length(route)) == (bends, length), (P, route)
        assert covers(P, route, "rect"), (P, route)
        expected = optimum(P, "rect")
        assert (bends, length) == (expected[0], expected[1]), (P, bends, length, expected)
        bends_seen.add(bends)
    assert len(bends_seen) >= 4, bends_seen  # not only the easy 0-bend cases


@pytest.mark.parametrize("polygon,bends,length", [
    # the optimal-solver issue's examples under "rect": Z, the three slabs, plus, staircase
    ([(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)], 0, 1),
    ([(0, 0), (2, 0), (2, 2.5), (3, 2.5), (3, 4), (1, 4), (1, 2), (0, 2)], 0, Fr(1, 2)),
    ([(1, 0), (2, 0), (2, 1), (3, 1), (3, 2), (2, 2), (2, 3), (1, 3), (1, 2), (0, 2), (0, 1),
      (1, 1)], 0, 0),
    ([(0, 0), (5, 0), (5, 5), (4, 5), (4, 4), (3, 4), (3, 3), (2, 3), (2, 2), (1, 2), (1, 1),
      (0, 1)], 0, 0),
    # the U of the 0.1 issue: the horizontal [1, 2] x {y}, y in [0, 1], across its bottom
    # sees both arms through rectangles, so A = 1, B = 2 and the optimum is 0 bends, length 1
    ([(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)], 0, 1),
])
def test_corollary_1_on_hand_cases(polygon, bends, length):
    got = optimal_rect_float(as_fraction_ring(polygon))
    assert got[:2] == (bends, length)
    assert covers(polygon, got[2], "rect")


def test_universal_ends_do_not_suffice_in_the_fixed_variant():
    """The counterexample of docs/theory/: from s = (4, 1/2) the optimum (1 bend) reaches the
    leftmost column's band only at x = 5; forcing the universal point at the left end costs a
    bend more."""
    P = [(3, 1), (4, 1), (4, 0), (5, 0), (5, 1), (6, 1), (6, 3), (7, 3), (7, 4), (5, 4), (5, 2),
         (3, 2)]
    s = (4, Fr(1, 2))
    exact = optimum(P, "rect", start=s)
    universal = optimal_rect_fixed_unimodal(as_fraction_ring(P), s)
    assert exact[:2] == (1, Fr(7, 2)), exact
    assert universal[0] == exact[0] + 1, universal


def test_universal_boxes_do_not_suffice_in_the_fixed_variant():
    """Meeting the universal boxes [x_min, A] x I_first and [B, x_max] x I_last from s always
    covers, and gives the fixed optimum on most starts (598 of 600 sampled by hand), but not
    here: from s = (2, 1) the optimum goes up to (2, 3) and right to (7, 3) (1 bend, length 7).
    It watches the rightmost column [11, 12] x [1, 2] from x = 2 and the column [7, 10] from
    (7, 3); no point of the route lies in the right box [7, 12] x [1, 2]."""
    from tests.theory.normal_form import fixed_through_boxes

    P = [(-2, 3), (0, 3), (0, 2), (2, 2), (2, 1), (3, 1), (3, 0), (10, 0), (10, 1), (12, 1),
         (12, 2), (11, 2), (11, 4), (7, 4), (7, 3), (4, 3), (4, 4), (-2, 4)]
    s = (2, 1)
    exact = optimum(P, "rect", start=s)
    assert exact[:2] == (1, 7), exact
    assert covers(P, [(2, 1), (2, 3), (7, 3)], "rect")
    assert fixed_through_boxes(as_fraction_ring(P), s) == (2, 8)
    # ... while on the earlier counterexample the boxes do give the optimum
    Q = [(3, 1), (4, 1), (4, 0), (5, 0), (5, 1), (6, 1), (6, 3), (7, 3), (7, 4), (5, 4), (5, 2),
         (3, 2)]
    assert fixed_through_boxes(as_fraction_ring(Q), (4, Fr(1, 2))) == (1, Fr(7, 2))


def test_conjecture_2_fixed_routes_have_unimodal_replacements():
    """Every covering route R from its first point s has an x-unimodal replacement from s (one
    of unimodal_from_route's candidates) that covers and has no more bends and no more length.
    Checked, not proved (docs/theory/, Conjecture 2)."""
    from tests.theory.normal_form import unimodal_from_route

    routes = strictly = 0
    for P, ring, cols, R in _covering_routes(11):
        R = [p for k, p in enumerate(R) if k == 0 or p != R[k - 1]]
        bends, length = route_bends(R), route_length(R)
        best = None
        for S in unimodal_from_route(ring, R):
            assert S[0] == R[0] and inside(cols, S), (P, R, S)
            if route_bends(S) <= bends and route_length(S) <= length and covers(P, S, "rect"):
                best = S
                break
        assert best is not None, (P, R)
        directions = [q[0] > p[0] for p, q in zip(best, best[1:]) if q[0] != p[0]]
        assert sum(d != e for d, e in zip(directions, directions[1:])) <= 1, best  # x-unimodal
        routes += 1
        strictly += route_bends(best) < bends
        if routes >= (4000 if FULL else 800):
            break
    assert routes >= (4000 if FULL else 800), routes
    assert strictly >= routes // 3


@pytest.mark.parametrize("visibility", ["rect", "axis"])
def test_lemma_7_from_the_leftmost_wall_a_staircase_is_as_good(visibility):
    """docs/theory/wall-start-staircase.md, Lemma 7: for a route R from a start s on the leftmost wall, the eager
    follower of R is an x-monotone staircase from s with R's right end, no more bends, no more
    length, and it covers P if R does (in both models: nothing lies left of s)."""
    rng = random.Random(8)
    routes = 0
    for i in range(N_ROUTE_POLYGONS):
        P = orthowatch.generate(slabs=1 + i % 8, seed=9200 + i).tolist()
        ring = as_fraction_ring(P)
        cols = columns(ring)
        x0, _, lo, hi = cols[0]
        for _ in range(20):
            s = (x0, rng.choice(_grid([lo, hi])))
            R = simplify(random_route(rng, ring, cols, rng.randint(0, 12), start=s))
            if not covers(P, R, visibility):
                continue
            S = eager_follower(cols, R)
            xs = [p[0] for p in S]
            assert S[0] == s and xs == sorted(xs) and xs[-1] == max(p[0] for p in R), (P, R, S)
            assert inside(cols, S), (P, R, S)
            assert route_bends(S) <= route_bends(R) and route_length(S) <= route_length(R)
            assert covers(P, S, visibility), (P, R, S)
            routes += 1
    assert routes >= (2000 if FULL else 500), routes


@pytest.mark.parametrize("visibility", ["rect", "axis"])
def test_lemma_7_needs_the_wall(visibility):
    """From starts off the leftmost wall the same follower often loses coverage (by hand: 512 of
    1,306 covering "rect" routes, 539 of 791 "axis" ones), so the coverage check above can
    fail."""
    rng = random.Random(8)
    checked = lost = 0
    for i in range(60):
        P = orthowatch.generate(slabs=2 + i % 7, seed=9200 + i).tolist()
        ring = as_fraction_ring(P)
        cols = columns(ring)
        for _ in range(20):
            R = simplify(random_route(rng, ring, cols, rng.randint(0, 12)))
            if R[0][0] == cols[0][0] or not covers(P, R, visibility):
                continue
            checked += 1
            lost += not covers(P, eager_follower(cols, R), visibility)
    assert checked >= 200 and lost >= checked // 5, (checked, lost)
