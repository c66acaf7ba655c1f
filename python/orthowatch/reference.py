"""Pure-Python reference for ``algorithm="paper"`` (docs/theory/paper-method.md, sections 1-6
and 8).

This module is the *independent reference* the C++ core is tested against. It is written from
the contract in docs/theory/paper-method.md and docs/definitions.md alone, with no code shared with
the core (it never imports ``orthowatch._core``), and it implements the rules literally:
slabs, greedy balanced groups, align heights, the untrimmed path Pi, trimming, and the fixed
variant.

Exactness: every decision compares input values only. Coordinates are kept as the caller's
Python ints / floats (numpy scalars are converted losslessly); polygon coordinates are replaced
by their ranks among the distinct values, which preserves every comparison, and are mapped back
at the end. Lengths are exact :class:`fractions.Fraction` sums. There are no epsilons.

Running time is O(n log n) (sorting the distinct coordinates); everything else is linear.
"""

from __future__ import annotations

import math
from bisect import bisect_left, bisect_right
from collections import defaultdict
from fractions import Fraction
from typing import Any, Dict, List, NamedTuple, Optional, Sequence, Tuple

import numpy as np

__all__ = ["ReferenceRoute", "solve"]

Number = Any  # an exact coordinate value: a Python int or a finite Python float
Point = Tuple[Number, Number]

VISIBILITY_MODELS = ("rect", "axis")
ORIENTATIONS = ("auto", "x", "y")


class _NotXMonotone(ValueError):
    """The polygon is not x-monotone (in the frame being solved)."""

# Edge direction codes; opposite directions differ by 2 (mod 4).
_RIGHT, _UP, _LEFT, _DOWN = 0, 1, 2, 3


class ReferenceRoute(NamedTuple):
    """A route as the reference returns it (normalised per docs/definitions.md)."""

    points: List[Tuple[float, float]]
    bends: int
    length: Fraction


class _Slabs(NamedTuple):
    """The vertical decomposition of section 1 (y-coordinates as ranks into ``y_values``)."""

    x: List[Number]  # x_0 < x_1 < ... < x_m, exact values
    lo: np.ndarray  # lo_t as ranks (int64), t = 0..m-1
    hi: np.ndarray  # hi_t as ranks (int64)
    y_values: List[Number]  # rank -> exact y value


class _Group(NamedTuple):
    """A balanced group of section 2: slabs first..last, corridor [low, high] (y ranks)."""

    first: int
    last: int
    low: int  # m_g
    high: int  # M_g


# --------------------------------------------------------------------------------------------
# Input reading
# --------------------------------------------------------------------------------------------


def _coordinate(value: Any, where: str) -> Number:
    """One coordinate as an exact Python int or finite float (numpy scalars convert exactly)."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{where}: coordinate {value!r} is a boolean, not a number")
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)) and np.finfo(type(value)).bits <= 64:
        as_float = float(value)  # exact for float16/32/64
        if not math.isfinite(as_float):
            raise ValueError(f"{where}: coordinate {value!r} is not finite")
        return as_float
    raise ValueError(f"{where}: coordinate {value!r} is not an int or a float")


def _read_vertices(vertices: Any) -> Tuple[List[Number], List[Number]]:
    """The x values and y values of the input vertices, in input order."""
    if isinstance(vertices, np.ndarray):
        if vertices.ndim != 2 or vertices.shape[1] != 2:
            raise ValueError(f"vertices must have shape (n, 2), got {vertices.shape}")
        kind, size = vertices.dtype.kind, vertices.dtype.itemsize
        if kind in "iu" or (kind == "f" and size <= 8):
            if kind == "f" and not np.isfinite(vertices).all():
                bad = int(np.flatnonzero(~np.isfinite(vertices).all(axis=1))[0])
                raise ValueError(f"vertex {bad}: coordinate is not finite")
            # tolist() yields Python ints / floats with exactly the stored values.
            return vertices[:, 0].tolist(), vertices[:, 1].tolist()
        vertices = vertices.tolist()  # object arrays etc.: checked value by value below
    xs: List[Number] = []
    ys: List[Number] = []
    for index, point in enumerate(vertices):
        try:
            x, y = point
        except (TypeError, ValueError):
            raise ValueError(f"vertex {index} is not an (x, y) pair: {point!r}") from None
        xs.append(_coordinate(x, f"vertex {index}"))
        ys.append(_coordinate(y, f"vertex {index}"))
    return xs, ys


def _ranks(values: List[Number]) -> Tuple[np.ndarray, List[Number]]:
    """Ranks of values among their distinct sorted values, and those distinct values.

    Python compares ints and floats exactly, so the ranks preserve every comparison.
    """
    distinct = sorted(set(values))
    rank_of = {value: rank for rank, value in enumerate(distinct)}
    ranks = np.fromiter(map(rank_of.__getitem__, values), dtype=np.int64, count=len(values))
    return ranks, distinct


# --------------------------------------------------------------------------------------------
# Section 1: normalisation and slabs
# --------------------------------------------------------------------------------------------


def _edge_codes(x: np.ndarray, y: np.ndarray, index: np.ndarray) -> np.ndarray:
    """Direction code of each edge v_i -> v_{i+1}; raises if an edge is not axis-parallel."""
    dx = np.sign(np.roll(x, -1) - x)
    dy = np.sign(np.roll(y, -1) - y)
    diagonal = (dx != 0) & (dy != 0)
    if diagonal.any():
        bad = int(index[np.flatnonzero(diagonal)[0]])
        raise ValueError(f"vertex {bad}: the edge leaving it is not axis-parallel")
    return np.where(dx > 0, _RIGHT, np.where(dx < 0, _LEFT, np.where(dy > 0, _UP, _DOWN)))


def _normalise_polygon(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Input indices of the vertices that survive normalisation (docs/definitions.md).

    Removes repeated consecutive vertices (cyclically, so a closing vertex equal to the first
    goes too) and collinear middle vertices; a zero-width spike is an error.
    """
    index = np.arange(len(x))
    repeated = (x == np.roll(x, -1)) & (y == np.roll(y, -1))
    index = index[~repeated]
    if len(index) < 4:
        raise ValueError(f"a polygon needs at least 4 distinct vertices, got {len(index)}")
    codes = _edge_codes(x[index], y[index], index)
    incoming = np.roll(codes, 1)  # the edge entering vertex i
    spike = (codes - incoming) % 4 == 2
    if spike.any():
        bad = int(index[np.flatnonzero(spike)[0]])
        raise ValueError(f"vertex {bad}: the boundary turns back on itself (zero-width spike)")
    # One pass suffices: merging two same-direction edges keeps that direction, so no other
    # vertex changes status.
    index = index[codes != incoming]
    if len(index) < 4:
        raise ValueError("the polygon is degenerate after removing collinear vertices")
    return np.asarray(index)


def _chain_heights(starts: np.ndarray, ends: np.ndarray, heights: np.ndarray, m: int) -> np.ndarray:
    """Per-slab height of one boundary chain given its horizontal edges as slab ranges."""
    order = np.argsort(starts, kind="stable")
    starts, ends, heights = starts[order], ends[order], heights[order]
    if starts[0] != 0 or ends[-1] != m or (starts[1:] != ends[:-1]).any():
        raise _NotXMonotone("the polygon is not x-monotone")
    return np.repeat(heights, ends - starts)


def _slabs(x_ranks: np.ndarray, y_ranks: np.ndarray, x_values: List[Number],
           y_values: List[Number]) -> _Slabs:
    """Section 1: the slabs of the normalised polygon given by rank arrays (input order)."""
    codes = _edge_codes(x_ranks, y_ranks, np.arange(len(x_ranks)))
    horizontal = (codes == _RIGHT) | (codes == _LEFT)
    # An x-monotone boundary runs right along one chain and left along the other: the
    # horizontal edges change direction exactly twice around the cycle.
    h_codes = codes[horizontal]
    if int(np.count_nonzero(h_codes != np.roll(h_codes, 1))) != 2:
        raise _NotXMonotone("the polygon is not x-monotone")
    distinct_x = np.unique(x_ranks)
    m = len(distinct_x) - 1
    a = np.searchsorted(distinct_x, x_ranks[horizontal])
    b = np.searchsorted(distinct_x, np.roll(x_ranks, -1)[horizontal])
    heights = y_ranks[horizontal]
    right = h_codes == _RIGHT
    chain_right = _chain_heights(a[right], b[right], heights[right], m)
    chain_left = _chain_heights(b[~right], a[~right], heights[~right], m)
    # Either orientation: the chain below is the lower one (chains of a simple polygon never
    # cross, so slab 0 decides).
    if chain_right[0] < chain_left[0]:
        lo, hi = chain_right, chain_left
    else:
        lo, hi = chain_left, chain_right
    if not (lo < hi).all():
        raise ValueError("the polygon is not simple (its boundary chains meet)")
    if m > 1 and not (np.minimum(hi[:-1], hi[1:]) > np.maximum(lo[:-1], lo[1:])).all():
        raise ValueError("the polygon is not simple (its boundary chains meet)")
    return _Slabs([x_values[r] for r in distinct_x.tolist()], lo, hi, y_values)


def _read_slabs(vertices: Any) -> _Slabs:
    xs, ys = _read_vertices(vertices)
    if len(xs) < 4:
        raise ValueError(f"a polygon needs at least 4 vertices, got {len(xs)}")
    x_ranks, x_values = _ranks(xs)
    y_ranks, y_values = _ranks(ys)
    keep = _normalise_polygon(x_ranks, y_ranks)
    return _slabs(x_ranks[keep], y_ranks[keep], x_values, y_values)


# --------------------------------------------------------------------------------------------
# Sections 2-4: balanced groups, align heights, the path Pi
# --------------------------------------------------------------------------------------------


def _balanced_groups(lo: List[int], hi: List[int]) -> List[_Group]:
    """Section 2: greedy left-to-right groups; closed intervals, touching counts as meeting."""
    groups: List[_Group] = []
    first, low, high = 0, lo[0], hi[0]
    for t in range(1, len(lo)):
        if hi[t] < low or lo[t] > high:
            groups.append(_Group(first, t - 1, low, high))
            first, low, high = t, lo[t], hi[t]
        else:
            low = max(low, lo[t])
            high = min(high, hi[t])
    groups.append(_Group(first, len(lo) - 1, low, high))
    return groups


def _align_heights(groups: List[_Group]) -> List[int]:
    """Section 3 (Algorithm 3): y_g as a y rank for each group."""
    k = len(groups)
    M = [g.high for g in groups]
    if k == 1:
        return [M[0]]  # the paper leaves k = 1 open; the contract takes the top
    heights = [groups[0].high if M[0] < M[1] else groups[0].low]
    for g in range(1, k - 1):
        peak = M[g - 1] < M[g] and M[g] > M[g + 1]
        heights.append(groups[g].low if peak else groups[g].high)
    heights.append(groups[-1].high if M[-1] < M[-2] else groups[-1].low)
    return heights


class _Path:
    """The untrimmed path Pi of section 4, with positions along it.

    The position of a point of Pi is compared through ``key``: (x, 0) in a column where Pi has
    a single point, and (x, sign * y) on a connector, where sign is +1 if Pi climbs there and
    -1 if it descends, so that the key grows with the distance travelled along the connector.
    """

    def __init__(self, slabs: _Slabs, groups: List[_Group], heights: List[int]) -> None:
        x, yv = slabs.x, slabs.y_values
        self.starts = [g.first for g in groups]  # first slab of each group, increasing
        self.x_start = [x[g.first] for g in groups]
        self.x_end = [x[g.last + 1] for g in groups]
        self.y = [yv[h] for h in heights]
        self.points: List[Point] = []
        for xs, xe, yg in zip(self.x_start, self.x_end, self.y):
            self.points += [(xs, yg), (xe, yg)]
        # Connector g joins group g and g+1 at x = X_g^end.
        self.connector_of: Dict[Number, int] = {
            self.x_end[g]: g for g in range(len(groups) - 1)
        }
        self.keys = [self.key(p) for p in self.points]

    def key(self, point: Point) -> Tuple[Number, Number]:
        px, py = point
        g = self.connector_of.get(px)
        if g is None:
            return (px, 0)
        return (px, py if self.y[g + 1] > self.y[g] else -py)

    def between(self, start: Point, stop: Point) -> List[Point]:
        """Vertices of Pi strictly between two of its points, in travel order start -> stop."""
        k1, k2 = self.key(start), self.key(stop)
        if k1 <= k2:
            return self.points[bisect_right(self.keys, k1):bisect_left(self.keys, k2)]
        return self.points[bisect_right(self.keys, k2):bisect_left(self.keys, k1)][::-1]

    def walk(self, start: Point, stop: Point) -> List[Point]:
        """start, the vertices of Pi strictly between, stop."""
        return [start] + self.between(start, stop) + [stop]


# --------------------------------------------------------------------------------------------
# Section 5: trimming
# --------------------------------------------------------------------------------------------


def _left_cut_slab(lo: np.ndarray, hi: np.ndarray) -> int:
    """i = smallest t with t = m-1, or hi_t >= hi_{t+1}, or lo_t <= lo_{t+1}."""
    stop = (hi[:-1] >= hi[1:]) | (lo[:-1] <= lo[1:])
    hits = np.flatnonzero(stop)
    return int(hits[0]) if hits.size else len(lo) - 1


def _right_cut_slab(lo: np.ndarray, hi: np.ndarray) -> int:
    """j = largest t with t = 0, or hi_t >= hi_{t-1}, or lo_t <= lo_{t-1}."""
    stop = (hi[1:] >= hi[:-1]) | (lo[1:] <= lo[:-1])  # entry t-1 tests slab t
    hits = np.flatnonzero(stop)
    return int(hits[-1]) + 1 if hits.size else 0


def _float_route(slabs: _Slabs, path: _Path, visibility: str) -> List[Point]:
    """Section 5: T, the float route, before normalisation."""
    if visibility == "axis":
        return list(path.points)
    a = slabs.x[_left_cut_slab(slabs.lo, slabs.hi) + 1]
    b = slabs.x[_right_cut_slab(slabs.lo, slabs.hi)]
    y_first, y_last = path.y[0], path.y[-1]
    if len(path.y) == 1:
        if a <= b:
            return [(a, y_first), (b, y_first)]
        return [(b, y_first)]
    if not a <= path.x_end[0]:  # holds for every valid polygon (see paper-notes.md)
        raise AssertionError("left cut beyond the first group")
    b_prime = max(b, path.x_start[-1])
    return path.walk((a, y_first), (b_prime, y_last))


# --------------------------------------------------------------------------------------------
# Section 6: the fixed variant
# --------------------------------------------------------------------------------------------


def _read_start(start: Any) -> Point:
    try:
        sx, sy = start
    except (TypeError, ValueError):
        raise ValueError(f"start must be a point (x, y), got {start!r}") from None
    return _coordinate(sx, "start"), _coordinate(sy, "start")


def _on_boundary(slabs: _Slabs, s: Point) -> bool:
    """Whether s lies on the boundary of P (exact comparisons)."""
    sx, sy = s
    x, yv = slabs.x, slabs.y_values
    m = len(x) - 1
    if sx < x[0] or sx > x[m]:
        return False
    t = bisect_left(x, sx)
    if x[t] != sx:  # strictly inside slab t-1: the boundary there is its two horizontal edges
        return bool(sy == yv[slabs.lo[t - 1]] or sy == yv[slabs.hi[t - 1]])
    if t == 0 or t == m:  # the leftmost / rightmost vertical edge
        end_slab = 0 if t == 0 else m - 1
        return bool(yv[slabs.lo[end_slab]] <= sy <= yv[slabs.hi[end_slab]])
    # Interior vertex column: the vertical edges of the two chains (possibly single points).
    for chain in (slabs.lo, slabs.hi):
        y1, y2 = yv[chain[t - 1]], yv[chain[t]]
        if min(y1, y2) <= sy <= max(y1, y2):
            return True
    return False


def _attach_point(slabs: _Slabs, path: _Path, s: Point) -> Point:
    """Section 6.1: the point of Pi in the column x = s.x closest to s."""
    sx, sy = s
    g = path.connector_of.get(sx)
    if g is not None:  # s.x = X_g^end with g < k: the column of Pi is the connector
        low, high = sorted((path.y[g], path.y[g + 1]))
        return (sx, min(max(sy, low), high))
    # Otherwise s.x is inside one group's x-range (or at x_0 / x_m): find that group.
    t = min(bisect_right(slabs.x, sx) - 1, len(slabs.x) - 2)  # slab containing s.x
    g = bisect_right(path.starts, t) - 1
    return (sx, path.y[g])


def _fixed_route(path: _Path, float_route: List[Point], s: Point, p: Point) -> List[Point]:
    """Section 6.2: the fixed-variant route, normalised."""
    A, B = float_route[0], float_route[-1]
    kp, ka, kb = path.key(p), path.key(A), path.key(B)
    if kp <= ka:
        return _normalise_route([s] + path.walk(p, B))
    if kp >= kb:
        return _normalise_route([s] + path.walk(p, A))
    # Strictly between A and B: (i) U-turn at A, (ii) U-turn at B.
    first = _normalise_route([s] + path.walk(p, A) + path.between(A, B) + [B])
    second = _normalise_route([s] + path.walk(p, B) + path.between(B, A) + [A])
    if (_bends(second), _exact_length(second)) < (_bends(first), _exact_length(first)):
        return second
    return first


# --------------------------------------------------------------------------------------------
# Routes: normalisation, bends, exact length
# --------------------------------------------------------------------------------------------


def _direction(p: Point, q: Point) -> Tuple[int, int]:
    return ((q[0] > p[0]) - (q[0] < p[0]), (q[1] > p[1]) - (q[1] < p[1]))


def _normalise_route(points: Sequence[Point]) -> List[Point]:
    """Drops repeated consecutive points and middle points where the direction continues.

    U-turns are direction changes and stay. Dropping a straight-through point keeps the
    direction of the merged segment, so a single left-to-right pass is enough.
    """
    out: List[Point] = []
    for point in points:
        if out and out[-1] == point:
            continue
        if len(out) >= 2 and _direction(out[-2], out[-1]) == _direction(out[-1], point):
            out[-1] = point
            continue
        out.append(point)
    return out


def _bends(points: Sequence[Point]) -> int:
    return max(len(points) - 2, 0)


def _exact_length(points: Sequence[Point]) -> Fraction:
    """Exact sum of |dx| + |dy| over the segments.

    Values are accumulated as integer numerators per denominator (a power of two for floats),
    which is exact and much faster than summing Fractions one by one.
    """
    numerators: Dict[int, int] = defaultdict(int)
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        for u, v in ((x0, x1), (y0, y1)):
            if u == v:
                continue
            big, small = (u, v) if u > v else (v, u)
            n, d = big.as_integer_ratio()
            numerators[d] += n
            n, d = small.as_integer_ratio()
            numerators[d] -= n
    return sum((Fraction(n, d) for d, n in numerators.items()), Fraction(0))


# --------------------------------------------------------------------------------------------
# Public entry point
# --------------------------------------------------------------------------------------------


def _solve_x_frame(vertices: Any, visibility: str,
                   start: Optional[Sequence[Number]]) -> ReferenceRoute:
    slabs = _read_slabs(vertices)
    groups = _balanced_groups(slabs.lo.tolist(), slabs.hi.tolist())
    path = _Path(slabs, groups, _align_heights(groups))
    route = _float_route(slabs, path, visibility)
    if start is None:
        route = _normalise_route(route)
    else:
        s = _read_start(start)
        if not _on_boundary(slabs, s):
            raise ValueError(f"start {start!r} is not on the boundary of the polygon")
        route = _fixed_route(path, route, s, _attach_point(slabs, path, s))
    points = [(float(px), float(py)) for px, py in route]
    return ReferenceRoute(points, _bends(route), _exact_length(route))


def _swap_vertices(vertices: Any) -> List[Tuple[Any, Any]]:
    xs, ys = _read_vertices(vertices)  # validates the input the same way as the x frame
    return list(zip(ys, xs))


def _solve_y_frame(vertices: Any, visibility: str,
                   start: Optional[Sequence[Number]]) -> ReferenceRoute:
    swapped_start = None if start is None else (start[1], start[0])
    r = _solve_x_frame(_swap_vertices(vertices), visibility, swapped_start)
    return ReferenceRoute([(y, x) for x, y in r.points], r.bends, r.length)


def solve(vertices: Any, *, visibility: str = "rect",
          start: Optional[Sequence[Number]] = None,
          orientation: str = "auto") -> ReferenceRoute:
    """The route of docs/theory/paper-method.md for an x-monotone or y-monotone orthogonal polygon.

    ``vertices`` is a sequence of (x, y) or an (n, 2) array, either orientation; repeated
    consecutive vertices, a closing vertex and collinear middle vertices are removed.
    ``visibility`` is ``"rect"`` or ``"axis"``. ``start`` (fixed variant) is a point on the
    boundary of P. ``orientation`` (section 8): ``"x"`` solves the polygon as given, ``"y"``
    with x and y swapped (the route swapped back), ``"auto"`` both where they apply, keeping
    fewer bends, then the exactly shorter route, then x.  Raises ValueError for unusable input
    (this reference knows monotone polygons only, not other path polygons).
    """
    if visibility not in VISIBILITY_MODELS:
        raise ValueError(f"unknown visibility {visibility!r} (expected one of {VISIBILITY_MODELS})")
    if orientation not in ORIENTATIONS:
        raise ValueError(f"unknown orientation {orientation!r} (expected one of {ORIENTATIONS})")
    if orientation == "x":
        return _solve_x_frame(vertices, visibility, start)
    if orientation == "y":
        return _solve_y_frame(vertices, visibility, start)
    try:
        in_x: Optional[ReferenceRoute] = _solve_x_frame(vertices, visibility, start)
    except _NotXMonotone:
        in_x = None
    try:
        in_y = _solve_y_frame(vertices, visibility, start)
    except _NotXMonotone:
        if in_x is None:
            raise ValueError("the polygon is neither x-monotone nor y-monotone") from None
        return in_x
    if in_x is None or (in_y.bends, in_y.length) < (in_x.bends, in_x.length):
        return in_y
    return in_x
