"""Exact brute-force optimal watchman routes (minimum bends, then minimum length), in
orthogonal polygons with or without holes.

Independent of the solver: standard library (``fractions``, ``math``) and numpy only; it never
imports ``orthowatch``.  It reuses the parsing/validation helpers of ``brute_coverage`` (same
test directory) so both brute forces read polygons identically: a ``polygon`` is a sequence of
vertices (no holes) or a mapping ``{"vertices": outer_ring, "holes": [ring, ...]}``, validated
and normalised as described there (every hole strictly inside the outer ring, no two rings
touching; ValueError otherwise).  Definitions follow docs/definitions.md: P is the closed
region (with holes: the closed outer region minus the open hole interiors); ``"rect"``: p sees q
iff the closed axis-parallel rectangle with diagonal pq lies in P; ``"axis"``: p sees q iff pq is
horizontal or vertical and lies in P; a route is an orthogonal polyline in P (a single point is
a route; it may run along a hole's boundary, never through a hole); bends = direction changes, a
U-turn counting as one; a zero-length segment is not a segment.

API
---
``optimum(polygon, visibility="rect", start=None, max_bends=None) -> (bends, length, route)``
    ``bends`` (int) is the minimum number of bends of a route covering P (starting at ``start``
    in the fixed variant), ``length`` (``Fraction``) the minimum length among covering routes
    with that many bends, and ``route`` one such route: a list of ``(Fraction, Fraction)``
    points with no repeated consecutive point and no straight middle point, so
    ``bends == max(len(route) - 2, 0)``.  ``start`` must be a point of P (on the outer ring,
    on a hole's boundary or inside; not in a hole's interior).
    Raises ValueError for a bad polygon / visibility / start, and for ``max_bends`` too small.
``candidate_coordinates(polygon, start=None) -> (xs, ys)``
    The candidate coordinate values (sorted Fractions) used for route vertices.
``route_bends(route)``, ``route_length(route)``
    Bends (U-turn = 1, zero-length segments dropped) and exact length of a point list.

Candidate set
-------------
F_x = the x-values of all rings of the polygon, outer ring and holes (plus the start's x in the
fixed variant); C_x = F_x plus the midpoint of every two consecutive polygon x-values.  Same
for y.  Routes searched: all routes whose vertices lie on C_x x C_y.  Assumption: in the fixed
variant the start's coordinates are candidates (they are added), so the route can begin at the
start exactly.

Why the candidate set loses nothing (both models, both variants)
---------------------------------------------------------------
Let R be any covering route (starting at s in the fixed variant) with b bends and length L.
Its vertex coordinates lie in [min F, max F] since R is in P.  Let t = (t_1 < ... < t_k) be the
distinct x-values of R's vertices that are not in F_x, and likewise for y.  Call Omega the set
of vectors t' in the same *order type* as t relative to F_x (same gap of F_x, same relative
order) -- a product of open simplices {a < t'_i < ... < t'_j < b}, one per gap (a, b) of F_x,
times the same for y -- and R(t') the route with the coordinates t replaced by t'.

1. Invariance on Omega.  For t' in Omega there are increasing piecewise-linear bijections
   h_x, h_y of the reals fixing F_x (resp. F_y) pointwise with h(t) = t'.  H = h_x x h_y maps
   every closed cell of the F-grid onto itself, and P is a union of such cells (every ring
   edge lies on F-grid lines, so each open cell is in int P or misses P, and P, the closure of
   its interior since no two rings touch -- brute_coverage point 1 -- is the union of the closed
   cells of its interior cells; the holes are unions of cells too), so H(P) = P; H
   maps closed axis-parallel rectangles and axis-parallel segments onto such, with
   H(rect(p, q)) = rect(H p, H q).  Hence p sees q iff H p sees H q, in both models, so
   R(t') = H(R) lies in P and its seen set is H(P) = P: it covers.  H keeps the direction of
   every segment (h increasing) and no segment collapses, so R(t') has the same b bends (a
   U-turn stays a U-turn), and it still starts at s because s has coordinates in F.
2. Length is linear on Omega: each segment's length is |t'_i - t'_j| or |t'_i - f| with a sign
   that is constant on Omega.  It extends continuously to the closed polytope cl(Omega), so
   its minimum there is attained at a vertex v, and L(v) <= L(t) = L.  At a vertex every
   t'_i equals an endpoint of its gap of F: R(v) has all coordinates in F.
3. R(v) is still a covering route with at most b bends.  It is the limit of R(t'_n) with
   t'_n -> v inside Omega.  It lies in P (closed).  It covers: for q in P pick p_n in
   R(t'_n) seeing q; a subsequence converges to p in R(v), and rect(p, q) (resp. the
   axis-parallel segment pq) is the limit of sets contained in the closed P, so p sees q.
   Some segments may collapse to length zero; dropping one removes one entry of the sequence
   of segment directions, which cannot increase the number of changes in that sequence
   (if d_{j-1} != d_{j+1} then d_j differs from one of them).  The start s is fixed.
So the minimum number of bends over routes on F x F equals the true minimum b*, and among
b*-bend routes the infimum of the length is attained on F x F (in particular it is a minimum).
C contains F and every candidate route is a route, so searching C x C gives the same optimum:
the midpoints are harmless extras (they give an independent check that nothing between two
polygon coordinates is ever better).

Why U-turns must be searched
----------------------------
A route may reverse on its own line; that is one bend (route-facts.md fact 1).  Step 3 above
produces U-turns (a collapsing segment between two parallel segments turns a zig-zag into a
reversal), so forbidding them breaks the argument, and the optimum really changes: for the comb
(0,0),(7,0),(7,3),(6,3),(6,1),...,(1,1),(1,3),(0,3) under "axis" with start (1,1), the optimum
is (1,1)->(0,1)->(7,1) (1 bend, length 8), while without reversals 2 bends are needed and the
length 8 is only an infimum.

Exact coverage test
-------------------
Take the doubled grid of C (index 2i: the line C[i], 2i+1: the open gap (C[i], C[i+1])).  Faces
in P are found as in brute_coverage (interior cells by the parity of the vertical edges of all
rings, then a 3x3 dilation), exact with holes by its point 1.  For a route with coordinates in
C: (a) it covers P iff every open cell of the C-grid that lies in P is seen: the unseen set is
relatively open in P (the set of pairs (p, q) with p on the compact route and p seeing q is
closed), so if it is not empty it contains an interior point of P (P is the closure of its
interior, also with holes, as no two rings touch) and then points of some open C-cell; (b)
seeing is constant on an open C-cell, because the cell lies in a single face of the (coarser)
doubled grid of polygon + route coordinates, on which brute_coverage's argument shows coverage
is constant -- so testing the cell's centre is exact.
The seen set of a union is the union of seen sets, and every route is a union of closed
*pieces*: candidate points and elementary segments between consecutive candidate values on a
candidate line.  Each piece's seen set (a bitset over the open C-cells in P) is computed once
per polygon with brute_coverage's clamping rule: under "rect" the centre q sees a piece s iff
rect(q, clamp(q, s)) lies in P (every rect(q, p), p in s, contains it), under "axis" iff the
clamped point shares a coordinate with q and the segment between them lies in P; the closed
rectangle meets exactly the faces of its index box, answered by a 2D prefix sum of outside
faces (the open faces inside a hole are outside faces, so a rectangle or segment across a hole
is rejected).  A route covers iff the OR of its pieces' bitsets is the all-cells mask.

Search
------
A route splits into *visits*: maximal runs of segments on one line, which lie in one *chord*
(component of line ∩ P).  Consecutive visits are on perpendicular chords and meet at their
intersection point, a candidate point; each such turn is one bend.  Inside a visit the path on
the line covers an interval [l, r] from its entry point p to its exit point q; its point set,
hence its coverage, is [l, r], and the fewest reversals for it are
[l < min(p, q)] + [r > max(p, q)] (for a free end: 0 if the free end can be an endpoint of the
interval, else 1) with the corresponding minimum length.  So replacing every visit by this
canonical path keeps the coverage and the start and does not increase bends or length:
it suffices to enumerate chord sequences c_0, ..., c_m (consecutive ones perpendicular and
meeting) with one interval per visit, at most two reversals per visit, bends =
m + reversals.  This is done by increasing bends b; within b a depth-first search over chord
sequences and interval *shapes* (which sides a visit extends beyond its entry/exit point),
pruned by (i) the coverage upper bound "cover so far (largest interval of each shape) | seen
sets of all chords reachable within the remaining turns" and (ii) a length lower bound against
the best covering route found; at a leaf the exact intervals are chosen by a small branch and
bound over the per-visit options sorted by length.  Dead states (no covering leaf below) are
memoised.  A float-variant route and its reverse are the same route, so only chord sequences
with c_0 <= c_m are solved exactly.  All lengths are exact integers after scaling the
candidate coordinates by the lcm of their denominators.

Holes
-----
Nothing in the search assumes that P is simply connected.  Chords are the maximal runs of in-P
faces along a candidate line, i.e. the components of line ∩ P; a line through a hole simply has
several chords (each ends on the hole's boundary), and a visit, being a connected piece of route
in P on one line, lies in one of them.  The chord graph (chords meeting at a candidate point)
is built from the points, not from the boundary's order, and the reach sets are breadth-first
searches in it, which are upper bounds whatever its shape.  The chord graph is connected: P is
connected (a closed region minus the open interiors of disjoint closed holes inside it) and the
union of the closed C-cells in P, so the boundaries of these cells, which lie on chords, form a
connected set.  Hence the default ``max_bends`` = 4 * (number of chords) + 8 is never reached: a
depth-first walk of a spanning tree of the chord graph, covering each chord completely on its
first visit (at most 2 reversals) and passing straight on the later ones, has at most 2m - 2
turns and 2m reversals for m chords, and a route through every candidate point sees P (a point
q of P lies in a closed C-cell inside P; under "rect" a corner of the cell sees q, under "axis"
q sees the point below it on the cell's bottom edge).  The start is validated against the faces
in P, so a start inside a hole is a ValueError.
"""

from __future__ import annotations

import math
from collections import OrderedDict, deque
from fractions import Fraction

import numpy as np

from tests.oracles.brute_coverage import _parse_polygon, _points

__all__ = ["optimum", "candidate_coordinates", "route_bends", "route_length"]

_VISIBILITIES = ("rect", "axis")
_INF = float("inf")


# ------------------------------------------------------------------------------- utilities


def route_length(route) -> Fraction:
    pts = _points(route, "route")
    return sum(
        (abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in zip(pts, pts[1:])), Fraction(0)
    )


def _simplify(pts):
    """Drop repeated consecutive points and straight middle points (axis-parallel input)."""
    out = []
    for p in pts:
        if out and out[-1] == p:
            continue
        if len(out) >= 2:
            a, b = out[-2], out[-1]
            d1 = (_sgn(b[0] - a[0]), _sgn(b[1] - a[1]))
            d2 = (_sgn(p[0] - b[0]), _sgn(p[1] - b[1]))
            if d1 == d2:
                out[-1] = p
                continue
        out.append(p)
    return out


def _sgn(v) -> int:
    return (v > 0) - (v < 0)


def route_bends(route) -> int:
    """Direction changes of an axis-parallel polyline; a U-turn is one; zero-length segments
    are dropped first.  Raises ValueError for a diagonal segment."""
    pts = _points(route, "route")
    for a, b in zip(pts, pts[1:]):
        if a[0] != b[0] and a[1] != b[1]:
            raise ValueError(f"diagonal segment {a} -> {b}")
    return max(len(_simplify(pts)) - 2, 0)


def _rings(polygon):
    """The normalised, validated rings of P as a tuple of tuples: outer ring first, then the
    holes (brute_coverage._parse_polygon: same input forms, same checks, same messages)."""
    return tuple(tuple(ring) for ring in _parse_polygon(polygon))


def _xs(rings):
    return [p[0] for ring in rings for p in ring]


def _ys(rings):
    return [p[1] for ring in rings for p in ring]


def _candidates(values, extra, midpoints=True):
    vals = sorted(set(values))
    c = set(vals)
    if midpoints:
        c.update((a + b) / 2 for a, b in zip(vals, vals[1:]))
    if extra is not None:
        c.add(extra)
    return sorted(c)


def candidate_coordinates(polygon, start=None):
    """(C_x, C_y): sorted Fraction candidate values for route vertex coordinates."""
    rings = _rings(polygon)
    s = None if start is None else _points([start], "start")[0]
    return (
        _candidates(_xs(rings), None if s is None else s[0]),
        _candidates(_ys(rings), None if s is None else s[1]),
    )


# --------------------------------------------------------------------------- per-polygon data


class _Instance:
    """Grid, piece bitsets, chords, interval bitsets and reach sets of one (polygon, model,
    candidate set)."""

    def __init__(self, rings, visibility, CX, CY):
        self.CX, self.CY = CX, CY
        nx, ny = len(CX), len(CY)
        U, V = 2 * nx - 1, 2 * ny - 1
        xi = {x: i for i, x in enumerate(CX)}
        yi = {y: j for j, y in enumerate(CY)}

        # Interior cells of the C-grid by parity of the vertical edges of all rings to the left.
        D = np.zeros((nx, ny), dtype=np.int64)
        for ring in rings:
            px = np.array([xi[p[0]] for p in ring], dtype=np.int64)
            py = np.array([yi[p[1]] for p in ring], dtype=np.int64)
            qx, qy = np.roll(px, -1), np.roll(py, -1)
            vert = px == qx
            np.add.at(D, (px[vert], np.minimum(py, qy)[vert]), 1)
            np.add.at(D, (px[vert], np.maximum(py, qy)[vert]), 1)
        cells = (np.cumsum(np.cumsum(D, axis=1), axis=0) & 1)[: nx - 1, : ny - 1].astype(bool)
        F = np.zeros((U + 2, V + 2), dtype=bool)
        F[2:-1:2, 2:-1:2] = cells
        G = F[:-2, :] | F[1:-1, :] | F[2:, :]
        inP = G[:, :-2] | G[:, 1:-1] | G[:, 2:]
        self.inP = inP
        S = np.zeros((U + 1, V + 1), dtype=np.int32)
        S[1:, 1:] = np.cumsum(np.cumsum(~inP, axis=0, dtype=np.int32), axis=1, dtype=np.int32)

        # Open C-cells in P: the bits.
        cu, cv = np.nonzero(inP[1::2, 1::2])
        cu, cv = 2 * cu + 1, 2 * cv + 1
        self.ncells = len(cu)
        self.FULL = (1 << self.ncells) - 1

        # Pieces: points (even, even), closed elementary horizontal / vertical segments.
        pu, pv = np.nonzero(inP)
        kind = (pu % 2) * 2 + (pv % 2)  # 0 point, 2 h-edge centre, 1 v-edge centre, 3 cell
        keep = kind != 3
        pu, pv, kind = pu[keep], pv[keep], kind[keep]
        u0 = np.where(kind == 2, pu - 1, pu)
        u1 = np.where(kind == 2, pu + 1, pu)
        v0 = np.where(kind == 1, pv - 1, pv)
        v1 = np.where(kind == 1, pv + 1, pv)
        seen = self._seen(visibility, S, u0, u1, v0, v1, cu, cv)
        packed = np.packbits(seen, axis=1, bitorder="little")
        bits = {}
        for k in range(len(pu)):
            bits[(int(pu[k]), int(pv[k]))] = int.from_bytes(packed[k].tobytes(), "little")
        self.bits = bits

        # Integer coordinates (scaled by the lcm of the denominators).
        den = 1
        for c in CX + CY:
            den = den * c.denominator // math.gcd(den, c.denominator)
        self.den = den
        IX = [int(c * den) for c in CX]
        IY = [int(c * den) for c in CY]

        # Chords: runs of in-P faces along candidate lines.
        chords = []  # (orientation 'h'/'v', list of (u, v) grid points, list of int coords)
        where = {}  # (u, v, orientation) -> (chord id, index)
        for v in range(0, V, 2):
            u = 0
            while u < U:
                if not inP[u, v]:
                    u += 1
                    continue
                w = u
                while w + 1 < U and inP[w + 1, v]:
                    w += 1
                pts = [(a, v) for a in range(u + u % 2, w + 1, 2)]
                chords.append(("h", pts, [IX[a // 2] for a, _ in pts]))
                u = w + 1
        for u in range(0, U, 2):
            v = 0
            while v < V:
                if not inP[u, v]:
                    v += 1
                    continue
                w = v
                while w + 1 < V and inP[u, w + 1]:
                    w += 1
                pts = [(u, a) for a in range(v + v % 2, w + 1, 2)]
                chords.append(("v", pts, [IY[a // 2] for _, a in pts]))
                v = w + 1
        for cid, (o, pts, _) in enumerate(chords):
            for i, pt in enumerate(pts):
                where[(pt[0], pt[1], o)] = (cid, i)
        self.chords = chords
        self.where = where
        nc = len(chords)

        # Interval bitsets seen_iv[c][i][j] (i <= j) and perpendicular neighbours.
        self.iv = []
        self.coord = []
        self.perp = []
        for o, pts, co in chords:
            n = len(pts)
            rows = []
            for i in range(n):
                row = [0] * n
                acc = bits[pts[i]]
                row[i] = acc
                for j in range(i + 1, n):
                    a = pts[j - 1]
                    mid = (a[0] + 1, a[1]) if o == "h" else (a[0], a[1] + 1)
                    acc |= bits[mid]
                    row[j] = acc
                rows.append(row)
            self.iv.append(rows)
            self.coord.append(co)
            other = "v" if o == "h" else "h"
            nb = []
            for i, pt in enumerate(pts):
                c2, i2 = where[(pt[0], pt[1], other)]
                if len(chords[c2][1]) >= 2:
                    nb.append((i, c2, i2))
            self.perp.append(nb)
        self.full = [self.iv[c][0][-1] for c in range(nc)]

        # reach[c][r]: OR of full seen sets of chords within r turns of c.
        self.reach = []
        self.maxr = 0
        for c in range(nc):
            dist = {c: 0}
            dq = deque([c])
            while dq:
                a = dq.popleft()
                for _, b, _ in self.perp[a]:
                    if b not in dist:
                        dist[b] = dist[a] + 1
                        dq.append(b)
            ecc = max(dist.values())
            layer = [0] * (ecc + 1)
            for b, d in dist.items():
                layer[d] |= self.full[b]
            acc, row = 0, []
            for d in range(ecc + 1):
                acc |= layer[d]
                row.append(acc)
            self.reach.append(row)
            self.maxr = max(self.maxr, ecc)
        for row in self.reach:
            row.extend([row[-1]] * (self.maxr + 1 - len(row)))
        self._opt_cache = {}

    @staticmethod
    def _seen(visibility, S, u0, u1, v0, v1, cu, cv):
        """Bool matrix (pieces x cells): does the closed piece box see the cell centre."""
        U0, U1, V0, V1 = u0[:, None], u1[:, None], v0[:, None], v1[:, None]
        CU, CV = cu[None, :], cv[None, :]
        pu = np.clip(CU, U0, U1)
        pv = np.clip(CV, V0, V1)

        def free(lu, hu, lv, hv):
            return (S[hu + 1, hv + 1] - S[lu, hv + 1] - S[hu + 1, lv] + S[lu, lv]) == 0

        if visibility == "rect":
            return free(np.minimum(CU, pu), np.maximum(CU, pu), np.minimum(CV, pv),
                        np.maximum(CV, pv))
        col = (pu == CU) & free(CU + 0 * pv, CU + 0 * pv, np.minimum(CV, pv), np.maximum(CV, pv))
        row = (pv == CV) & free(np.minimum(CU, pu), np.maximum(CU, pu), CV + 0 * pu, CV + 0 * pu)
        return col | row

    # ----------------------------------------------------------------- visit shapes
    #
    # A visit on chord c is described by (kind, p, q): p = entry index, q = exit index (None if
    # free).  Kinds and their intervals [l, r] (indices along the chord):
    #   "ONLY"  float, single visit: any l <= r, 0 reversals.
    #   "L0"/"R0"/"LR1" with pivot t (the exit of a float first visit, the entry of a last
    #     visit, or the start of a fixed single visit): [l, t] with l < t / [t, r] with r > t
    #     (0 reversals), [l, r] with l < t < r (1 reversal).  "P0": the single point [t, t]
    #     (fixed single visit only).
    #   "H0"/"L1"/"R1"/"LR2" between entry p and exit q, a = min(p, q), z = max(p, q):
    #     [a, z] (a < z), [l, z] (l < a), [a, r] (r > z), [l, r] (l < a, r > z): 0/1/1/2
    #     reversals.

    def maxcov(self, c, kind, p, q):
        iv, n = self.iv[c], len(self.chords[c][1])
        if kind in ("ONLY", "LR1", "LR2"):
            return self.full[c]
        if kind in ("L0", "R0", "P0"):
            t = p if q is None else q
            return iv[0][t] if kind == "L0" else iv[t][n - 1] if kind == "R0" else iv[t][t]
        a, z = (p, q) if p <= q else (q, p)
        return iv[a][z] if kind == "H0" else iv[0][z] if kind == "L1" else iv[a][n - 1]

    def minlen(self, c, kind, p, q):
        x = self.coord[c]
        if kind in ("ONLY", "P0"):
            return 0
        if kind in ("L0", "R0", "LR1"):
            t = p if q is None else q
            if kind == "L0":
                return x[t] - x[t - 1]
            if kind == "R0":
                return x[t + 1] - x[t]
            return x[t + 1] - x[t - 1] + min(x[t] - x[t - 1], x[t + 1] - x[t])
        a, z = (p, q) if p <= q else (q, p)
        if kind == "H0":
            return x[z] - x[a]
        if kind == "L1":
            return x[p] + x[q] - 2 * x[a - 1]
        if kind == "R1":
            return 2 * x[z + 1] - x[p] - x[q]
        l, r = x[a - 1], x[z + 1]
        return r - l + min(x[p] - l + r - x[q], r - x[p] + x[q] - l)

    def options(self, c, kind, p, q):
        """All intervals of a shape as a list of (length, bits, l, r) sorted by length."""
        key = (c, kind, p, q)
        got = self._opt_cache.get(key)
        if got is not None:
            return got
        x, iv, n = self.coord[c], self.iv[c], len(self.coord[c])
        out = []
        if kind == "ONLY":
            out = [(x[r] - x[l], iv[l][r], l, r) for l in range(n) for r in range(l, n)]
        elif kind in ("L0", "R0", "LR1", "P0"):
            t = p if q is None else q
            if kind == "P0":
                out = [(0, iv[t][t], t, t)]
            elif kind == "L0":
                out = [(x[t] - x[l], iv[l][t], l, t) for l in range(t)]
            elif kind == "R0":
                out = [(x[r] - x[t], iv[t][r], t, r) for r in range(t + 1, n)]
            else:
                out = [(x[r] - x[l] + min(x[t] - x[l], x[r] - x[t]), iv[l][r], l, r)
                       for l in range(t) for r in range(t + 1, n)]
        else:
            a, z = (p, q) if p <= q else (q, p)
            xp, xq = x[p], x[q]
            if kind == "H0":
                out = [(x[z] - x[a], iv[a][z], a, z)]
            elif kind == "L1":
                out = [(xp + xq - 2 * x[l], iv[l][z], l, z) for l in range(a)]
            elif kind == "R1":
                out = [(2 * x[r] - xp - xq, iv[a][r], a, r) for r in range(z + 1, n)]
            else:
                out = [(x[r] - x[l] + min(xp - x[l] + x[r] - xq, x[r] - xp + xq - x[l]),
                        iv[l][r], l, r) for l in range(a) for r in range(z + 1, n)]
        out.sort(key=lambda o: o[0])
        self._opt_cache[key] = out
        return out

    # --------------------------------------------------------------------- search

    def route_points(self, chosen):
        """The route (candidate index pairs) of visits with their chosen intervals."""
        route = []
        for (c, kind, p, q), (_, _, l, r) in chosen:
            o, pts, x = self.chords[c]
            route.extend(pts[idx] for idx in _visit_path(x, kind, p, q, l, r))
        return route

    def solve(self, start_pt, max_bends, accept=None):
        """(bends, scaled integer length, visits with intervals) or None. ``accept``, if given,
        is a predicate on the route's index pairs; only routes it accepts are returned."""
        FULL = self.FULL
        reach, perp = self.reach, self.perp
        maxr = self.maxr
        nchord = [len(ch[1]) for ch in self.chords]
        maxcov, minlen = self.maxcov, self.minlen
        fixed = start_pt is not None
        if fixed:
            roots = [self.where[(start_pt[0], start_pt[1], o)] for o in ("h", "v")]
        else:
            roots = [(c, None) for c in range(len(self.chords))]

        for b in range(max_bends + 1):
            best = [_INF, None]
            dead = set()
            visits = []  # stack of (c, kind, p, q)

            def leaf(c_last, kind, p):
                # visits + the final visit: exact intervals by branch and bound.
                allv = visits + [(c_last, kind, p, None)]
                if not fixed and len(allv) > 1 and allv[0][0] > c_last:
                    return  # the reverse chord sequence is solved instead
                opts = [self.options(*v) for v in allv]
                order = sorted(range(len(allv)), key=lambda i: len(opts[i]))
                base_len, base_cov, chosen = 0, 0, [None] * len(allv)
                free = []
                for i in order:
                    if len(opts[i]) == 1:
                        base_len += opts[i][0][0]
                        base_cov |= opts[i][0][1]
                        chosen[i] = opts[i][0]
                    else:
                        free.append(i)
                k = len(free)
                suf_cov = [0] * (k + 1)
                suf_len = [0] * (k + 1)
                for j in range(k - 1, -1, -1):
                    o = opts[free[j]]
                    suf_cov[j] = suf_cov[j + 1] | self.maxcov(*allv[free[j]])
                    suf_len[j] = suf_len[j + 1] + o[0][0]

                def bb(j, ln, cov):
                    if j == k:
                        if cov == FULL and ln < best[0]:
                            found = [(allv[i], chosen[i]) for i in range(len(allv))]
                            if accept is None or accept(self.route_points(found)):
                                best[0] = ln
                                best[1] = found
                        return
                    rest_len = suf_len[j + 1]
                    rest_cov = suf_cov[j + 1]
                    i = free[j]
                    for o in opts[i]:
                        if ln + o[0] + rest_len >= best[0]:
                            break
                        c2 = cov | o[1]
                        if c2 | rest_cov != FULL:
                            continue
                        chosen[i] = o
                        bb(j + 1, ln + o[0], c2)
                    chosen[i] = None

                if base_cov | suf_cov[0] == FULL and base_len + suf_len[0] < best[0]:
                    bb(0, base_len, base_cov)

            def rec(c, p, B, covm, lb):
                """Returns True if some leaf below may cover (so the state is not dead)."""
                r = b - B
                if covm | reach[c][r if r < maxr else maxr] != FULL:
                    return False
                key = (c, p, B, covm)
                if key in dead:
                    return False
                alive = False
                n = nchord[c]
                # -- end here (last visit uses exactly the r remaining reversals)
                if p is None:
                    finals = ("ONLY",) if r == 0 else ()
                elif fixed and not visits:
                    finals = ("P0", "L0", "R0") if r == 0 else ("LR1",) if r == 1 else ()
                else:
                    finals = ("L0", "R0") if r == 0 else ("LR1",) if r == 1 else ()
                for kind in finals:
                    if kind == "L0" and p == 0 or kind == "R0" and p == n - 1:
                        continue
                    if kind == "LR1" and not 0 < p < n - 1:
                        continue
                    if covm | maxcov(c, kind, p, None) != FULL:
                        continue
                    alive = True
                    ml = minlen(c, kind, p, None)
                    if lb + ml < best[0]:
                        leaf(c, kind, p)
                # -- turn onto a perpendicular chord at exit point q
                if r >= 1:
                    for q, c2, q2 in perp[c]:
                        for kind in _KINDS_FREE if p is None else _KINDS_MID:
                            u = _UTURNS[kind]
                            if u + 1 > r:
                                continue
                            if p is None:
                                if kind == "L0" and q == 0 or kind == "R0" and q == n - 1:
                                    continue
                                if kind == "LR1" and not 0 < q < n - 1:
                                    continue
                                t_p, t_q = None, q
                            else:
                                a, z = (p, q) if p <= q else (q, p)
                                if kind == "H0" and a == z or kind in ("L1", "LR2") and a == 0:
                                    continue
                                if kind in ("R1", "LR2") and z == n - 1:
                                    continue
                                t_p, t_q = p, q
                            cm = covm | maxcov(c, kind, t_p, t_q)
                            r2 = r - u - 1
                            if cm | reach[c2][r2 if r2 < maxr else maxr] != FULL:
                                continue
                            ml = lb + minlen(c, kind, t_p, t_q)
                            if ml >= best[0]:
                                alive = True  # cut by length, not proven dead
                                continue
                            visits.append((c, kind, t_p, t_q))
                            if rec(c2, q2, B + u + 1, cm, ml):
                                alive = True
                            visits.pop()
                if not alive:
                    dead.add(key)
                return alive

            for c0, p0 in roots:
                rec(c0, p0, 0, 0, 0)
            if best[1] is not None:
                return b, best[0], best[1]
        return None


_KINDS_FREE = ("L0", "R0", "LR1")
_KINDS_MID = ("H0", "L1", "R1", "LR2")
_UTURNS = {"ONLY": 0, "P0": 0, "L0": 0, "R0": 0, "LR1": 1, "H0": 0, "L1": 1, "R1": 1, "LR2": 2}


def _visit_path(x, kind, p, q, l, r):
    """Canonical index path along a chord for one visit with interval [l, r]."""
    if kind == "ONLY" or kind == "P0":
        return [l] if l == r else [l, r]
    if q is None or p is None:  # pivot shapes
        t = p if q is None else q
        if kind == "L0":
            path = [t, l]
        elif kind == "R0":
            path = [t, r]
        else:  # LR1: from t go to the nearer end first
            path = [t, l, r] if x[t] - x[l] <= x[r] - x[t] else [t, r, l]
        return path if q is None else path[::-1]  # a float first visit ends at t
    if kind == "H0":
        return [p, q]
    if kind == "L1":
        return [p, l, q]
    if kind == "R1":
        return [p, r, q]
    if x[p] - x[l] + x[r] - x[q] <= x[r] - x[p] + x[q] - x[l]:
        return [p, l, r, q]
    return [p, r, l, q]


_CACHE: "OrderedDict[tuple, _Instance]" = OrderedDict()


def _instance(rings, visibility, CX, CY):
    key = (rings, visibility, tuple(CX), tuple(CY))
    inst = _CACHE.get(key)
    if inst is None:
        inst = _Instance(rings, visibility, CX, CY)
        _CACHE[key] = inst
        if len(_CACHE) > 64:
            _CACHE.popitem(last=False)
    else:
        _CACHE.move_to_end(key)
    return inst


def optimum(polygon, visibility: str = "rect", start=None, max_bends=None, *,
            midpoints: bool = True, accept=None):
    """(bends, length, route) of an optimal covering route: minimum bends, then minimum length.

    ``start`` (fixed variant): a point of P (on the boundary or inside) where the route must
    begin; the candidate-set argument holds for any start, since its coordinates are added.
    ``max_bends``: give up (ValueError) if no covering route has at most this many bends; the
    default is a bound that is never reached.  ``midpoints=False`` searches the polygon's own
    coordinates (plus the start's) only; by the argument in the module docstring it gives the
    same bends and length, which the tests check. ``accept``, a predicate on a route (a list of
    points), restricts the search to the routes it accepts; it must not depend on the direction
    of travel in the float variant (a route and its reverse are searched once).
    """
    if visibility not in _VISIBILITIES:
        raise ValueError(f"visibility must be one of {_VISIBILITIES}, not {visibility!r}")
    rings = _rings(polygon)
    s = None if start is None else _points([start], "start")[0]
    CX = _candidates(_xs(rings), None if s is None else s[0], midpoints)
    CY = _candidates(_ys(rings), None if s is None else s[1], midpoints)
    inst = _instance(rings, visibility, CX, CY)
    sp = None
    if s is not None:
        su, sv = 2 * CX.index(s[0]) if s[0] in CX else -1, 2 * CY.index(s[1]) if s[1] in CY else -1
        U, V = inst.inP.shape
        if not (0 <= su < U and 0 <= sv < V) or not inst.inP[su, sv]:
            raise ValueError(f"start {s} is not in the polygon")
        sp = (su, sv)
    if max_bends is None:
        max_bends = 4 * len(inst.chords) + 8

    def points(index_pairs):
        return _simplify([(CX[u // 2], CY[v // 2]) for u, v in index_pairs])

    predicate = None if accept is None else (lambda index_pairs: accept(points(index_pairs)))
    res = inst.solve(sp, max_bends, predicate)
    if res is None:
        raise ValueError(f"no covering route with at most {max_bends} bends")
    b, ln, chosen = res
    route = points(inst.route_points(chosen))
    length = Fraction(ln, inst.den)
    assert route_length(route) == length, (route, length)
    assert max(len(route) - 2, 0) == b, (route, b)
    if s is not None:
        assert route[0] == s
    return b, length, route
