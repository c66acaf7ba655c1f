"""Tests of orthowatch._generate (random x-monotone orthogonal polygons).

Validity is checked with an independent, deliberately simple checker written here (no code of
orthowatch is used for it).
"""

from __future__ import annotations

import numpy as np
import pytest

from orthowatch._generate import generate



# ---------------------------------------------------------------------------------------------
# Independent checker
# ---------------------------------------------------------------------------------------------


def check_polygon(P: np.ndarray) -> None:
    """Asserts P is a simple, x-monotone, orthogonal, counter-clockwise polygon without
    repeated or collinear vertices."""
    assert isinstance(P, np.ndarray) and P.dtype == np.int64 and P.flags["C_CONTIGUOUS"]
    assert P.ndim == 2 and P.shape[1] == 2 and P.shape[0] >= 4
    n = len(P)
    Q = np.roll(P, -1, axis=0)
    d = Q - P
    # Orthogonal, no zero-length edge: exactly one coordinate changes along each edge.
    assert (((d[:, 0] != 0) & (d[:, 1] == 0)) | ((d[:, 0] == 0) & (d[:, 1] != 0))).all()
    # No collinear vertex and no spike: consecutive edges are perpendicular.
    horizontal = d[:, 1] == 0
    assert (horizontal != np.roll(horizontal, 1)).all()
    # Counter-clockwise: positive shoelace area (Python ints, exact).
    area2 = sum(int(P[i, 0]) * int(Q[i, 1]) - int(Q[i, 0]) * int(P[i, 1]) for i in range(n))
    assert area2 > 0
    # Simple: an axis-parallel segment is its own bounding box, so two edges share a point
    # iff their boxes intersect. Non-adjacent edges must not; adjacent edges (perpendicular)
    # then share only their common vertex.
    xmin, xmax = np.minimum(P[:, 0], Q[:, 0]), np.maximum(P[:, 0], Q[:, 0])
    ymin, ymax = np.minimum(P[:, 1], Q[:, 1]), np.maximum(P[:, 1], Q[:, 1])
    meet = (np.maximum.outer(xmin, xmin) <= np.minimum.outer(xmax, xmax)) & (
        np.maximum.outer(ymin, ymin) <= np.minimum.outer(ymax, ymax)
    )
    i, j = np.nonzero(np.triu(meet, 1))
    adjacent = (j - i == 1) | ((i == 0) & (j == n - 1))
    assert adjacent.all(), f"edges {i[~adjacent][:1]} and {j[~adjacent][:1]} intersect"
    # x-monotone: a vertical line in every open slab crosses exactly two horizontal edges.
    xs = np.unique(P[:, 0])
    mid2 = xs[:-1] + xs[1:]  # twice the midpoints, to stay in integers
    hx0, hx1 = xmin[horizontal], xmax[horizontal]
    crossings = ((2 * hx0[None, :] < mid2[:, None]) & (mid2[:, None] < 2 * hx1[None, :])).sum(1)
    assert (crossings == 2).all()


def slab_intervals(P: np.ndarray):
    """(lo, hi) of every slab, read off the horizontal edges crossing its midpoint."""
    Q = np.roll(P, -1, axis=0)
    horizontal = P[:, 1] == Q[:, 1]
    x0 = np.minimum(P[:, 0], Q[:, 0])[horizontal]
    x1 = np.maximum(P[:, 0], Q[:, 0])[horizontal]
    y = P[horizontal, 1]
    xs = np.unique(P[:, 0])
    out = []
    for a, b in zip(xs[:-1], xs[1:]):
        ys = sorted(y[(x0 <= a) & (b <= x1)].tolist())
        assert len(ys) == 2
        out.append((ys[0], ys[1]))
    return out


def corridors(slabs):
    """Greedy balanced groups (closed intervals) as a list of corridors (low, high)."""
    low, high = slabs[0]
    result = []
    for lo, hi in slabs[1:]:
        if hi < low or lo > high:
            result.append((low, high))
            low, high = lo, hi
        else:
            low, high = max(low, lo), min(high, hi)
    result.append((low, high))
    return result


# ---------------------------------------------------------------------------------------------
# Tests
# ---------------------------------------------------------------------------------------------


def test_checker_rejects_bad_polygons():
    good = np.array([(0, 0), (3, 0), (3, 1), (0, 1)], dtype=np.int64)
    check_polygon(good)
    with pytest.raises(AssertionError):
        check_polygon(np.ascontiguousarray(good[::-1]))  # clockwise
    with pytest.raises(AssertionError):  # not x-monotone (a C opening to the right)
        check_polygon(np.array([(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (3, 2), (3, 3), (0, 3)],
                               dtype=np.int64))
    with pytest.raises(AssertionError):  # two squares touching at a corner
        check_polygon(np.array([(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (1, 2), (1, 1), (0, 1)],
                               dtype=np.int64))


@pytest.mark.parametrize("block", range(4))
def test_slabs_mode_polygons_are_valid(block):
    for seed in range(block * 1000, block * 1000 + 1000):
        m = 1 + seed % 60
        P = generate(slabs=m, seed=seed)
        check_polygon(P)
        slabs = slab_intervals(P)
        assert len(slabs) == m
        for (lo0, hi0), (lo1, hi1) in zip(slabs, slabs[1:]):
            assert min(hi0, hi1) > max(lo0, lo1) and (lo0, hi0) != (lo1, hi1)


def test_n_vertices_mode_polygons_are_valid():
    for seed in range(500):
        n = 6 + 2 * (seed % 150)
        P = generate(n, seed=seed)
        assert P.shape == (n, 2)
        check_polygon(P)
        # Every interior boundary changes exactly one chain: n / 2 distinct x-coordinates.
        slabs = slab_intervals(P)
        assert len(slabs) == n // 2 - 1
        for (lo0, hi0), (lo1, hi1) in zip(slabs, slabs[1:]):
            assert (lo0 == lo1) != (hi0 == hi1)
            assert min(hi0, hi1) > max(lo0, lo1)


@pytest.mark.parametrize("n", [6, 8, 1000, 10**5 + 2, 10**6])
def test_exact_vertex_count(n):
    P = generate(n, seed=7)
    assert P.shape == (n, 2) and P.dtype == np.int64 and P.flags["C_CONTIGUOUS"]
    assert len(np.unique(P[:, 0])) == n // 2


def test_large_polygon_is_valid_in_the_cheap_sense():
    n = 200_000
    P = generate(n, seed=11)
    Q = np.roll(P, -1, axis=0)
    d = Q - P
    assert ((d[:, 0] == 0) != (d[:, 1] == 0)).all()
    horizontal = d[:, 1] == 0
    assert (horizontal != np.roll(horizontal, 1)).all()
    # Lower chain (first half) runs right, upper chain runs left.
    assert (np.diff(P[: n // 2, 0]) >= 0).all() and (np.diff(P[n // 2:, 0]) <= 0).all()
    slabs = slab_intervals(generate(4000, seed=11))
    assert all(lo < hi for lo, hi in slabs)


def test_deterministic():
    for kwargs in ({"slabs": 17}, {"slabs": 1}, {"n_vertices": 5000}):
        a = generate(**kwargs, seed=123)
        b = generate(**kwargs, seed=123)
        c = generate(**kwargs, seed=124)
        assert np.array_equal(a, b)
        if kwargs != {"slabs": 1}:  # a rectangle may repeat; anything larger should not
            assert not np.array_equal(a, c)
    assert np.array_equal(generate(1000), generate(1000, seed=0))


def test_many_balanced_groups():
    # Benchmarks: corridors must keep breaking, not form one long corridor.
    for seed in range(5):
        slabs = slab_intervals(generate(10_000, seed=seed))
        groups = corridors(slabs)
        assert len(groups) >= len(slabs) / 20
    # Tests: most polygons with some slabs split into several groups.
    multi = sum(len(corridors(slab_intervals(generate(slabs=20, seed=s)))) >= 2
                for s in range(300))
    assert multi >= 150
    three = sum(len(corridors(slab_intervals(generate(slabs=40, seed=s)))) >= 3
                for s in range(300))
    assert three >= 100


def test_slabs_mode_variety():
    both = lower_only = upper_only = zero_height = peaks = stairs = 0
    for seed in range(500):
        slabs = slab_intervals(generate(slabs=2 + seed % 30, seed=seed))
        for (lo0, hi0), (lo1, hi1) in zip(slabs, slabs[1:]):
            both += lo0 != lo1 and hi0 != hi1
            lower_only += lo0 != lo1 and hi0 == hi1
            upper_only += lo0 == lo1 and hi0 != hi1
        for (a, _), (b, _), (c, _) in zip(slabs, slabs[1:], slabs[2:]):
            stairs += a < b < c or a > b > c
        for (_, a), (_, b), (_, c) in zip(slabs, slabs[1:], slabs[2:]):
            peaks += a < b > c
        zero_height += sum(low == high for low, high in corridors(slabs))
    for count in (both, lower_only, upper_only, zero_height, peaks, stairs):
        assert count >= 50


def test_argument_errors():
    with pytest.raises(TypeError, match="exactly one"):
        generate()
    with pytest.raises(TypeError, match="exactly one"):
        generate(10, slabs=3)
    for bad in (4, 7, 5, 0, -6):
        with pytest.raises(ValueError, match="even"):
            generate(bad)
    with pytest.raises(ValueError, match="slabs"):
        generate(slabs=0)
    with pytest.raises(TypeError):
        generate(10.0)
    with pytest.raises(TypeError):
        generate(slabs=True)
    assert generate(np.int64(8)).shape == (8, 2)


# ---------------------------------------------------------------------------------------------
# kind="snake": path polygons that are not x-monotone
# ---------------------------------------------------------------------------------------------


def test_snakes_are_path_polygons_that_are_not_x_monotone():
    import orthowatch

    for n in range(8, 400, 4):
        for seed in range(3):
            v = generate(n, kind="snake", seed=seed)
            assert v.shape == (n, 2) and v.dtype == np.int64 and v.flags.c_contiguous
            orthowatch._core.validate(v.astype(np.float64), False)  # simple, else it raises
            with pytest.raises(orthowatch.NotMonotoneError):
                orthowatch._core.validate(v.astype(np.float64), True)
            assert orthowatch.decompose(v).is_path
            x, y = v[:, 0].astype(object), v[:, 1].astype(object)
            assert sum(x * np.roll(y, -1) - np.roll(x, -1) * y) > 0  # counter-clockwise


def test_snake_arguments_and_determinism():
    assert (generate(40, kind="snake", seed=7) == generate(40, kind="snake", seed=7)).all()
    assert not np.array_equal(generate(40, kind="snake", seed=7), generate(40, kind="snake", seed=8))
    for bad in (6, 10, 0):
        with pytest.raises(ValueError):
            generate(bad, kind="snake")
    with pytest.raises(TypeError):
        generate(slabs=3, kind="snake")
    with pytest.raises(ValueError):
        generate(8, kind="maze")


# ---------------------------------------------------------------------------------------------
# kind="spiral" and kind="comb"
# ---------------------------------------------------------------------------------------------


def _is_simple_both_ways(v):
    """The core's contact sweep and CGAL's is_simple (independent code) must both say simple."""
    import orthowatch

    orthowatch._core.validate(v.astype(np.float64), False)  # raises if not simple
    if orthowatch._verify.available:
        assert orthowatch._verify.cgal_is_simple(v.astype(np.float64))


def _x_monotone(v):
    import orthowatch

    try:
        orthowatch._core.validate(np.ascontiguousarray(v, dtype=np.float64), True)
    except orthowatch.NotMonotoneError:
        return False
    return True


def _ccw(v):
    x, y = v[:, 0].astype(object), v[:, 1].astype(object)
    return sum(x * np.roll(y, -1) - np.roll(x, -1) * y) > 0


def test_spirals_are_path_polygons_in_both_frames_and_monotone_in_neither():
    import orthowatch

    for n in range(8, 300, 2):
        for seed in range(2):
            v = generate(n, kind="spiral", seed=seed)
            assert v.shape == (n, 2) and v.dtype == np.int64 and v.flags.c_contiguous
            _is_simple_both_ways(v)
            assert _ccw(v)
            assert orthowatch.decompose(v).is_path
            assert orthowatch.decompose(v[:, ::-1]).is_path
            if n >= 10:
                assert not _x_monotone(v) and not _x_monotone(v[:, ::-1])


def test_combs_are_y_monotone_and_not_vertical_path_polygons():
    import orthowatch

    for n in range(8, 300, 4):
        for seed in range(2):
            v = generate(n, kind="comb", seed=seed)
            assert v.shape == (n, 2) and v.dtype == np.int64 and v.flags.c_contiguous
            _is_simple_both_ways(v)
            assert _ccw(v)
            assert _x_monotone(v[:, ::-1])  # y-monotone
            assert orthowatch.decompose(v[:, ::-1]).is_path
            assert _x_monotone(v) == (n == 8)  # spine and one tooth: an L
            assert orthowatch.decompose(v).is_path == (n <= 12)  # two teeth: a C, still a path


def test_large_spiral_and_comb():
    import orthowatch

    spiral = generate(200_000, kind="spiral", seed=3)
    comb = generate(200_000, kind="comb", seed=3)
    for v in (spiral, comb):
        assert len(v) == 200_000
        orthowatch._core.validate(v.astype(np.float64), False)
    assert orthowatch.decompose(spiral).is_path
    assert orthowatch.decompose(comb[:, ::-1]).is_path


@pytest.mark.parametrize("kind, bad", [("spiral", (6, 9, 0)), ("comb", (4, 10, 0))])
def test_spiral_and_comb_arguments_and_determinism(kind, bad):
    assert (generate(40, kind=kind, seed=7) == generate(40, kind=kind, seed=7)).all()
    assert not np.array_equal(generate(40, kind=kind, seed=7), generate(40, kind=kind, seed=8))
    for n in bad:
        with pytest.raises(ValueError):
            generate(n, kind=kind)
    with pytest.raises(TypeError):
        generate(slabs=3, kind=kind)
