"""orientation="auto" | "x" | "y" (docs/theory/paper-method.md section 8).

"y" must be the mirror image of "x" on the swapped polygon; "auto" must return the better of the
frames that apply (fewer bends, then shorter, x on a tie) and say which; the independent
reference must agree with the C++ route in every frame. Every route is also checked by the exact
verifier (conftest.py) and here by the brute-force checker on small polygons.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

import orthowatch
from orthowatch import reference

from tests.oracles.brute_coverage import covers
from tests.support.paper_solve import paper_solve
from tests.support.shapes import NEITHER, PLUS, STAIR, U_POLY, Z_POLY

MODELS = ("rect", "axis")


def swap(points):
    return [(p[1], p[0]) for p in points]


def exact_length(points):
    return sum((abs(Fraction(a[0]) - Fraction(b[0])) + abs(Fraction(a[1]) - Fraction(b[1]))
                for a, b in zip(points, points[1:])), Fraction(0))


def boundary_starts(P):
    """A vertex, an edge midpoint and a quarter point of an edge."""
    (x0, y0), (x1, y1) = P[0], P[1]
    return [tuple(P[0]), ((x0 + x1) / 2, (y0 + y1) / 2), ((3 * x0 + x1) / 4, (3 * y0 + y1) / 4)]


def small_polygons():
    out = [list(map(tuple, orthowatch.generate(slabs=1 + i % 6, seed=300 + i).tolist()))
           for i in range(60)]
    out += [list(map(tuple, orthowatch.generate(n, kind=k, seed=s).tolist()))
            for k, ns in (("spiral", (8, 10, 14, 20)), ("comb", (8, 12, 16, 24)),
                          ("snake", (8, 12, 16)))
            for n in ns for s in range(3)]
    return out + [Z_POLY, U_POLY, PLUS, STAIR]


def test_z_under_axis_is_one_vertical_segment_in_the_y_frame():
    # Swapped, Z has slabs [0,1]x[0,2], [1,2]x[1,2], [2,3]x[1,3]: one group with corridor [1,2],
    # y = M_1 = 2, no trimming under "axis": the segment (0,2)-(3,2), i.e. (2,0)-(2,3) back in
    # the caller's frame. 0 bends beat the x frame's 2 (docs/theory/paper-errata.md note 7).
    r = paper_solve(Z_POLY, visibility="axis")
    assert r.orientation == "y"
    assert r.points.tolist() == [[2, 0], [2, 3]] and r.bends == 0 and r.length == 3
    assert paper_solve(Z_POLY, visibility="axis", orientation="x").bends == 2
    assert covers(Z_POLY, r.points.tolist(), "axis")


@pytest.mark.parametrize("visibility", MODELS)
def test_y_frame_is_the_x_frame_of_the_swapped_polygon(visibility):
    for P in small_polygons():
        for start in [None] + boundary_starts(P):
            try:
                y = paper_solve(P, visibility=visibility, start=start, orientation="y")
            except orthowatch.NotPathPolygonError:
                with pytest.raises(orthowatch.NotPathPolygonError):
                    paper_solve(swap(P), visibility=visibility, orientation="x")
                continue
            x = paper_solve(swap(P), visibility=visibility,
                                 start=None if start is None else (start[1], start[0]),
                                 orientation="x")
            assert y.points.tolist() == [list(p) for p in swap(x.points.tolist())]
            assert (y.bends, y.length, y.orientation) == (x.bends, x.length, "y")


@pytest.mark.parametrize("visibility", MODELS)
def test_auto_keeps_the_better_frame(visibility):
    wins = {"x": 0, "y": 0}
    for P in small_polygons():
        for start in [None] + boundary_starts(P):
            frames = {}
            for frame in ("x", "y"):
                try:
                    frames[frame] = paper_solve(P, visibility=visibility, start=start,
                                                     orientation=frame)
                except orthowatch.NotPathPolygonError:
                    pass
            auto = paper_solve(P, visibility=visibility, start=start)
            key = {f: (r.bends, exact_length(r.points.tolist())) for f, r in frames.items()}
            if "x" in frames and _only_x_is_tried(P):
                best = "x"  # an x-monotone polygon that is not y-monotone: x only (section 8)
            else:
                best = min(key, key=lambda f: (key[f], f))  # "x" < "y" breaks ties
            assert auto.orientation == best
            assert auto.points.tolist() == frames[best].points.tolist()
            if len(P) <= 24:
                assert covers(P, auto.points.tolist(), visibility)
            wins[best] += 1
    assert wins["x"] > 50 and wins["y"] > 50, wins  # both frames really win sometimes


def _only_x_is_tried(P):
    """x-monotone but not y-monotone, decided here from vertical / horizontal line sections."""
    return _monotone(P) and not _monotone(swap(P))


def _monotone(P):
    xs = sorted({p[0] for p in P})
    n = len(P)
    for a, b in zip(xs, xs[1:]):
        xm = Fraction(a + b, 2)
        crossings = sum(1 for i in range(n) if P[i][1] == P[(i + 1) % n][1]
                        and min(P[i][0], P[(i + 1) % n][0]) < xm < max(P[i][0], P[(i + 1) % n][0]))
        if crossings != 2:
            return False
    return True


def test_x_monotone_polygon_that_is_a_horizontal_path_only_uses_the_x_frame():
    # A snake with x and y swapped is x-monotone and its horizontal decomposition is a path, but
    # it is not y-monotone: auto does not look for the horizontal path (that would cost
    # O(n log n) on every x-monotone input), so the x frame is the answer.
    P = swap(orthowatch.generate(40, kind="snake", seed=1).tolist())
    assert orthowatch.decompose(swap(P)).is_path
    auto = paper_solve(P)
    assert auto.orientation == "x"
    assert auto.points.tolist() == paper_solve(P, orientation="x").points.tolist()
    assert paper_solve(P, orientation="y").orientation == "y"  # but it can be asked for


def test_large_x_monotone_polygon_stays_in_the_x_frame():
    P = orthowatch.generate(10_000, seed=5)
    auto = paper_solve(P)
    assert auto.orientation == "x"
    assert np.array_equal(auto.points, paper_solve(P, orientation="x").points)


def _frames_with_a_reference(P):
    """The orientations whose C++ route the reference (monotone polygons only) can reproduce."""
    x_ok, y_ok = _monotone(P), _monotone(swap(P))
    frames = [f for f, ok in (("x", x_ok), ("y", y_ok)) if ok]
    # auto also uses the path method in the x frame when P is not x-monotone but a path polygon
    if x_ok or (y_ok and not orthowatch.decompose(P).is_path):
        frames.append("auto")
    return frames


@pytest.mark.parametrize("visibility", MODELS)
def test_reference_agrees_in_every_frame(visibility):
    compared = 0
    for P in small_polygons():
        for start in [None] + boundary_starts(P):
            for frame in _frames_with_a_reference(P):
                got = paper_solve(P, visibility=visibility, start=start, orientation=frame)
                ref = reference.solve(P, visibility=visibility, start=start, orientation=frame)
                compared += 1
                assert got.points.tolist() == [list(p) for p in ref.points], (P, start, frame)
                assert got.bends == ref.bends and Fraction(got.length) == ref.length
    assert compared > 500


def test_large_comb_is_solved_in_the_y_frame():
    comb = orthowatch.generate(100_000, kind="comb", seed=2)
    r = paper_solve(comb)
    assert r.orientation == "y"
    # Under "rect" the spine's column sees every tooth: the y-frame route is one segment.
    assert r.bends <= 1
    ref = reference.solve(comb.tolist())
    assert r.points.tolist() == [list(p) for p in ref.points]


def test_neither_frame_and_bad_orientation():
    with pytest.raises(orthowatch.NotPathPolygonError):
        paper_solve(NEITHER)
    with pytest.raises(orthowatch.InvalidArgumentError, match="orientation"):
        paper_solve(Z_POLY, orientation="z")
    with pytest.raises(ValueError, match="orientation"):
        reference.solve(Z_POLY, orientation="diagonal")
    for frame in ("auto", "x", "y"):  # malformed input is refused in every frame
        with pytest.raises(ValueError, match="shape"):
            reference.solve(np.zeros((4, 3)), orientation=frame)
        with pytest.raises(orthowatch.InvalidArgumentError, match="shape"):
            paper_solve(np.zeros((4, 3)), orientation=frame)


@pytest.mark.parametrize("algorithm", ["paper", "optimal"])
@pytest.mark.parametrize("orientation", ["x", "y", "auto"])
def test_errors_name_the_callers_coordinates_in_every_frame(algorithm, orientation):
    """The y frame solves the swapped polygon, but a bad start or a self-intersection is reported
    in the caller's coordinates, as the x frame reports it."""
    with pytest.raises(orthowatch.InvalidStartError, match=r"\(2\.5, 0\.5\) is not in the"):
        orthowatch.solve(Z_POLY, algorithm=algorithm, start=(2.5, 0.5), orientation=orientation)
    if algorithm == "paper":  # the programmes take a start inside P
        with pytest.raises(orthowatch.InvalidStartError,
                           match=r"\(1\.5, 0\.5\) is not on the boundary"):
            orthowatch.solve(Z_POLY, algorithm=algorithm, start=(1.5, 0.5),
                             orientation=orientation)
    crossed = [(0, 0), (2, 0), (2, 2), (0, 2), (0, 1), (3, 1), (3, 0.5), (0, 0.5)]
    with pytest.raises(orthowatch.InvalidPolygonError, match=r"meets edge 1-2 at \(2, 0\.5\)"):
        orthowatch.solve(crossed, algorithm=algorithm, orientation=orientation)
