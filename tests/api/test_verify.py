"""orthowatch.verify on any simple orthogonal polygon: cross-checked with the independent brute
force tests/oracles/brute_coverage.py on random (polygon, route) pairs, every non-covering answer checked
point by point with an exact visibility test written here from docs/definitions.md, hand cases
with worked-out answers, errors and input forms.
"""

from __future__ import annotations

import bisect
import json
import math
import random
import subprocess
import sys
import tempfile
from fractions import Fraction as Fr

import numpy as np
import pytest
import shapely.geometry as sg

import orthowatch
from orthowatch import (
    Coverage,
    InvalidArgumentError,
    InvalidPolygonError,
    InvalidRouteError,
    NotMonotoneError,
    Route,
)

from tests.oracles import brute_coverage
from tests.oracles.polyominoes import (
    cells_of_ring, point_in_polygon, random_polyomino, snake, trace, valid_polyomino)

RECT = [(0, 0), (3, 0), (3, 1), (0, 1)]
U_POLY = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
COMB = [(0, 0), (7, 0), (7, 3), (6, 3), (6, 1), (5, 1), (5, 3), (4, 3), (4, 1), (3, 1),
        (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]  # fmt: skip
# Opening to the right: bottom arm [0,3]x[0,1], bar [0,1]x[0,3], top arm [0,3]x[2,3]. The vertical
# line x = 2 meets it twice, so it is not x-monotone.
C_POLY = [(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (3, 2), (3, 3), (0, 3)]


# ------------------------------------------------------------------------------------------
# Exact, independent point test (docs/definitions.md), and exact areas
# ------------------------------------------------------------------------------------------


def _fr_points(points):
    return [(Fr(x), Fr(y)) for x, y in points]


class PolygonFaces:
    """The closed polygon P on the doubled grid of its own coordinate lines: index 2i is the line
    X[i], index 2i+1 the open interval (X[i], X[i+1]); same in y. Every polygon edge lies on grid
    lines, so each face (open cell, open edge, vertex) is wholly in P or wholly outside; membership
    is decided by exact point-in-polygon at one representative point per face. A closed rectangle
    (possibly degenerate: a segment or a point) lies in P iff every face it meets is in P."""

    def __init__(self, polygon):
        self.ring = _fr_points(polygon)
        self.X = sorted({p[0] for p in self.ring})
        self.Y = sorted({p[1] for p in self.ring})
        U, V = 2 * len(self.X) - 1, 2 * len(self.Y) - 1

        def rep(axis, i):
            return axis[i // 2] if i % 2 == 0 else (axis[i // 2] + axis[i // 2 + 1]) / 2

        outside = np.zeros((U, V), dtype=np.int64)
        for u in range(U):
            for v in range(V):
                outside[u, v] = not point_in_polygon((rep(self.X, u), rep(self.Y, v)), self.ring)
        self.S = np.zeros((U + 1, V + 1), dtype=np.int64)
        self.S[1:, 1:] = outside.cumsum(0).cumsum(1)

    @staticmethod
    def _index(axis, c):
        i = bisect.bisect_left(axis, c)
        if i < len(axis) and axis[i] == c:
            return 2 * i
        return 2 * i - 1  # open interval (axis[i-1], axis[i])

    def contains_box(self, x0, x1, y0, y1):
        X, Y = self.X, self.Y
        if x0 < X[0] or x1 > X[-1] or y0 < Y[0] or y1 > Y[-1]:
            return False
        u0, u1 = self._index(X, x0), self._index(X, x1)
        v0, v1 = self._index(Y, y0), self._index(Y, y1)
        S = self.S
        return S[u1 + 1, v1 + 1] - S[u0, v1 + 1] - S[u1 + 1, v0] + S[u0, v0] == 0

    def contains_point(self, q):
        return point_in_polygon(q, self.ring)


def _clamp(v, lo, hi):
    return lo if v < lo else hi if v > hi else v


def route_boxes(route):
    """Route segments as (x0, x1, y0, y1); a one-point route is one degenerate segment."""
    pts = _fr_points(route)
    if len(pts) == 1:
        pts = pts * 2
    return [(min(a[0], b[0]), max(a[0], b[0]), min(a[1], b[1]), max(a[1], b[1]))
            for a, b in zip(pts, pts[1:])]  # fmt: skip


def sees(faces, boxes, q, visibility):
    """Whether some route point sees q (exact; q a pair of Fractions).

    "rect": for a segment s, clamping q onto s gives the point c of s whose rectangle R(q, c) is
    contained in R(q, p) for every p in s (per coordinate), so s sees q iff R(q, c) lies in P.
    "axis": q sees p in s iff p is on q's column or row and segment qp lies in P. The points of
    s on q's column form an interval in y; the one nearest q (q's y clamped onto it) gives the
    shortest, contained-in-all segment. Same for q's row."""
    qx, qy = q
    for x0, x1, y0, y1 in boxes:
        if visibility == "rect":
            cx, cy = _clamp(qx, x0, x1), _clamp(qy, y0, y1)
            if faces.contains_box(min(qx, cx), max(qx, cx), min(qy, cy), max(qy, cy)):
                return True
        else:
            if x0 <= qx <= x1:
                cy = _clamp(qy, y0, y1)
                if faces.contains_box(qx, qx, min(qy, cy), max(qy, cy)):
                    return True
            if y0 <= qy <= y1:
                cx = _clamp(qx, x0, x1)
                if faces.contains_box(min(qx, cx), max(qx, cx), qy, qy):
                    return True
    return False


def shoelace(ring):
    """The signed area of a ring of Fraction points (closing vertex optional)."""
    if ring[0] == ring[-1]:
        ring = ring[:-1]
    s = Fr(0)
    for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1]):
        s += x0 * y1 - x1 * y0
    return s / 2


def in_piece(q, rings):
    """q strictly inside the piece (outer ring minus holes); q must lie on no ring line."""
    outer, holes = rings[0], rings[1:]
    return point_in_polygon(q, outer) and not any(point_in_polygon(q, h) for h in holes)


def cell_centres(xs, ys):
    xs, ys = sorted(set(xs)), sorted(set(ys))
    return [((a + b) / 2, (c + d) / 2) for a, b in zip(xs, xs[1:]) for c, d in zip(ys, ys[1:])]


# ------------------------------------------------------------------------------------------
# The checks every answer of verify gets
# ------------------------------------------------------------------------------------------


def check_coverage(polygon, route, visibility, cov, rng=None, faces=None, samples=4):
    """Asserts the structure of a Coverage answer; returns it for further use."""
    assert isinstance(cov, Coverage)
    assert cov.visibility == visibility
    assert isinstance(cov.uncovered_area, Fr)
    if cov.covers:
        assert cov.uncovered == []
        assert cov.uncovered_area == 0
        assert cov.witness is None
        return cov
    rng = rng or random.Random(0)
    faces = faces or PolygonFaces(polygon)
    boxes = route_boxes(route)
    assert cov.uncovered_area > 0
    assert cov.uncovered, "not covered but no uncovered piece"
    P = sg.Polygon([tuple(map(float, p)) for p in polygon])
    exact_total = Fr(0)
    shapes, pieces = [], []
    for piece in cov.uncovered:
        assert piece["type"] == "Polygon"
        rings = []
        for k, ring in enumerate(piece["coordinates"]):
            assert ring[0] == ring[-1] and len(ring) >= 5, ring  # closed, at least a rectangle
            fr = [(Fr(x), Fr(y)) for x, y in ring]
            a = shoelace(fr)
            assert (a > 0) if k == 0 else (a < 0), ("outer ccw, holes cw", k, a)
            exact_total += a
            rings.append(fr[:-1])
        pieces.append(rings)
        s = sg.shape(piece)
        assert s.buffer(0).within(P), f"uncovered piece not within P: {piece}"
        shapes.append(s)
    for i in range(len(shapes)):
        for j in range(i):
            assert shapes[i].buffer(0).relate(shapes[j].buffer(0))[0] != "2", "pieces overlap"
    assert exact_total == cov.uncovered_area
    assert math.isclose(sum(s.area for s in shapes), float(cov.uncovered_area), rel_tol=1e-9)
    assert cov.uncovered_area <= abs(shoelace(_fr_points(polygon)))

    # The witness: a point of P, inside an uncovered piece, seen by no route point.
    w = cov.witness
    assert w is not None and all(isinstance(c, Fr) for c in w)
    assert faces.contains_point(w)
    assert not sees(faces, boxes, w, visibility), f"witness seen: {w}"
    assert any(in_piece(w, rings) for rings in pieces), f"witness in no piece: {w}"

    # Sample points: centres of the open cells of the grid of the piece's own coordinates, refined
    # by the route's and the polygon's coordinate lines. The refinement matters: the seen set may
    # have parts of zero area on route lines (under "axis" a point sees its cross; under "rect" a
    # segment along a wall between two reflex corners), which the regularised pieces ignore; on
    # the open cells of the full grid coverage is constant (the brute force's argument). Cells in a
    # piece are unseen; cells of P outside all pieces are seen.
    rx = [p[0] for p in _fr_points(route)] + [p[0] for p in faces.ring]
    ry = [p[1] for p in _fr_points(route)] + [p[1] for p in faces.ring]
    for rings in pieces:
        xs = [p[0] for r in rings for p in r]
        ys = [p[1] for r in rings for p in r]
        lo_x, hi_x, lo_y, hi_y = min(xs), max(xs), min(ys), max(ys)
        xs += [x for x in rx if lo_x < x < hi_x]
        ys += [y for y in ry if lo_y < y < hi_y]
        inside = [c for c in cell_centres(xs, ys) if in_piece(c, rings)]
        assert inside
        for c in rng.sample(inside, min(samples, len(inside))):
            assert faces.contains_point(c)
            assert not sees(faces, boxes, c, visibility), f"piece point seen: {c}"
    xs = rx + [p[0] for rings in pieces for r in rings for p in r]
    ys = ry + [p[1] for rings in pieces for r in rings for p in r]
    rest = [c for c in cell_centres(xs, ys)
            if faces.contains_point(c) and not any(in_piece(c, r) for r in pieces)]  # fmt: skip
    for c in rng.sample(rest, min(samples, len(rest))):
        assert sees(faces, boxes, c, visibility), f"point outside the pieces unseen: {c}"
    # Last, so that it hides none of the checks above: every piece is a valid (OGC) polygon, as
    # the docstring's "feed them to shapely.geometry.shape" needs (no ring touching itself).
    for piece, s in zip(cov.uncovered, shapes):
        assert s.is_valid, f"uncovered piece is not a valid polygon: {piece}"
    return cov


# ------------------------------------------------------------------------------------------
# Random polygons in "index space" and random routes in it
# ------------------------------------------------------------------------------------------


class GridPolygon:
    """A polygon whose vertices are on the integer grid (unit cells `cells`, ring `ring`), with
    routes on the half-unit lattice: index a stands for a / 2. `fine` is the membership mask of
    the quarter-unit lattice, enough to decide exactly whether a half-unit route lies in P (the
    open pieces between quarter points lie in single faces of the unit grid)."""

    def __init__(self, cells, ring):
        self.cells, self.ring = cells, ring
        self.W = max(i for i, _ in cells) + 1
        self.H = max(j for _, j in cells) + 1
        M = np.zeros((4 * self.W + 1, 4 * self.H + 1), dtype=bool)
        for i, j in cells:
            M[4 * i : 4 * i + 5, 4 * j : 4 * j + 5] = True
        self.M = M
        self.lattice = [(a, b) for a in range(2 * self.W + 1) for b in range(2 * self.H + 1)
                        if M[2 * a, 2 * b]]  # fmt: skip

    def seg_inside(self, p, q):
        (a0, b0), (a1, b1) = p, q
        if a0 != a1 and b0 != b1:
            return False
        lo_a, hi_a = sorted((2 * a0, 2 * a1))
        lo_b, hi_b = sorted((2 * b0, 2 * b1))
        return bool(self.M[lo_a : hi_a + 1, lo_b : hi_b + 1].all())

    def route_inside(self, route):
        return all(self.M[2 * a, 2 * b] for a, b in route) and all(
            self.seg_inside(p, q) for p, q in zip(route, route[1:])
        )

    def reach(self, p, axis):
        """Lattice positions reachable from p along a line (axis 0: horizontal) inside P."""
        out = []
        for d in (1, -1):
            q = p
            while True:
                nq = (q[0] + d, q[1]) if axis == 0 else (q[0], q[1] + d)
                if not (0 <= nq[0] <= 2 * self.W and 0 <= nq[1] <= 2 * self.H):
                    break
                if not self.seg_inside(q, nq):
                    break
                q = nq
                out.append(q)
        return out


def grid_from_ring(ring):
    """Rank-compress an integer/float orthogonal ring onto the integer grid."""
    cells, rr, X, Y = cells_of_ring(ring)
    return GridPolygon(cells, rr), X, Y


def coordinate_map(rng, n, base=None):
    """Strictly increasing float values for indices 0..n (n even; index 2i is grid line i)."""
    kind = rng.random()
    if base is not None and kind < 0.3:  # the polygon's own integers, halves in between
        vals = []
        for i in range(n + 1):
            vals.append(float(base[i // 2]) if i % 2 == 0 else (base[i // 2] + base[i // 2 + 1]) / 2)
    elif kind < 0.45:  # ints and halves
        off = rng.randint(-6, 6)
        vals = [off + i / 2 for i in range(n + 1)]
    else:  # odd fractions, 1024ths, big offsets, as doubles
        v = Fr(rng.randint(-9, 9), rng.choice([1, 2, 3, 7]))
        off = rng.choice([0, 0, 0, 10**6, -(2**33), Fr(1, 3)])
        vals = []
        for _ in range(n + 1):
            vals.append(float(v + off))
            v += Fr(rng.randint(1, 9), rng.choice([1, 2, 3, 7, 1024, 2**20]))
    if rng.random() < 0.3:
        vals = [-v for v in vals]  # strictly decreasing: a reflection
    if not (all(a < b for a, b in zip(vals, vals[1:])) or all(a > b for a, b in zip(vals, vals[1:]))):
        return coordinate_map(rng, n, base)  # a big offset rounded two values together: again
    return vals


def random_walk(rng, g, steps, uturn_bias=0.3):
    route = [rng.choice(g.lattice)]
    last_axis = None
    for _ in range(steps):
        axis = last_axis if (last_axis is not None and rng.random() < uturn_bias) else rng.randint(0, 1)
        targets = g.reach(route[-1], axis)
        if not targets:
            axis = 1 - axis
            targets = g.reach(route[-1], axis)
            if not targets:
                break
        if axis == last_axis:  # go back along the line we came on: a U-turn
            a, b = route[-2], route[-1]
            back = [t for t in targets if (t[axis] - b[axis]) * (b[axis] - a[axis]) < 0]
            targets = back or targets
        route.append(rng.choice(targets))
        last_axis = axis
    if rng.random() < 0.1:
        k = rng.randrange(len(route))
        route.insert(k, route[k])  # a repeated consecutive point
    return route


def boundary_route(rng, g):
    ring = [(2 * a, 2 * b) for a, b in g.ring]
    n = len(ring)
    k = rng.randrange(n)
    length = rng.randint(1, n + 1)
    route = [ring[(k + t) % n] for t in range(length)]
    if rng.random() < 0.4 and len(route) >= 2:  # start in the middle of an edge
        (a0, b0), (a1, b1) = route[0], route[1]
        route[0] = ((a0 + a1) // 2, (b0 + b1) // 2)
    if rng.random() < 0.4 and len(route) >= 2:  # and end in the middle of one
        (a0, b0), (a1, b1) = route[-2], route[-1]
        route[-1] = ((a0 + a1) // 2, (b0 + b1) // 2)
    return route


def _unit_graph(g):
    """Unit-grid lattice points of P (even indices) and their unit-step neighbours inside P."""
    pts = [p for p in g.lattice if p[0] % 2 == 0 and p[1] % 2 == 0]
    adj = {p: [] for p in pts}
    for p in pts:
        for d in ((2, 0), (-2, 0), (0, 2), (0, -2)):
            q = (p[0] + d[0], p[1] + d[1])
            if q in adj and g.seg_inside(p, q):
                adj[p].append(q)
    return adj


def covering_walk(rng, g, edges):
    """A DFS walk with backtracking (U-turns) through every unit lattice point of P (edges=False)
    or along every unit edge inside P (edges=True). The first covers under "rect" (a point q in a
    closed unit cell of P sees its corners within the cell); the second also under "axis" (q sees
    the point below it on the bottom edge of its unit cell)."""
    adj = _unit_graph(g)
    for v in adj.values():
        rng.shuffle(v)
    start = rng.choice(sorted(adj))
    route = [start]
    seen_v, used = {start}, set()
    stack = [(start, iter(adj[start]))]
    while stack:
        v, it = stack[-1]
        nxt = None
        for u in it:
            e = frozenset((u, v))
            if edges and e not in used:
                nxt = u
                break
            if not edges and u not in seen_v:
                nxt = u
                break
        if nxt is None:
            stack.pop()
            if stack:
                route.append(stack[-1][0])
            continue
        used.add(frozenset((v, nxt)))
        route.append(nxt)
        if nxt in seen_v:  # an edge to a visited point: go and come straight back
            route.append(v)
            continue
        seen_v.add(nxt)
        stack.append((nxt, iter(adj[nxt])))
    return route


def leaky_walk(rng, g, steps):
    """Random axis-parallel steps on the lattice that ignore P: mostly routes leaving P (through
    a point outside, or a segment crossing the exterior between two points inside)."""
    route = [rng.choice(g.lattice)]
    for _ in range(steps):
        a, b = route[-1]
        if rng.random() < 0.5:
            route.append((rng.randint(0, 2 * g.W), b))
        else:
            route.append((a, rng.randint(0, 2 * g.H)))
    return route


def truncated(rng, route):
    """A prefix of the route, possibly ending part-way along its last segment."""
    k = rng.randint(1, len(route))
    out = list(route[:k])
    if len(out) >= 2 and rng.random() < 0.5:
        (a0, b0), (a1, b1) = out[-2], out[-1]
        if abs(a1 - a0) + abs(b1 - b0) >= 2:  # axis-parallel: one of the two differences is 0
            out[-1] = (a0 + (a1 - a0) // 2, b0 + (b1 - b0) // 2)
    if rng.random() < 0.3 and len(out) >= 2:
        out = out[rng.randint(1, len(out) - 1) :]  # drop a start too
    return out


def shifted(rng, route):
    d = rng.choice([(1, 0), (-1, 0), (0, 1), (0, -1)])
    return [(a + d[0], b + d[1]) for a, b in route]


def random_polygon_source(rng):
    """(GridPolygon, base x values, base y values or None) from polyominoes, snakes (both maybe
    transposed) or generate()."""
    if rng.random() < 0.7:
        while True:
            cells = random_polyomino(rng) if rng.random() < 0.5 else snake(rng, 16)
            if rng.random() < 0.5:
                cells = {(j, i) for i, j in cells}
            if valid_polyomino(cells):
                break
        lo_i = min(i for i, _ in cells)
        lo_j = min(j for _, j in cells)
        cells = {(i - lo_i, j - lo_j) for i, j in cells}
        return GridPolygon(cells, trace(cells)), None, None
    verts = orthowatch.generate(slabs=rng.randint(1, 6), seed=rng.randrange(10**6))
    g, X, Y = grid_from_ring([tuple(map(int, p)) for p in verts])
    return g, X, Y


# ------------------------------------------------------------------------------------------
# The random cross-check
# ------------------------------------------------------------------------------------------


def test_random_against_brute_force():
    rng = random.Random(20260613)
    stats = {"covered": 0, "not_covered": 0, "outside": 0, "solve_routes": 0, "polygons": 0,
             "not_x_monotone_polygons": 0}
    kinds = {}
    failures = []
    pairs = 0
    # 4000 pairs, and enough polygons that are not x-monotone (about one in eight), within a bound
    while (pairs < 4000 or stats["not_x_monotone_polygons"] < 25) and stats["polygons"] < 400:
        g, X, Y = random_polygon_source(rng)
        stats["polygons"] += 1
        fx = coordinate_map(rng, 2 * g.W, X)
        fy = coordinate_map(rng, 2 * g.H, Y)
        ring = list(g.ring)
        if rng.random() < 0.5:
            ring = ring[::-1]
        s = rng.randrange(len(ring))
        ring = ring[s:] + ring[:s]
        polygon = [(fx[2 * a], fy[2 * b]) for a, b in ring]
        faces = PolygonFaces(polygon)
        inv_x = {v: a for a, v in enumerate(fx)}
        inv_y = {v: b for b, v in enumerate(fy)}

        routes = []  # (kind, route in index space, or route in coordinates)
        for _ in range(2):
            routes.append(("walk", random_walk(rng, g, rng.choice([0, 1, 2, 3, 5, 8, 12]))))
        routes.append(("point", [rng.choice(g.lattice)]))
        routes.append(("leaky", leaky_walk(rng, g, rng.randint(1, 4))))
        routes.append(("boundary", boundary_route(rng, g)))
        full = covering_walk(rng, g, edges=rng.random() < 0.5)
        routes.append(("covering", full))
        routes.append(("covering-truncated", truncated(rng, full)))
        if rng.random() < 0.3:
            routes.append(("covering-shifted", shifted(rng, full)))
        try:
            orthowatch._core.validate(np.array(polygon, dtype=np.float64), True)
        except NotMonotoneError:
            stats["not_x_monotone_polygons"] += 1
        try:  # path polygons that are not x-monotone are solved too
            for vis in ("rect", "axis"):
                r = orthowatch.solve(polygon, visibility=vis, algorithm="paper")
                stats["solve_routes"] += 1
                pts = [(float(x), float(y)) for x, y in r.points]
                if all(x in inv_x and y in inv_y for x, y in pts):
                    idx = [(inv_x[x], inv_y[y]) for x, y in pts]
                    routes.append(("solve-" + vis, idx))
                    routes.append(("solve-truncated", truncated(rng, idx)))
                    routes.append(("solve-shifted", shifted(rng, idx)))
                else:
                    routes.append(("solve-raw", pts))
        except NotMonotoneError:  # neither x-monotone nor a path polygon
            pass

        for kind, route in routes:
            if kind == "solve-raw":
                coords = route
            else:
                if not all(0 <= a <= 2 * g.W and 0 <= b <= 2 * g.H for a, b in route):
                    continue  # shifted off the coordinate map
                coords = [(fx[a], fy[b]) for a, b in route]
            inside = brute_coverage.route_inside(polygon, coords)
            if kind != "solve-raw":
                assert inside == g.route_inside(route), (polygon, coords)
            if not inside:
                stats["outside"] += 1
                for vis in ("rect", "axis"):
                    with pytest.raises(InvalidRouteError):
                        orthowatch.verify(polygon, coords, visibility=vis)
                continue
            for vis in ("rect", "axis"):
                expected = brute_coverage.covers(polygon, coords, vis)
                cov = orthowatch.verify(polygon, coords, visibility=vis)
                if not expected:
                    bw = brute_coverage.uncovered_witness(polygon, coords, vis)
                    assert not sees(faces, route_boxes(coords), bw, vis)  # checks `sees`
                try:
                    assert cov.covers == expected, "verify and the brute force disagree"
                    # its own generator, so that the polygons drawn next do not depend on the
                    # shape of verify's answer (the order of its rings, say)
                    check_coverage(polygon, coords, vis, cov, rng=random.Random(rng.random()),
                                   faces=faces, samples=2)
                except AssertionError as exc:
                    failures.append((str(exc).split(":")[0].splitlines()[0], vis, kind, polygon, coords,
                                     cov.covers, expected))  # fmt: skip
                stats["covered" if expected else "not_covered"] += 1
                if kind == "solve-" + vis:
                    assert expected, ("solve's route does not cover", polygon, coords, vis)
                kinds[(kind, vis, expected)] = kinds.get((kind, vis, expected), 0) + 1
                pairs += 1
    print("verify vs brute force:", stats)
    print("by route kind (kind, visibility, covers): count:", dict(sorted(kinds.items())))
    by_reason = {}
    for f in failures:
        by_reason[(f[0], f[1])] = by_reason.get((f[0], f[1]), 0) + 1
    # Smallest failing cases first: (reason, visibility, route kind, polygon, route, verify, brute).
    smallest = sorted(failures, key=lambda f: (len(f[3]), len(f[4])))[:3]
    assert not failures, (len(failures), by_reason, smallest)
    assert stats["covered"] >= 300 and stats["not_covered"] >= 300, stats
    assert stats["outside"] >= 50 and stats["solve_routes"] >= 100, stats
    assert stats["polygons"] >= 150 and stats["not_x_monotone_polygons"] >= 25, stats


# ------------------------------------------------------------------------------------------
# Hand cases
# ------------------------------------------------------------------------------------------

EPS = 2.0**-40
# Base [0,3]x[0,1] with a thin pocket [1, 1+EPS] x [1, 2] on top (1 + 2^-40 is a double).
POCKET = [(0, 0), (3, 0), (3, 1), (1 + EPS, 1), (1 + EPS, 2), (1, 2), (1, 1), (0, 1)]


def verify_checked(polygon, route, vis, expected_covers, expected_area=None):
    cov = orthowatch.verify(polygon, route, visibility=vis)
    assert cov.covers == expected_covers, cov
    assert brute_coverage.covers(polygon, route, vis) == expected_covers
    check_coverage(polygon, route, vis, cov, samples=6)
    if expected_area is not None:
        assert cov.uncovered_area == expected_area, (cov.uncovered_area, expected_area)
    return cov


def test_thin_pocket_axis():
    # Route up the left side and along y = 1 to x = 1. Base points see (0, qy) along their row;
    # pocket points on x = 1 see (1, 1) along their column; pocket points with x in (1, 1+EPS]
    # and y > 1 see nothing (column misses the route, row [1, 1+EPS] holds no route point): the
    # unseen part is the pocket (up to zero area), EPS x 1 exactly.
    short = [(0, 0), (0, 1), (1, 1)]
    verify_checked(POCKET, short, "axis", False, Fr(EPS))
    # Extended to the pocket's far edge: every column in the pocket reaches the route.
    verify_checked(POCKET, [(0, 0), (0, 1), (1 + EPS, 1)], "axis", True)
    verify_checked(POCKET, [(0, 0), (0, 1), (3, 1)], "axis", True)
    # Leaving exactly the far boundary segment {1+EPS} x (1, 2] unseen is impossible: the seen
    # set is closed (route compact, P closed), so the unseen part of P is relatively open in P
    # and, P being the closure of its interior, has positive area as soon as it is non-empty.
    # The route that stops just short of the far edge leaves the positive sliver
    # (1 + EPS/2, 1 + EPS] x [1, 2] of area EPS / 2.
    cov = verify_checked(POCKET, [(0, 0), (0, 1), (1 + EPS / 2, 1)], "axis", False, Fr(EPS) / 2)
    assert Fr(1 + EPS / 2) < cov.witness[0] < Fr(1 + EPS) and 1 < cov.witness[1] <= 2


def test_thin_pocket_rect():
    # p = (1, 1/2): for a pocket point q the rectangle lies in [1, 1+EPS] x [1/2, 2], in P.
    verify_checked(POCKET, [(0, 0.5), (1, 0.5)], "rect", True)
    verify_checked(POCKET, [(0, 0.5), (1 + EPS, 0.5)], "rect", True)
    # Stopping short at 1 - EPS: the clamp of any pocket point above y = 1 is (1 - EPS, 1/2) and
    # the rectangle contains (1 - EPS, qy), outside P: the pocket above y = 1 is unseen.
    verify_checked(POCKET, [(0, 0.5), (1 - EPS, 0.5)], "rect", False, Fr(EPS))
    # Beyond the pocket, from 1 + 2 EPS: the same for the whole pocket.
    verify_checked(POCKET, [(1 + 2 * EPS, 0.5), (3, 0.5)], "rect", False, Fr(EPS))
    verify_checked(POCKET, [(1 + EPS / 2, 0.5), (3, 0.5)], "rect", True)


def test_comb_u_turn_axis():
    # route-facts.md fact 1: (1,1) -> (0,1) -> (7,1) is the whole line y = 1 across the comb;
    # every column (teeth: [0,3], gaps: [0,1]) contains (x, 1).
    verify_checked(COMB, [(1, 1), (0, 1), (7, 1)], "axis", True)
    # Without the U-turn the first tooth x in [0, 1) sees nothing off y = 1 (its columns miss the
    # route, its rows meet the route only at y = 1): unseen area 1 x 3.
    verify_checked(COMB, [(1, 1), (7, 1)], "axis", False, 3)
    # The reversal stopping short of x = 0 leaves the strip [0, 1/2) x [0, 3] unseen.
    verify_checked(COMB, [(1, 1), (0.5, 1), (7, 1)], "axis", False, Fr(3, 2))


def test_c_polygon_not_monotone():
    # Not x-monotone but a path polygon: solve covers it (the autouse fixture verifies it too).
    for vis in ("rect", "axis"):
        verify_checked(C_POLY, orthowatch.solve(C_POLY, visibility=vis).points.tolist(), vis, True)
    # rect: the bar segment x = 1/2, y in [1, 2]: a bottom-arm point clamps to (1/2, 1) and its
    # rectangle lies in the bottom arm; the top arm likewise; bar points see along their column.
    verify_checked(C_POLY, [(0.5, 1), (0.5, 2)], "rect", True)
    # Starting at y = 1.2: a bottom-arm point with x > 1 needs (x, 1.2), outside: unseen
    # (1, 3] x [0, 1], area 2.
    verify_checked(C_POLY, [(0.5, 1.2), (0.5, 2)], "rect", False, 2)
    # A single point in the bar cannot see the far end of both arms.
    verify_checked(C_POLY, [(0.5, 1.5)], "rect", False)
    # axis: the full-height bar line x = 1/2 meets every row of P.
    verify_checked(C_POLY, [(0.5, 0), (0.5, 3)], "axis", True)
    # Stopping at y = 2.5: rows above miss it, columns of the top arm hold no route point except
    # x = 1/2: unseen [0, 3] x (2.5, 3], area 3/2.
    verify_checked(C_POLY, [(0.5, 0), (0.5, 2.5)], "axis", False, Fr(3, 2))
    # The same route along the boundary x = 0 and the U-turn into the top arm.
    verify_checked(C_POLY, [(0, 0), (0, 3), (0, 2.5)], "axis", True)


SPIRAL_CELLS = ({(i, 0) for i in range(5)} | {(4, j) for j in range(5)} | {(i, 4) for i in range(5)}
                | {(0, 3), (0, 2), (1, 2), (2, 2)})  # fmt: skip


def test_spiral():
    assert valid_polyomino(SPIRAL_CELLS)
    spiral = trace(SPIRAL_CELLS)
    for vis in ("rect", "axis"):  # a path polygon: solve covers it
        verify_checked(spiral, orthowatch.solve(spiral, visibility=vis).points.tolist(), vis, True)
    # Corridor of width 1: bottom row, right column, top row, left column x in [0,1] for
    # y in [2,5], and the inner arm [1,3] x [2,3].
    # rect, the centre line through every corridor cell: a point q of a cell clamps onto the
    # segment through the cell's centre at a point of that cell (a straight cell: the segment
    # crosses it; a corner or end cell: the segments end at its centre), rectangle in the cell.
    centre = [(0.5, 0.5), (4.5, 0.5), (4.5, 4.5), (0.5, 4.5), (0.5, 2.5), (2.5, 2.5)]
    verify_checked(spiral, centre, "rect", True)
    # Cut at (0.5, 3.5): a point of the inner arm with x > 1 clamps to (0.5, 3.5), and the
    # rectangle contains (1.5, 3 + 1/4) in the empty cell (1, 3): unseen (1, 3] x [2, 3].
    verify_checked(spiral, centre[:4] + [(0.5, 3.5)], "rect", False, 2)
    # Under axis the centre line misses the corners of the corridor (e.g. (0.2, 0.2): its column
    # x = 0.2 is [0, 1], its row [0, 5] at y = 0.2 holds no route point).
    cov = verify_checked(spiral, centre, "axis", False)
    assert cov.uncovered_area > 0
    # axis, along the boundary: bottom, right, top, left side, then the inner arm's floor. Each
    # arm's columns (horizontal arms) or rows (vertical arms) reach the route.
    boundary = [(0, 0), (5, 0), (5, 5), (0, 5), (0, 2), (3, 2)]
    verify_checked(spiral, boundary, "axis", True)
    verify_checked(spiral, boundary, "rect", True)
    # Without the last two segments: the inner arm x in (1, 3] (columns [2, 3], rows [0, 3]
    # at y in [2, 3]) holds no route point: unseen area 2.
    verify_checked(spiral, boundary[:4] + [(0, 4)], "axis", False, 2)


def test_uncovered_pieces_touching_at_a_vertex():
    # The 2 x 2 block [1,3] x [0,2] with a left arm [0,1] x [1,2] and a top arm [1,2] x [2,3].
    # From the corner (3, 0) under "rect" the block is seen (a rectangle inside it), the arms are
    # not: a left-arm point q needs the rectangle [qx, 3] x [0, qy], which contains (qx, 0) -- below
    # the arm, outside P; the top arm likewise. The unseen part is the two arms, which touch only
    # at (1, 2): two pieces (or one MultiPolygon), never one ring through (1, 2) twice, which is not
    # a valid polygon for shapely / OGC.
    poly = [(0, 1), (1, 1), (1, 0), (3, 0), (3, 2), (2, 2), (2, 3), (1, 3), (1, 2), (0, 2)]
    cov = verify_checked(poly, [(3, 0)], "rect", False, 2)
    assert sg.shape(cov.__geo_interface__).is_valid


def test_covering_routes_on_hand_polygons():
    verify_checked(U_POLY, [(1, 1), (2, 1)], "rect", True)
    verify_checked(U_POLY, [(1, 1), (2, 1)], "axis", False)
    verify_checked(U_POLY, [(1.5, 1)], "axis", False, 7)  # only a cross: zero area seen
    verify_checked(U_POLY, [(0, 1), (3, 1)], "axis", True)
    verify_checked(RECT, [(2.25, 0.75)], "rect", True)
    verify_checked(RECT, [(2.25, 0.75)], "axis", False, 3)


# ------------------------------------------------------------------------------------------
# Errors
# ------------------------------------------------------------------------------------------


def _route_error(polygon, route, index, vis="rect"):
    with pytest.raises(InvalidRouteError) as info:
        orthowatch.verify(polygon, route, visibility=vis)
    assert isinstance(info.value, ValueError)
    assert info.value.index == index, (info.value.index, str(info.value))
    return info.value


@pytest.mark.parametrize("empty", [[], np.empty((0, 2)), {"type": "LineString", "coordinates": []},
                                   {"route": []}])  # fmt: skip
def test_empty_route(empty):
    # The docstrings of verify and InvalidRouteError: an empty route is an InvalidRouteError.
    _route_error(RECT, empty, None)


def test_invalid_routes():
    _route_error(RECT, [(0, 0), (1, 1)], 1)  # diagonal segment
    _route_error(RECT, [(0, 0), (1, 0), (2, 1)], 2)
    _route_error(RECT, [(5, 5)], 0)  # a point outside P
    _route_error(RECT, [(1, 0.5), (1, 0.75), (4, 0.75)], 2)  # the last point is outside
    _route_error(U_POLY, [(1.5, 2)], 0)  # inside the notch
    # Both end points inside P, the segment crosses the notch (the exterior).
    _route_error(U_POLY, [(0.5, 2), (2.5, 2)], 1)
    _route_error(U_POLY, [(0.5, 1), (0.5, 2), (2.5, 2)], 2, "axis")
    _route_error(COMB, [(1, 1), (0, 1), (7, 1), (7, 2), (0, 2)], 4)
    _route_error(RECT, [(float("nan"), 0.5)], 0)
    _route_error(RECT, [(1, 0.5), (1, float("nan"))], 1)
    _route_error(RECT, [(1, 0.5), (float("inf"), 0.5)], 1)
    for r in ([(0, 0), (3 + 2.0**-52 * 4, 0)], [(3 + 2.0**-51, 0)]):
        assert not brute_coverage.route_inside(RECT, r)
        with pytest.raises(InvalidRouteError):
            orthowatch.verify(RECT, r)


@pytest.mark.parametrize(
    "polygon, defect",
    [
        ([(0, 0), (2, 0), (2, 2), (1, 2), (1, -1), (0, -1)], "self_intersection"),
        ([(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (1, 2), (1, 1), (0, 1)], "self_intersection"),
        ([(0, 0), (3, 0), (3, 1), (4, 1), (3, 1), (0, 1)], "spike"),
        ([(0, 0), (3, 0), (2, 1), (0, 1)], "not_axis_parallel"),
        ([(0, 0), (3, 0), (3, 1)], "too_few_vertices"),
    ],
)
def test_invalid_polygons(polygon, defect):
    with pytest.raises(InvalidPolygonError) as info:
        orthowatch.verify(polygon, [(0, 0)])
    assert info.value.defect == defect
    assert not isinstance(info.value, NotMonotoneError)


def test_unknown_visibility():
    for vis in ("weak", "", None, "RECT"):
        with pytest.raises(InvalidArgumentError):
            orthowatch.verify(RECT, [(1, 0.5)], visibility=vis)


# ------------------------------------------------------------------------------------------
# Input forms
# ------------------------------------------------------------------------------------------


def _closed(verts):
    return [list(p) for p in verts] + [list(verts[0])]


def test_route_input_forms():
    def same(route, expected):
        cov = orthowatch.verify(U_POLY, route)
        assert cov.covers == expected, route
        return cov

    r = orthowatch.solve(U_POLY)
    assert isinstance(r, Route)
    same(r, True)
    same([(1, 1), (2, 1)], True)
    same([[1.0, 1.0], [2.0, 1.0]], True)
    same(np.array([(1, 1), (2, 1)], dtype=np.int64), True)
    same((1.5, 1), False)  # one point (x, y)
    same([(1.5, 1)], False)
    same(sg.LineString([(1, 1), (2, 1)]), True)
    same(sg.Point(1.5, 1), False)
    same({"type": "LineString", "coordinates": [[1, 1], [2, 1]]}, True)
    same({"type": "Point", "coordinates": [1.5, 1]}, False)
    feature = {"type": "Feature", "properties": {}, "geometry": {"type": "LineString",
                                                                 "coordinates": [[1, 1], [2, 1]]}}  # fmt: skip
    same(feature, True)
    same({"route": [[1, 1], [2, 1]]}, True)
    same([(Fr(1), Fr(1)), (Fr(2), Fr(1))], True)
    # A one-point Route object and the same route given as the single point.
    single = orthowatch.solve(RECT)
    assert len(single.points) == 1
    assert orthowatch.verify(RECT, single).covers
    assert orthowatch.verify(RECT, single.__geo_interface__).covers
    with pytest.raises(InvalidArgumentError):
        orthowatch.verify(U_POLY, {"type": "Polygon", "coordinates": [_closed(U_POLY)]})
    with pytest.raises(InvalidArgumentError):
        orthowatch.verify(U_POLY, [(1, 1, 1)])


def test_solve_json_output_as_route(tmp_path):
    # The output of `orthowatch solve --json` is accepted as the route as is.
    for poly, vis in ((U_POLY, "rect"), (U_POLY, "axis"), (COMB, "axis"), (RECT, "rect")):
        path = tmp_path / "p.json"
        path.write_text(json.dumps({"vertices": [list(p) for p in poly]}), encoding="utf-8")
        proc = subprocess.run(
            [sys.executable, "-m", "orthowatch", "solve", "--json", "--visibility", vis, str(path)],
            capture_output=True, text=True, cwd=tempfile.gettempdir(), timeout=120,
        )  # fmt: skip
        assert proc.returncode == 0, proc.stderr
        out = json.loads(proc.stdout)
        cov = orthowatch.verify(poly, out, visibility=vis)
        assert cov.covers == brute_coverage.covers(poly, out["route"], vis)
        assert cov.covers  # solve's route covers these polygons


def test_polygon_input_forms():
    route = [(1, 1), (2, 1)]
    forms = [
        U_POLY,
        U_POLY[::-1],
        U_POLY + [U_POLY[0]],
        np.array(U_POLY, dtype=float),
        {"type": "Polygon", "coordinates": [_closed(U_POLY)]},
        {"type": "Feature", "properties": None,
         "geometry": {"type": "Polygon", "coordinates": [_closed(U_POLY)]}},  # fmt: skip
        {"vertices": U_POLY},
        sg.Polygon(U_POLY),
        sg.Polygon(U_POLY[::-1]),
        [(0, 0), (1.5, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3), (0, 1.5)],
        {"type": "Polygon", "coordinates": [_closed(C_POLY)]},
    ]
    for k, poly in enumerate(forms):
        expected = k < len(forms) - 1  # the C polygon: the notch route is not even in P
        if expected:
            assert orthowatch.verify(poly, route).covers, k
            assert not orthowatch.verify(poly, route, visibility="axis").covers, k
        else:
            with pytest.raises(InvalidRouteError):
                orthowatch.verify(poly, [(2, 1.5)])
    # A pillar in the left arm hides its corner (0, 0) from the whole route (every rectangle
    # from a point of the route to the corner holds the pillar's interior).
    pillared = sg.Polygon(U_POLY, [[(0.2, 0.2), (0.4, 0.2), (0.4, 0.4), (0.2, 0.4)]])
    assert not orthowatch.verify(pillared, route).covers
    with pytest.raises(InvalidPolygonError, match="rings_touch|meets"):
        orthowatch.verify(sg.Polygon(U_POLY, [[(0, 0.2), (0.4, 0.2), (0.4, 0.4), (0, 0.4)]]),
                          route)  # fmt: skip


def test_verify_forces_its_exact_area_in_linear_depth():
    """Issue 23: the uncovered area was a lazy CGAL sum as deep as the region's boundary, and
    forcing it recursed that deep (a segfault at 10^5 vertices). On a thread with a 256 KiB
    stack, 2 * 10^4 vertices (a boundary of about 2 * 10^4 vertices uncovered) must finish, with
    the area exact: P's area minus what the corner sees, the same as with the strips cut
    differently."""
    import threading

    polygon = orthowatch.generate(20_000, seed=1).astype(np.float64)
    out = {}

    def run():
        out["coverage"] = orthowatch.verify(polygon, polygon[:1])
        out["coarse"] = orthowatch._verify.verify(polygon, polygon[:1].copy(), "rect", 1024)

    old = threading.stack_size(256 * 1024)
    try:
        worker = threading.Thread(target=run)
        worker.start()
        worker.join()
    finally:
        threading.stack_size(old)
    coverage = out["coverage"]
    assert not coverage.covers and len(coverage.uncovered) == 1
    assert coverage.uncovered_area == Fr(out["coarse"][2])
    ring = np.asarray(coverage.uncovered[0]["coordinates"][0], dtype=np.float64)
    x, y = ring[:, 0], ring[:, 1]
    assert coverage.uncovered_area == abs(Fr(float(np.dot(x[:-1], y[1:]) -
                                                         np.dot(x[1:], y[:-1])))) / 2


def test_a_route_driven_over_and_over_collapses_before_the_geometry():
    """Issue 23: verify cost about 10 KB and 0.1 ms per route point (a 10^5-point route: 12 s,
    1 GB). Repeated points, collinear runs and U-turns now merge into the route's distinct
    stretches first, so 2 * 10^5 points back and forth cost what the two-point route costs, and
    give its verdict and its uncovered region exactly (the check itself is not timed here:
    bench --verify times it)."""
    u = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    for stretch, covers in (([(0, 0.5), (3, 0.5)], True), ([(0, 0.5), (1.5, 0.5)], False)):
        once = orthowatch.verify(u, stretch)
        pts = np.array(stretch * 100_000, dtype=np.float64)
        pts = np.insert(pts, 1, pts[0], axis=0)  # and a repeated point
        many = orthowatch.verify(u, pts)
        assert many.covers == once.covers == covers
        assert many.uncovered_area == once.uncovered_area
        assert many.uncovered == once.uncovered
        assert orthowatch._core.covers(np.array(u, np.float64), pts, "rect") == covers
