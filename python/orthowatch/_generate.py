"""Seeded random orthogonal polygons with integer coordinates: x-monotone ones, path polygons
that are not x-monotone (snakes, spirals, combs), and office floor plans (orthowatch/_office.py).

``generate(n_vertices)`` builds benchmark polygons of an exact size (vectorised with numpy, fast
up to 10^7 vertices); ``generate(slabs=...)`` builds small, varied test polygons. Both return a
counter-clockwise (n, 2) int64 array without repeated or collinear vertices, and both are
deterministic for a given seed. ``generate(n_vertices, kind="office", holes=k)`` with k >= 1
returns a plan with holes instead: a dict of the outer ring and k clockwise holes (pillars,
islands and courtyards), n_vertices vertices in all.

Every polygon is described by its slabs (docs/theory/paper-method.md, section 1): boundaries
x_0 < ... < x_m and intervals [lo_t, hi_t] with lo_t < hi_t, consecutive intervals overlapping
with positive length and differing in lo or hi. The vertices follow from the slabs: the lower
chain left to right, then the upper chain right to left.
"""

from __future__ import annotations

import operator
from typing import Dict, List, Literal, Sequence, Tuple, Union

import numpy as np

from ._office import Layout, hole_counts, min_vertices, office_plan, office_plan_with_holes

__all__ = ["generate"]

Kind = Literal["monotone", "snake", "spiral", "comb", "office"]

# n_vertices mode: random-walk step range and extra corridor height. Small values keep the
# corridors short-lived, so a polygon splits into many balanced groups.
_WALK_STEP = 3  # steps of the walk A_r are drawn from -_WALK_STEP.._WALK_STEP
_HIGH_GAP = 3  # B_r = max(A_r, A_{r+1}) + 1 + (0.._HIGH_GAP)
_MAX_WIDTH = 10  # slab widths are drawn from 1.._MAX_WIDTH


def _as_count(value: object, name: str) -> int:
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be an integer, got {value!r}")
    try:
        return operator.index(value)  # type: ignore[arg-type]
    except TypeError:
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}") from None


Plan = Dict[str, Union[np.ndarray, List[np.ndarray]]]  # generate(kind="office", holes=k >= 1)


def generate(n_vertices: int | None = None, *, slabs: int | None = None,
             seed: int = 0, kind: Kind = "monotone", layout: Layout = "tree",
             door_widths: Sequence[int] = (1, 2), holes: int = 0) -> Union[np.ndarray, Plan]:
    """A seeded random orthogonal polygon as a C-contiguous (n, 2) int64 array (CCW); an office
    plan with holes as a dict of its rings.

    Parameters
    ----------
    n_vertices : int, optional
        The exact vertex count (benchmarks). ``kind="monotone"``: even, >= 6; every interior
        slab boundary changes exactly one chain, so the polygon has n_vertices / 2 - 1 slabs.
        ``"snake"`` and ``"comb"``: a multiple of 4, >= 8. ``"spiral"``: even, >= 8.
        ``"office"``: >= 8, and the plan has about that many vertices; with ``holes=k >= 1``
        exactly: the outer ring and the k holes together have n_vertices vertices, which must
        be even and at least ``4 k + 8 c + e``, c the number of courtyards (below) and
        e = 0, 2, 6, 4 for the layouts "straight", "L", "U", "tree".
    slabs : int, optional
        ``kind="monotone"`` only, instead of ``n_vertices`` (tests): a small polygon of this many
        slabs (>= 1), where either chain or both may change at a boundary and coordinates come
        from a small range.
    seed : int
        The same seed gives the same polygon.
    kind : {"monotone", "snake", "spiral", "comb", "office"}
        ``"monotone"``: x-monotone. ``"snake"``: n_vertices / 4 horizontal corridors joined
        alternately at the right and the left end; a y-monotone path polygon. ``"spiral"``: a
        corridor of width 2 winding outwards in n_vertices / 2 - 1 arms; a path polygon in both
        frames, from 10 vertices neither x- nor y-monotone. ``"comb"``: a vertical spine with
        n_vertices / 4 - 1 horizontal teeth; y-monotone, and from 3 teeth (16 vertices) not a
        path polygon of its vertical decomposition, so it is solved with x and y swapped.
        ``"office"``: a floor plan: corridors with rooms off both sides behind doors
        (orthowatch/_office.py); from one room on, neither monotone nor a path polygon. All
        kinds are vectorised up to 10^7 vertices.
    layout : {"tree", "straight", "L", "U"}
        ``kind="office"`` only: the corridors. "tree": a main corridor with branches up and
        down; "straight": one corridor; "L" and "U": a corridor with one branch flush at the
        right end, or one at each end.
    door_widths : sequence of int
        ``kind="office"`` only: each door's width is drawn from these (positive integers).
    holes : int
        ``kind="office"`` only. 0 (the default): no holes, and the plan is the array described
        above (the same for a seed as before holes existed). k >= 1: exactly k holes, all in
        the floor, pairwise disjoint and at least one unit from each other and from the outer
        ring: c = ceil(k / 50) courtyards (large holes, each inside a cloister, a corridor of
        width 8 looping around it, west of the main corridor), ceil((k - c) / 3) islands
        (rectangles and L-, U- and T-shaped blocks of up to 8 x 6 in the cloisters) and the rest
        pillars (1 x 1 squares in corridors, 1 x 1 or 2 x 2 in rooms). Vectorised: 10^5
        vertices with 10^3 holes take about 10 ms.

    Returns
    -------
    numpy.ndarray or dict
        Without holes: (n, 2) int64, counter-clockwise, without repeated or collinear vertices.
        With ``holes=k >= 1``: ``{"vertices": outer, "holes": [h_1, ..., h_k]}``, the outer ring
        as such an array (counter-clockwise) and each hole as a C-contiguous (m_i, 2) int64
        array, clockwise, also without repeated or collinear vertices: the courtyards first,
        then the islands, then the pillars.

    Raises
    ------
    TypeError
        Not exactly one of ``n_vertices`` and ``slabs`` (``slabs`` only with "monotone");
        ``holes`` with a kind other than "office"; a count that is not an integer.
    ValueError
        A count out of range (with holes: an odd ``n_vertices`` or one below the minimum, or
        ``holes < 0``), or an unknown kind or layout.

    Examples
    --------
    >>> import orthowatch
    >>> p = orthowatch.generate(8, seed=1)
    >>> p.shape, p.dtype.name
    ((8, 2), 'int64')
    >>> orthowatch.solve(orthowatch.generate(12, kind="spiral")).solver  # small: searched
    'optimal::simple_polygon_search'
    >>> orthowatch.solve(orthowatch.generate(40, kind="spiral")).algorithm  # too large for that
    'heuristic'
    >>> plan = orthowatch.generate(400, kind="office", seed=2)
    >>> orthowatch.solve(plan).solver
    'heuristic::joined_route'

    With holes, the vertex count is the total over all rings:

    >>> plan = orthowatch.generate(200, kind="office", holes=4, seed=3)
    >>> outer, holes = plan["vertices"], plan["holes"]
    >>> len(holes), len(outer) + sum(len(h) for h in holes)
    (4, 200)
    >>> [len(h) for h in holes]  # a courtyard, an island, two pillars
    [24, 8, 4, 4]
    >>> holes[2].tolist(), holes[3].tolist()  # clockwise: 1 x 1 in a corridor, 2 x 2 in a room
    ([[44, -31], [44, -30], [45, -30], [45, -31]], [[11, -4], [11, -2], [13, -2], [13, -4]])
    """
    k = _as_count(holes, "holes")
    if kind == "office":
        return _office(n_vertices, slabs, seed, layout, door_widths, k)
    if k:
        raise TypeError(f"holes only with kind='office', not kind={kind!r}")
    if kind in _PATH_KINDS:
        if n_vertices is None or slabs is not None:
            raise TypeError(f"generate(kind={kind!r}) needs n_vertices and no slabs")
        n = _as_count(n_vertices, "n_vertices")
        step = 2 if kind == "spiral" else 4
        if n < 8 or n % step:
            what = "even" if step == 2 else "a multiple of 4"
            raise ValueError(f"n_vertices must be {what} and >= 8 for kind={kind!r}, got {n}")
        rng = np.random.default_rng(_as_count(seed, "seed"))
        return _PATH_KINDS[kind](n, rng)
    if kind != "monotone":
        raise ValueError(
            f"unknown kind {kind!r} (expected 'monotone', 'snake', 'spiral', 'comb' or 'office')"
        )
    if (n_vertices is None) == (slabs is None):
        raise TypeError("generate() needs exactly one of n_vertices or slabs")
    seed = _as_count(seed, "seed")
    rng = np.random.default_rng(seed)
    if n_vertices is not None:
        n = _as_count(n_vertices, "n_vertices")
        if n < 6 or n % 2:
            raise ValueError(f"n_vertices must be an even integer >= 6, got {n}")
        return _benchmark_polygon(n // 2 - 1, rng)
    m = _as_count(slabs, "slabs")
    if m < 1:
        raise ValueError(f"slabs must be >= 1, got {m}")
    return _test_polygon(m, rng)


def _office(n_vertices: object, slabs: object, seed: object, layout: object,
            door_widths: Sequence[int], holes: int) -> Union[np.ndarray, Plan]:
    if n_vertices is None or slabs is not None:
        raise TypeError("generate(kind='office') needs n_vertices and no slabs")
    n = _as_count(n_vertices, "n_vertices")
    if n < 8:
        raise ValueError(f"n_vertices must be >= 8 for kind='office', got {n}")
    if layout not in ("tree", "straight", "L", "U"):
        raise ValueError(f"unknown layout {layout!r} (expected 'tree', 'straight', 'L' or 'U')")
    widths = [_as_count(w, "door width") for w in door_widths]
    if not widths or min(widths) < 1:
        raise ValueError(f"door_widths must be positive integers, got {list(door_widths)!r}")
    if holes < 0:
        raise ValueError(f"holes must be >= 0, got {holes}")
    rng = np.random.default_rng(_as_count(seed, "seed"))
    if holes == 0:
        return office_plan(n, rng, layout, widths)
    least = min_vertices(holes, layout)
    if n % 2 or n < least:
        courtyards = hole_counts(holes)[0]
        raise ValueError(
            f"n_vertices must be even and >= {least} for kind='office' with holes={holes} "
            f"({courtyards} courtyard(s), layout={layout!r}), got {n}")
    return office_plan_with_holes(n, holes, rng, layout, widths)


# --------------------------------------------------------------------------------------------
# n_vertices mode
# --------------------------------------------------------------------------------------------


def _benchmark_polygon(m: int, rng: np.random.Generator) -> np.ndarray:
    """m slabs from a zigzag level sequence w_0 < w_1 > w_2 < ... (vectorised).

    Slab t spans the levels w_t and w_{t+1}, so consecutive slabs share one level and exactly
    one chain changes at each interior boundary: 2m + 2 vertices. Lows (even positions) are
    L_r = 2 A_r + (r % 2) and highs (odd positions) H_r = 2 B_r + (r % 2) with
    B_r = max(A_r, A_{r+1}) + 1 + gap: parity makes consecutive lows (and highs) distinct, and
    every high exceeds both neighbouring lows, so consecutive slabs overlap.
    """
    n_lows = m // 2 + 1  # w_0, w_2, ..., up to w_m
    n_highs = (m + 1) // 2  # w_1, w_3, ...
    steps = rng.integers(-_WALK_STEP, _WALK_STEP + 1, size=n_highs + 1, dtype=np.int8)
    walk = np.cumsum(steps, dtype=np.int64)
    del steps
    parity_low = np.arange(n_lows, dtype=np.int64) % 2
    lows = 2 * walk[:n_lows] + parity_low
    del parity_low
    gaps = rng.integers(0, _HIGH_GAP + 1, size=n_highs, dtype=np.int8)
    highs = np.maximum(walk[:-1], walk[1:]) + 1
    highs += gaps
    del gaps, walk
    highs *= 2
    highs += np.arange(n_highs, dtype=np.int64) % 2
    widths = rng.integers(1, _MAX_WIDTH + 1, size=m, dtype=np.int8)
    x = np.zeros(m + 1, dtype=np.int64)
    np.cumsum(widths, out=x[1:])
    del widths
    return _zigzag_vertices(x, lows, highs)


def _zigzag_vertices(x: np.ndarray, lows: np.ndarray, highs: np.ndarray) -> np.ndarray:
    """Vertices of the zigzag polygon: each level is one horizontal edge (two vertices).

    Low r = w_{2r} spans slabs 2r-1 and 2r, i.e. x_{2r-1}..x_{2r+1} (clamped to x_0..x_m);
    high r = w_{2r+1} spans x_{2r}..x_{2r+2}. The lower chain runs left to right, the upper
    chain right to left, which makes the polygon counter-clockwise.
    """
    m = len(x) - 1
    n_lows, n_highs = len(lows), len(highs)
    out = np.empty((2 * (n_lows + n_highs), 2), dtype=np.int64)
    lower = out[: 2 * n_lows]
    r2 = np.arange(0, 2 * n_lows, 2, dtype=np.int64)  # 2r
    lower[0::2, 0] = x[np.maximum(r2 - 1, 0)]
    lower[1::2, 0] = x[np.minimum(r2 + 1, m)]
    lower[0::2, 1] = lows
    lower[1::2, 1] = lows
    upper = out[2 * n_lows:]
    r2 = np.arange(2 * (n_highs - 1), -1, -2, dtype=np.int64)  # 2r, r descending
    upper[0::2, 0] = x[np.minimum(r2 + 2, m)]
    upper[1::2, 0] = x[r2]
    upper[0::2, 1] = highs[::-1]
    upper[1::2, 1] = highs[::-1]
    return out


# --------------------------------------------------------------------------------------------
# slabs mode
# --------------------------------------------------------------------------------------------


def _next_interval(lo: int, hi: int, top: int, rng: np.random.Generator) -> Tuple[int, int]:
    """The next slab's (lo, hi) in 0..top: lo < hi, positive overlap, lo or hi changed.

    Which chain changes is drawn per boundary (lower, upper or both); a new value is either a
    small step from the old one or uniform over the range, so equal heights, staircases,
    funnels and peaks are all common.
    """
    while True:
        which = rng.integers(0, 3)  # 0: lower chain, 1: upper chain, 2: both
        new_lo = lo if which == 1 else _new_level(lo, top, rng)
        new_hi = hi if which == 0 else _new_level(hi, top, rng)
        changed = (which == 1 or new_lo != lo) and (which == 0 or new_hi != hi)
        if changed and new_lo < new_hi and min(hi, new_hi) > max(lo, new_lo):
            return new_lo, new_hi


def _new_level(old: int, top: int, rng: np.random.Generator) -> int:
    if rng.random() < 0.5:
        return int(np.clip(old + rng.choice((-2, -1, 1, 2)), 0, top))
    return int(rng.integers(0, top + 1))


def _test_polygon(m: int, rng: np.random.Generator) -> np.ndarray:
    """A small polygon with m slabs, built slab by slab."""
    top = int(rng.integers(2, 9))  # small coordinate range: many equal heights
    lo = int(rng.integers(0, top))
    hi = int(rng.integers(lo + 1, top + 1))
    los, his = [lo], [hi]
    for _ in range(m - 1):
        lo, hi = _next_interval(lo, hi, top, rng)
        los.append(lo)
        his.append(hi)
    widths = rng.integers(1, 4, size=m)
    x = [int(v) for v in np.concatenate(([0], np.cumsum(widths))) + int(rng.integers(-3, 4))]
    shift = int(rng.integers(-3, 4))
    return _slab_vertices(x, [v + shift for v in los], [v + shift for v in his])


def _slab_vertices(x: List[int], lo: List[int], hi: List[int]) -> np.ndarray:
    """CCW vertices of the polygon with slabs [x_t, x_{t+1}] x [lo_t, hi_t]."""
    m = len(lo)
    points = [(x[0], lo[0])]
    for t in range(1, m):  # lower chain, left to right: a vertical edge where lo changes
        if lo[t] != lo[t - 1]:
            points += [(x[t], lo[t - 1]), (x[t], lo[t])]
    points += [(x[m], lo[m - 1]), (x[m], hi[m - 1])]
    for t in range(m - 1, 0, -1):  # upper chain, right to left
        if hi[t] != hi[t - 1]:
            points += [(x[t], hi[t]), (x[t], hi[t - 1])]
    points.append((x[0], hi[0]))
    return np.ascontiguousarray(np.array(points, dtype=np.int64))


# --------------------------------------------------------------------------------------------
# kind="snake"
# --------------------------------------------------------------------------------------------


def _snake_polygon(rows: int, rng: np.random.Generator) -> np.ndarray:
    """Corridors [0, W] x [b_r, t_r], r = 0..rows-1, joined by connector r between rows r and
    r + 1: on the right (x in [W - c_r, W]) for even r, on the left ([0, c_r]) for odd r.
    Coordinates stay below 2**53 up to 10^15 rows.

    Counter-clockwise: the right side going up is straight across a right connector and has a
    notch (W, t_r), (c_r, t_r), (c_r, b_{r+1}), (W, b_{r+1}) at each left connector; the top edge;
    the left side going down, with the mirror notch at each right connector; the bottom edge.
    That is 4 * rows vertices.
    """
    width = int(rng.integers(3, 12))
    heights = rng.integers(1, 4, size=rows)
    gaps = rng.integers(1, 3, size=max(rows - 1, 0))
    bottom = np.concatenate(([0], np.cumsum(heights[:-1] + gaps)))
    top = bottom + heights
    # 1 <= c_r <= (W - 1) / 2: a left and a right connector never share a column, so no column
    # runs through more than two corridors and the dual graph stays a path.
    conn = rng.integers(1, (width - 1) // 2 + 1, size=max(rows - 1, 0))
    odd = np.arange(1, rows - 1, 2)   # left connectors: notches on the right side
    even = np.arange(0, rows - 1, 2)  # right connectors: notches on the left side
    w = np.full(len(odd), width)
    right_notches = np.stack([
        np.stack([w, top[odd]], 1), np.stack([conn[odd], top[odd]], 1),
        np.stack([conn[odd], bottom[odd + 1]], 1), np.stack([w, bottom[odd + 1]], 1)], 1)
    z = np.zeros(len(even), dtype=np.int64)
    left_notches = np.stack([
        np.stack([z, bottom[even + 1]], 1), np.stack([width - conn[even], bottom[even + 1]], 1),
        np.stack([width - conn[even], top[even]], 1), np.stack([z, top[even]], 1)], 1)[::-1]
    ring = np.concatenate([
        [[width, 0]], right_notches.reshape(-1, 2), [[width, top[-1]], [0, top[-1]]],
        left_notches.reshape(-1, 2), [[0, 0]]]).astype(np.int64)
    return np.ascontiguousarray(ring)


# --------------------------------------------------------------------------------------------
# kind="spiral"
# --------------------------------------------------------------------------------------------

# Unit directions right, up, left, down (a left turn each time) and their left normals.
_DIRECTIONS = np.array([[1, 0], [0, 1], [-1, 0], [0, -1]], dtype=np.int64)
_LEFT_NORMALS = np.array([[0, 1], [-1, 0], [0, -1], [1, 0]], dtype=np.int64)


def _spiral_polygon(n: int, rng: np.random.Generator) -> np.ndarray:
    """A corridor of half-width 1 around the centreline c_0, ..., c_m (m = n / 2 - 1 arms, arm i
    going in direction i mod 4 for l_i). The walls are the centreline offset by +-1 along the left
    normals (the sum of both normals at a corner). Antiparallel arms i and i + 2 are l_{i+1} apart
    and parallel arms i and i + 4 are l_{i+3} - l_{i+1} apart, so l_1 >= 3 and
    l_{i+2} - l_i >= 3 keep a wall of thickness >= 1 between windings: the polygon is simple.
    """
    m = n // 2 - 1
    lengths = np.empty(m, dtype=np.int64)
    lengths[0::2] = int(rng.integers(1, 5)) + np.concatenate(
        ([0], np.cumsum(rng.integers(3, 6, size=(m + 1) // 2 - 1))))
    lengths[1::2] = int(rng.integers(3, 7)) + np.concatenate(
        ([0], np.cumsum(rng.integers(3, 6, size=m // 2 - 1))))
    d = np.arange(m) % 4
    centre = np.concatenate(([[0, 0]], np.cumsum(_DIRECTIONS[d] * lengths[:, None], axis=0)))
    normal_sum = np.empty((m + 1, 2), dtype=np.int64)
    normal_sum[0] = _LEFT_NORMALS[d[0]]
    normal_sum[m] = _LEFT_NORMALS[d[-1]]
    normal_sum[1:m] = _LEFT_NORMALS[d[:-1]] + _LEFT_NORMALS[d[1:]]
    left, right = centre + normal_sum, centre - normal_sum
    ring = np.concatenate([right, left[::-1]])  # the right wall forwards keeps P on the left: CCW
    return np.ascontiguousarray(ring)


# --------------------------------------------------------------------------------------------
# kind="comb"
# --------------------------------------------------------------------------------------------


def _comb_polygon(n: int, rng: np.random.Generator) -> np.ndarray:
    """Spine [0, W] x [0, H] and teeth [W, W + len_i] x [a_i, b_i] with 0 < a_0, b_i < a_{i+1}
    and b_{k-1} < H. Counter-clockwise: (0, 0), (W, 0), the four corners of each tooth going up
    the right side, (W, H), (0, H): 4 k + 4 vertices."""
    k = n // 4 - 1
    width = int(rng.integers(1, 4))
    thick = rng.integers(1, 4, size=k)
    gaps = rng.integers(1, 4, size=k + 1)  # below each tooth, and above the last one
    a = np.cumsum(gaps[:-1] + np.concatenate(([0], thick[:-1])))
    b = a + thick
    height = int(b[-1] + gaps[-1])
    tip = width + rng.integers(1, 21, size=k)
    w = np.full(k, width)
    teeth = np.stack([np.stack([w, a], 1), np.stack([tip, a], 1), np.stack([tip, b], 1),
                      np.stack([w, b], 1)], 1).reshape(-1, 2)
    ring = np.concatenate([[[0, 0], [width, 0]], teeth, [[width, height], [0, height]]])
    return np.ascontiguousarray(ring.astype(np.int64))


_PATH_KINDS = {"snake": lambda n, rng: _snake_polygon(n // 4, rng),
               "spiral": _spiral_polygon, "comb": _comb_polygon}
