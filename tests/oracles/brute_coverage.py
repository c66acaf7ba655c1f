"""Exact brute-force coverage checker for watchman routes in orthogonal polygons, with or
without holes.

Independent of the solver: uses only the standard library (``fractions``) and numpy, and never
imports ``orthowatch``.  Definitions follow docs/definitions.md, extended to polygons with holes:

* P is an orthogonal polygon, possibly with holes, taken as the *closed* region: the closed
  region bounded by the outer ring minus the open interiors of the holes (so the hole
  boundaries belong to P).
* ``"rect"``: p sees q iff the closed axis-parallel rectangle with diagonal pq lies in P.
* ``"axis"``: p sees q iff pq is horizontal or vertical and the segment pq lies in P.
* A route is an orthogonal polyline inside P (boundary allowed, U-turns allowed, a single point
  is a route); it covers P iff every point of P is seen by some point of the route.  A route
  may run along a hole's boundary but not through a hole.

API
---
``covers(polygon, route, visibility="rect") -> bool``
    True iff the route lies in P and every point of P is seen.  A route that leaves P (for
    example through a hole) or has a diagonal segment gives False.
``uncovered_witness(polygon, route, visibility="rect") -> (Fraction, Fraction) | None``
    A point of P seen by no route point, or None when the route covers P.  Raises ValueError if
    the route is not a valid route in P (leaves P, or has a diagonal segment), since then there
    is nothing meaningful to witness.
``route_inside(polygon, route) -> bool``
    True iff every route point and segment lies in the closed polygon and every segment is
    axis-parallel.

Polygon input
-------------
* A sequence of (x, y) vertices: a simple orthogonal polygon without holes (either
  orientation).
* A mapping ``{"vertices": outer_ring, "holes": [ring, ...]}``: a polygon with holes.  Each ring
  is a sequence of (x, y) vertices, either orientation, no closing repeat needed.  "holes" may be
  omitted or empty (then it is the hole-free polygon ``outer_ring``).  Any other key, a missing
  "vertices" entry or a "holes" entry that is not a sequence of rings is a ValueError.
  Rings are numbered 0 (the outer ring), 1, 2, ... (the holes in the given order).

Coordinates may be ints, floats (finite) or Fractions (anything ``numbers.Real`` except bool);
all are converted exactly with ``fractions.Fraction``.  Malformed arguments (bad visibility
name, empty route, points that are not pairs of finite reals, a polygon that is not as above)
raise ValueError.  Every ring is normalised as in docs/definitions.md: repeated consecutive
vertices (including a closing copy of the first vertex) and collinear middle vertices are
removed; a zero-width spike, a diagonal edge, fewer than 4 vertices or a self-intersection is an
error.  Between rings: every hole must lie strictly inside the outer ring, the holes must be
pairwise disjoint (none inside another), and no hole may touch the outer ring or another hole,
not even at a single point (P would not be simple: a pinch point, or a hole splitting P).  Error
messages name the ring (for a hole-free polygon: "polygon") and a vertex by its index in the
caller's input.

Method and why it is exact
--------------------------
Let X be the sorted distinct x-coordinates of all rings of the polygon and of the route, Y
likewise.  The *doubled grid* indexes the x-axis by 0..2|X|-2: index 2i is the line x = X[i]
and index 2i+1 is the open interval (X[i], X[i+1]); same for y.  An index pair (u, v) is a
*face*: an open cell (both odd), an open edge (one odd) or a vertex (both even).  The faces
partition the bounding box of P and the route.

0. Validation.  Every ring edge is axis-parallel, and two axis-parallel segments intersect iff
   their bounding boxes do, so comparisons of coordinate ranks decide (a) whether a ring is
   simple (only neighbouring edges meet, in their common vertex) and (b) whether two rings'
   boundaries meet at all (any common point, crossing or touching).  When no two ring
   boundaries meet, each hole boundary, a connected set disjoint from the outer boundary, lies
   entirely inside or entirely outside the outer ring, and of two holes each lies entirely
   inside or outside the other (Jordan curve theorem); so "inside" is decided by one vertex
   (exact ray parity on the vertical edges; the vertex is on no other ring).

1. Membership.  Every edge of every ring lies on a grid line, so each face is entirely in the
   interior of P, entirely on its boundary or entirely outside.  Interior cells are the cells
   whose (any) point has an odd number of vertical edges of ALL rings to its left: that number
   is the sum over rings of the crossing counts, and a ring's count is odd iff the point is
   inside that ring; the holes are disjoint and inside the outer ring, so the sum is odd iff
   the point is inside the outer ring and inside no hole, i.e. in the interior of P (a cell
   meets no ring, so its points are nowhere on a boundary).  They are computed with a
   difference array plus two cumulative sums.
   P is the closure of its interior: a point of the outer ring has interior points of the outer
   region arbitrarily close, and the (compact) holes are at positive distance from it because
   no hole touches the outer ring; a point of a hole's boundary likewise has points outside that
   hole arbitrarily close (the boundary of a Jordan region is also the boundary of its exterior),
   which are inside the outer ring and outside the other holes when close enough, as the
   closed holes are pairwise at positive distance and at positive distance from the outer ring.
   (This fails exactly when rings touch, which validation rejects.)  Hence a face is in P iff
   it is an interior cell or incident to one: a face in P is in cl(int P), a small neighbourhood
   of a point of the face meets only faces incident to it, and the interior points of P in it
   lie in interior cells (int P is open, so a lower-dimensional face in it has interior cells
   around it); conversely a face incident to an interior cell lies in that cell's closure,
   inside the closed P.  So lower-dimensional faces are "in P" iff one of the (at most four)
   incident cells is: a 3x3 dilation of the cell mask.  A hole's open interior consists of
   outside faces; its boundary faces are in P.

2. Coverage is constant on every face.  Every route segment lies on grid lines too, so the
   route is a union of faces (vertices and open edges), and the doubled grid of a point q
   determines everything both visibility tests need:
   * "axis": the horizontal line through q meets P in a union of the faces in q's row; two
     consecutive in-P faces of a row touch, so the connected component of (line through q) ∩ P
     containing q -- its horizontal chord -- is exactly the maximal run of in-P faces around q's
     face (a hole's interior cells interrupt the run: a line through a hole has several chords).
     q sees a route point horizontally iff that run contains a route face: a route face
     in q's row that is an open vertical edge spans the whole y-interval of the row, so it meets
     q's line.  Same vertically.  q is seen iff either run holds a route face.
   * "rect": for a route segment s (a point counts as a segment), clamp q onto s, giving p*.
     For every p in s the rectangle R(q, p*) is contained in R(q, p) (per coordinate, the
     interval between q and clamp(q) is inside the interval between q and any point of s), so
     s sees q iff R(q, p*) is in P.  Clamping commutes with the (monotone) map to grid indices,
     and the closed rectangle R(q, p*) meets exactly the faces of the index box spanned by the
     indices of q and p*; since faces are wholly in or out of P, R(q, p*) is in P iff that box
     holds no outside face (in particular no face of a hole's interior).  A 2D prefix sum of
     outside faces answers each box in O(1); this is vectorised over all faces and all segments
     at once.  None of this uses that P is simply connected.
   Testing one representative per face is therefore exact.  Route containment is tested the
   same way: a segment lies in P iff all faces on it are in P (a segment through a hole meets
   the hole's open cells or open edges, which are outside).

3. Zero-area leftovers.  All faces (cells, edges and vertices) are tested, so a leftover that
   is a single boundary segment or a single point would be found.  In fact, under these
   definitions such leftovers cannot occur: the set of pairs (p, q) with p on the (compact)
   route, q in P and R(q, p) (resp. segment pq) in P is closed, so the seen set is closed and
   the unseen set is relatively open in P; a nonempty relatively open subset of P (closure of
   its interior, point 1, also with holes) contains interior points, hence an open cell of the
   grid.  The checker uses this as a self-test: an unseen face with no unseen cell raises
   AssertionError, and the witness returned is always the centre of an unseen open cell.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping
from fractions import Fraction

import numpy as np

__all__ = ["covers", "uncovered_witness", "route_inside"]

_VISIBILITIES = ("rect", "axis")
_POLYGON_KEYS = ("vertices", "holes")


# ----------------------------------------------------------------------------------- parsing


def _coord(c) -> Fraction:
    if isinstance(c, bool) or not isinstance(c, numbers.Real):
        raise ValueError(f"coordinate {c!r} is not a real number")
    if isinstance(c, Fraction):
        return c
    if isinstance(c, numbers.Integral):
        return Fraction(int(c))
    if isinstance(c, numbers.Rational):
        return Fraction(int(c.numerator), int(c.denominator))
    f = float(c)  # exact for float and numpy floating types up to double precision
    if not math.isfinite(f):
        raise ValueError(f"coordinate {c!r} is not finite")
    if not isinstance(c, float) and f != c:
        raise ValueError(f"coordinate {c!r} cannot be converted exactly")
    return Fraction(f)


def _points(seq, what: str) -> list[tuple[Fraction, Fraction]]:
    if isinstance(seq, (str, bytes, Mapping)):
        raise ValueError(f"{what} must be a sequence of (x, y) points")
    try:
        items = list(seq)
    except TypeError:
        raise ValueError(f"{what} must be a sequence of (x, y) points") from None
    out = []
    for k, pt in enumerate(items):
        if isinstance(pt, (str, bytes)):
            raise ValueError(f"{what} point {k} is not an (x, y) pair")
        try:
            pair = list(pt)
        except TypeError:
            raise ValueError(f"{what} point {k} is not an (x, y) pair") from None
        if len(pair) != 2:
            raise ValueError(f"{what} point {k} is not an (x, y) pair")
        out.append((_coord(pair[0]), _coord(pair[1])))
    return out


def _fmt(p) -> str:
    return f"({p[0]}, {p[1]})"


def _normalise_ring(pts, name: str = "polygon"):
    """(ring, ids): the normalised ring and, per kept vertex, its index in the input ``pts``."""
    # Remove repeated consecutive vertices (cyclically; covers a closing copy of vertex 0).
    ring, ids = [], []
    for k, p in enumerate(pts):
        if not ring or ring[-1] != p:
            ring.append(p)
            ids.append(k)
    while len(ring) > 1 and ring[-1] == ring[0]:
        ring.pop()
        ids.pop()
    n = len(ring)
    for k in range(n):
        a, b = ring[k], ring[(k + 1) % n]
        if a[0] != b[0] and a[1] != b[1]:
            raise ValueError(
                f"{name}: the edge from vertex {ids[k]} {_fmt(a)} to vertex "
                f"{ids[(k + 1) % n]} {_fmt(b)} is not axis-parallel"
            )
    # Remove collinear middle vertices; a reversal (zero-width spike) is an error.
    changed = True
    while changed and len(ring) >= 3:
        changed = False
        n = len(ring)
        for k in range(n):
            a, b, c = ring[k - 1], ring[k], ring[(k + 1) % n]
            if a[1] == b[1] == c[1] or a[0] == b[0] == c[0]:
                if (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) < 0:
                    raise ValueError(
                        f"{name} turns back on itself at vertex {ids[k]} {_fmt(b)} "
                        "(a zero-width spike)"
                    )
                del ring[k]
                del ids[k]
                changed = True
                break
    if len(ring) < 4:
        raise ValueError(f"{name} needs at least 4 vertices after normalisation")
    return ring, ids


def _normalise_polygon(pts, name: str = "polygon"):
    """The normalised ring of one sequence of vertices (see _normalise_ring)."""
    return _normalise_ring(pts, name)[0]


def _box_hits(px, py, qx, qy):
    """Pairwise 'closed bounding boxes intersect' of the segments (px, py) -> (qx, qy)."""
    x0, x1 = np.minimum(px, qx), np.maximum(px, qx)
    y0, y1 = np.minimum(py, qy), np.maximum(py, qy)
    return (np.maximum(x0[:, None], x0[None, :]) <= np.minimum(x1[:, None], x1[None, :])) & (
        np.maximum(y0[:, None], y0[None, :]) <= np.minimum(y1[:, None], y1[None, :])
    )


def _check_simple(px: np.ndarray, py: np.ndarray, name: str = "polygon", ids=None) -> None:
    """px, py: integer ranks of the ring's vertices.  Axis-parallel segments intersect iff their
    bounding boxes do, so a closed ring is simple iff the only intersecting edge pairs are
    neighbours (perpendicular neighbours share just their common vertex)."""
    n = len(px)
    hit = _box_hits(px, py, np.roll(px, -1), np.roll(py, -1))
    k = np.arange(n)
    d = (k[:, None] - k[None, :]) % n
    hit &= (d != 0) & (d != 1) & (d != n - 1)
    if hit.any():
        i, j = (int(t) for t in np.argwhere(hit)[0])
        if ids is not None:
            i, j = ids[i], ids[j]
        raise ValueError(
            f"{name} is not simple: its edges leaving vertex {i} and vertex {j} intersect"
        )


def _ring_names(polygon):
    """[(name, raw ring)]: one ring for a vertex sequence, outer + holes for a mapping."""
    if not isinstance(polygon, Mapping):
        return [("polygon", polygon)]
    extra = [k for k in polygon if k not in _POLYGON_KEYS]
    if extra:
        raise ValueError(
            f"polygon mapping has unknown key(s) {', '.join(map(repr, extra))}; "
            "the keys are 'vertices' (the outer ring) and 'holes' (a list of rings)"
        )
    if "vertices" not in polygon:
        raise ValueError("polygon mapping needs a 'vertices' entry (the outer ring)")
    holes = polygon.get("holes", ())
    if isinstance(holes, (str, bytes, Mapping)):
        raise ValueError("polygon 'holes' must be a sequence of rings")
    try:
        holes = list(holes)
    except TypeError:
        raise ValueError("polygon 'holes' must be a sequence of rings") from None
    out = [("polygon ring 0 (outer ring)", polygon["vertices"])]
    out += [(f"polygon ring {k} (hole {k})", h) for k, h in enumerate(holes, start=1)]
    return out


def _inside_ring(pt, ring) -> bool:
    """pt strictly inside the ring, for pt on no edge of it: parity of the vertical edges to its
    right crossing its horizontal line (half-open in y)."""
    x, y = pt
    inside = False
    n = len(ring)
    for k in range(n):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
        if x0 == x1 and x0 > x and min(y0, y1) <= y < max(y0, y1):
            inside = not inside
    return inside


def _parse_polygon(polygon) -> list[list[tuple[Fraction, Fraction]]]:
    """The normalised rings of P, outer ring first, then the holes in input order.  Raises
    ValueError (naming the ring and an input vertex index) unless every ring is a simple
    orthogonal polygon, every hole lies strictly inside the outer ring, and no two rings
    meet (so the holes are pairwise disjoint, not nested, and touch nothing)."""
    named = _ring_names(polygon)
    rings, ids, names = [], [], []
    for name, raw in named:
        ring, idx = _normalise_ring(_points(raw, name), name)
        rings.append(ring)
        ids.append(idx)
        names.append(name)
    X = sorted({p[0] for ring in rings for p in ring})
    Y = sorted({p[1] for ring in rings for p in ring})
    xi = {x: i for i, x in enumerate(X)}
    yi = {y: j for j, y in enumerate(Y)}
    ranks = []
    for ring, idx, name in zip(rings, ids, names):
        px = np.fromiter((xi[p[0]] for p in ring), dtype=np.int64, count=len(ring))
        py = np.fromiter((yi[p[1]] for p in ring), dtype=np.int64, count=len(ring))
        _check_simple(px, py, name, idx)
        ranks.append((px, py))
    if len(rings) == 1:
        return rings
    # No two rings meet (crossing or touching, even at a single point).
    px = np.concatenate([r[0] for r in ranks])
    py = np.concatenate([r[1] for r in ranks])
    qx = np.concatenate([np.roll(r[0], -1) for r in ranks])
    qy = np.concatenate([np.roll(r[1], -1) for r in ranks])
    label = np.concatenate([np.full(len(r), k) for k, r in enumerate(rings)])
    local = np.concatenate([np.arange(len(r)) for r in rings])
    hit = _box_hits(px, py, qx, qy) & (label[:, None] < label[None, :])
    if hit.any():
        e, f = (int(t) for t in np.argwhere(hit)[0])
        r, s = int(label[e]), int(label[f])
        what = "the outer ring" if r == 0 else f"hole {r}"
        raise ValueError(
            f"{names[s]} touches or crosses {what} (ring {r}): its edge leaving vertex "
            f"{ids[s][local[f]]} meets the edge leaving vertex {ids[r][local[e]]} of ring {r}; "
            "holes must lie strictly inside the outer ring and must not touch it or each other"
        )
    # Every hole strictly inside the outer ring; no hole inside another.
    for s in range(1, len(rings)):
        if not _inside_ring(rings[s][0], rings[0]):
            raise ValueError(
                f"{names[s]} is not inside the outer ring: its vertex {ids[s][0]} "
                f"{_fmt(rings[s][0])} lies outside ring 0"
            )
    for r in range(1, len(rings)):
        for s in range(1, len(rings)):
            if r != s and _inside_ring(rings[s][0], rings[r]):
                raise ValueError(
                    f"{names[s]} lies inside hole {r} (its vertex {ids[s][0]} "
                    f"{_fmt(rings[s][0])} is inside ring {r}); holes must be disjoint"
                )
    return rings


def _visibility(v) -> str:
    if v not in _VISIBILITIES:
        raise ValueError(f"visibility must be one of {_VISIBILITIES}, not {v!r}")
    return v


def _interior_cells(rings, xi, yi, nx: int, ny: int) -> np.ndarray:
    """Bool (nx-1, ny-1): grid cells in the interior of P, by the parity of the vertical edges
    of all rings to their left (module docstring, point 1)."""
    D = np.zeros((nx, ny), dtype=np.int64)
    for ring in rings:
        px = np.fromiter((xi[p[0]] for p in ring), dtype=np.int64, count=len(ring))
        py = np.fromiter((yi[p[1]] for p in ring), dtype=np.int64, count=len(ring))
        qx, qy = np.roll(px, -1), np.roll(py, -1)
        vert = px == qx
        np.add.at(D, (px[vert], np.minimum(py, qy)[vert]), 1)
        np.add.at(D, (px[vert], np.maximum(py, qy)[vert]), 1)  # parity only, so +1 == -1
    return (np.cumsum(np.cumsum(D, axis=1), axis=0) & 1)[: nx - 1, : ny - 1].astype(bool)


def _faces_in_P(cells: np.ndarray) -> np.ndarray:
    """Bool (2nx-1, 2ny-1) of faces in P: the 3x3 dilation of the cell mask on odd/odd places."""
    nx, ny = cells.shape[0] + 1, cells.shape[1] + 1
    U, V = 2 * nx - 1, 2 * ny - 1
    F = np.zeros((U + 2, V + 2), dtype=bool)
    F[2:-1:2, 2:-1:2] = cells
    G = F[:-2, :] | F[1:-1, :] | F[2:, :]
    return G[:, :-2] | G[:, 1:-1] | G[:, 2:]


# ------------------------------------------------------------------------------- grid set-up


class _Grid:
    """Doubled grid of a polygon and a route, with the in-P mask of all faces."""

    __slots__ = ("X", "Y", "inP", "segs", "route_ok")

    def __init__(self, polygon, route):
        rings = _parse_polygon(polygon)
        rpts = _points(route, "route")
        if not rpts:
            raise ValueError("route must contain at least one point")
        X = sorted({p[0] for ring in rings for p in ring} | {p[0] for p in rpts})
        Y = sorted({p[1] for ring in rings for p in ring} | {p[1] for p in rpts})
        xi = {x: i for i, x in enumerate(X)}
        yi = {y: j for j, y in enumerate(Y)}
        cells = _interior_cells(rings, xi, yi, len(X), len(Y))
        self.inP = _faces_in_P(cells)
        self.X, self.Y = X, Y

        # Route segments in doubled-grid indices: (u0, u1, v0, v1), u0 <= u1, v0 <= v1.
        ru = [2 * xi[p[0]] for p in rpts]
        rv = [2 * yi[p[1]] for p in rpts]
        segs = []
        ok = True
        if len(rpts) == 1:
            segs.append((ru[0], ru[0], rv[0], rv[0]))
        for k in range(len(rpts) - 1):
            u0, u1, v0, v1 = ru[k], ru[k + 1], rv[k], rv[k + 1]
            if u0 != u1 and v0 != v1:
                ok = False  # diagonal segment
                continue
            segs.append((min(u0, u1), max(u0, u1), min(v0, v1), max(v0, v1)))
        inP = self.inP
        if ok:
            for u0, u1, v0, v1 in segs:
                if not inP[u0 : u1 + 1, v0 : v1 + 1].all():
                    ok = False
                    break
        self.segs = np.array(segs, dtype=np.int64).reshape(-1, 4)
        self.route_ok = ok

    # ------------------------------------------------------------------- seen masks

    def seen_axis(self) -> np.ndarray:
        inP = self.inP
        U, V = inP.shape
        R = np.zeros((U, V), dtype=bool)
        for u0, u1, v0, v1 in self.segs:
            R[u0 : u1 + 1, v0 : v1 + 1] = True
        seen = np.zeros((U, V), dtype=bool)
        # Runs along u (fixed v: horizontal chords) and along v (vertical chords).
        for A, Rt, back in ((inP.T, R.T, True), (inP, R, False)):
            start = A.copy()
            start[:, 1:] &= ~A[:, :-1]
            lab = np.cumsum(start.ravel())  # run label of each in-P face (1-based)
            hit = np.zeros(lab[-1] + 1, dtype=bool)
            hit[lab[(Rt & A).ravel()]] = True
            s = (hit[lab] & A.ravel()).reshape(A.shape)
            seen |= s.T if back else s
        return seen

    def seen_rect(self) -> np.ndarray:
        inP = self.inP
        U, V = inP.shape
        S = np.zeros((U + 1, V + 1), dtype=np.int32)
        S[1:, 1:] = np.cumsum(np.cumsum(~inP, axis=0, dtype=np.int32), axis=1, dtype=np.int32)
        sg = self.segs
        uu = np.arange(U)[None, :, None]
        vv = np.arange(V)[None, None, :]
        pu = np.clip(uu, sg[:, 0, None, None], sg[:, 1, None, None])  # (K, U, 1)
        pv = np.clip(vv, sg[:, 2, None, None], sg[:, 3, None, None])  # (K, 1, V)
        lu, hu = np.minimum(uu, pu), np.maximum(uu, pu) + 1
        lv, hv = np.minimum(vv, pv), np.maximum(vv, pv) + 1
        outside = S[hu, hv] - S[lu, hv] - S[hu, lv] + S[lu, lv]  # (K, U, V)
        return (outside == 0).any(axis=0) & inP

    def rep(self, u: int, v: int) -> tuple[Fraction, Fraction]:
        def r(axis, i):
            if i % 2 == 0:
                return axis[i // 2]
            return (axis[i // 2] + axis[i // 2 + 1]) / 2

        return (r(self.X, u), r(self.Y, v))


def _witness(g: _Grid, visibility: str):
    seen = g.seen_rect() if visibility == "rect" else g.seen_axis()
    unseen = g.inP & ~seen
    if not unseen.any():
        return None
    cells = unseen[1::2, 1::2]
    if not cells.any():  # impossible by the closedness argument in the module docstring
        u, v = np.argwhere(unseen)[0]
        raise AssertionError(
            f"brute_coverage self-test failed: face {g.rep(int(u), int(v))} is unseen "
            "but every open cell is seen"
        )
    i, j = np.argwhere(cells)[0]
    return g.rep(2 * int(i) + 1, 2 * int(j) + 1)


# ------------------------------------------------------------------------------------- API


def route_inside(polygon, route) -> bool:
    """True iff every route point and segment lies in the closed polygon and every segment is
    axis-parallel."""
    return _Grid(polygon, route).route_ok


def uncovered_witness(polygon, route, visibility: str = "rect"):
    """A point (Fraction, Fraction) of P seen by no route point, or None if the route covers P.

    Raises ValueError for malformed arguments and for a route that is not inside P or has a
    diagonal segment."""
    visibility = _visibility(visibility)
    g = _Grid(polygon, route)
    if not g.route_ok:
        raise ValueError("route is not an axis-parallel polyline inside the polygon")
    return _witness(g, visibility)


def covers(polygon, route, visibility: str = "rect") -> bool:
    """True iff the route lies in P (axis-parallel segments) and every point of P is seen."""
    visibility = _visibility(visibility)
    g = _Grid(polygon, route)
    if not g.route_ok:
        return False
    return _witness(g, visibility) is None
