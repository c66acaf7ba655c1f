"""orthowatch's own polygon validation (orthowatch._core.validate) against CGAL's exact predicates
(CGAL::is_simple_2, CGAL::orientation_2 through orthowatch._verify) on thousands of valid and
mutated orthogonal polygons.

How the two are made comparable (docs/definitions.md, "Normalisation"):
- Repeated consecutive vertices (including a closing copy of the first vertex) are removed by
  orthowatch; CGAL::is_simple_2 rejects them. CGAL therefore gets the ring with repeats removed.
- A collinear middle vertex (its two edges continue in the same direction) is removed by
  orthowatch; for CGAL it is a vertex of a simple polygon with a straight angle, so both accept.
- A zero-width spike (the boundary turns back on itself: two consecutive edges overlap) is an
  error for orthowatch (defect "spike"); for CGAL the two overlapping edges make the polygon not
  simple. Both reject.
So after removing repeats, "orthowatch accepts" must be exactly "CGAL says simple".
"""

from __future__ import annotations

import random
from fractions import Fraction as Fr

import numpy as np

import orthowatch
from orthowatch import InvalidPolygonError, NotMonotoneError
from orthowatch import _core, _verify

from tests.oracles.polyominoes import random_polyomino, snake, trace, valid_polyomino


def dedupe(ring):
    """Removes repeated consecutive vertices, cyclically (as orthowatch does first)."""
    out = []
    for p in ring:
        if not out or out[-1] != p:
            out.append(p)
    while len(out) > 1 and out[-1] == out[0]:
        out.pop()
    return out


def remove_collinear(ring):
    """Removes straight-through middle vertices (not spikes) until none is left."""
    ring = list(ring)
    changed = True
    while changed and len(ring) >= 3:
        changed = False
        for k in range(len(ring)):
            a, b, c = ring[k - 1], ring[k], ring[(k + 1) % len(ring)]
            straight = (a[0] == b[0] == c[0] and (b[1] - a[1]) * (c[1] - b[1]) > 0) or (
                a[1] == b[1] == c[1] and (b[0] - a[0]) * (c[0] - b[0]) > 0
            )
            if straight:
                del ring[k]
                changed = True
                break
    return ring


def shoelace(ring):
    pts = [(Fr(x), Fr(y)) for x, y in ring]
    s = Fr(0)
    for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
        s += x0 * y1 - x1 * y0
    return s / 2


def contacts(ring):
    """The kinds of contact between edges of a ring without repeated vertices that make it not
    simple, by brute force over all edge pairs: "spike" (consecutive edges overlap), "overlap"
    (collinear edges sharing a segment), "collinear_touch" (collinear edges sharing an end point),
    "crossing" (perpendicular edges crossing inside both), "vertex_on_edge" (an end point of one
    inside the other) and "vertex_vertex" (a shared end point of non-consecutive edges)."""
    pts = [(Fr(x), Fr(y)) for x, y in ring]
    n = len(pts)
    edges = [(pts[k], pts[(k + 1) % n]) for k in range(n)]
    found = set()
    for k in range(n):
        (a, b), (_, c) = edges[k], edges[(k + 1) % n]
        if (a[0] == b[0] == c[0] or a[1] == b[1] == c[1]) and (
            (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) < 0
        ):
            found.add("spike")
    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue  # consecutive through the seam
            (p, q), (r, t) = edges[i], edges[j]
            x0, x1 = max(min(p[0], q[0]), min(r[0], t[0])), min(max(p[0], q[0]), max(r[0], t[0]))
            y0, y1 = max(min(p[1], q[1]), min(r[1], t[1])), min(max(p[1], q[1]), max(r[1], t[1]))
            if x0 > x1 or y0 > y1:
                continue
            horizontal_i, horizontal_j = p[1] == q[1], r[1] == t[1]
            if horizontal_i == horizontal_j:
                found.add("overlap" if (x0 < x1 or y0 < y1) else "collinear_touch")
            else:
                m = (x0, y0)
                end_i, end_j = m in (p, q), m in (r, t)
                found.add("vertex_vertex" if end_i and end_j else
                          "vertex_on_edge" if end_i or end_j else "crossing")  # fmt: skip
    return found


def x_monotone(ring):
    """Independent test for a simple ring: the vertical midline of every open slab between
    consecutive distinct x crosses the boundary exactly twice (a simple polygon whose every slab
    column is one interval has consecutive columns overlapping, so every vertical line meets P
    in one interval)."""
    xs = sorted({Fr(x) for x, _ in ring})
    pts = [(Fr(x), Fr(y)) for x, y in ring]
    edges = list(zip(pts, pts[1:] + pts[:1]))
    for a, b in zip(xs, xs[1:]):
        mid = (a + b) / 2
        crossings = sum(1 for p, q in edges if p[1] == q[1] and min(p[0], q[0]) < mid < max(p[0], q[0]))
        if crossings != 2:
            return False
    return True


def arr(ring):
    return np.ascontiguousarray(np.array(ring, dtype=np.float64).reshape(-1, 2))


def validate_outcome(ring, x_monotone_mode):
    """None if validate accepts, else the exception."""
    try:
        _core.validate(arr(ring), x_monotone_mode)
    except InvalidPolygonError as exc:
        return exc
    return None


def rank_ring(ring):
    """Integer ring on the doubled rank grid of the ring's coordinates (even values = lines)."""
    X = sorted({x for x, _ in ring})
    Y = sorted({y for _, y in ring})
    rx = {x: 2 * i for i, x in enumerate(X)}
    ry = {y: 2 * j for j, y in enumerate(Y)}
    return [(rx[x], ry[y]) for x, y in ring], len(X), len(Y)


def coordinate_map(rng, lo, hi):
    """A strictly monotone float map on the integers lo..hi (ints, halves, odd fractions, big
    offsets; sometimes decreasing)."""
    kind = rng.random()
    if kind < 0.25:
        vals = {k: float(k) for k in range(lo, hi + 1)}
    elif kind < 0.45:
        vals = {k: k / 2 + rng.randint(-5, 5) for k in range(lo, hi + 1)}
    else:
        v = Fr(rng.randint(-9, 9), rng.choice([1, 2, 3, 7]))
        off = rng.choice([0, 0, 10**6, -(2**33), Fr(1, 3)])
        vals = {}
        for k in range(lo, hi + 1):
            vals[k] = float(v + off)
            v += Fr(rng.randint(1, 9), rng.choice([1, 2, 3, 7, 1024, 2**20]))
    if rng.random() < 0.3:
        vals = {k: -v for k, v in vals.items()}
    seq = [vals[k] for k in range(lo, hi + 1)]
    if not (all(a < b for a, b in zip(seq, seq[1:])) or all(a > b for a, b in zip(seq, seq[1:]))):
        return coordinate_map(rng, lo, hi)  # a big offset rounded two values together: again
    return vals


def base_polygon(rng):
    """A valid simple orthogonal ring in integer coordinates (polyomino, snake or generate())."""
    if rng.random() < 0.75:
        while True:
            cells = random_polyomino(rng) if rng.random() < 0.6 else snake(rng)
            if rng.random() < 0.5:
                cells = {(j, i) for i, j in cells}  # transposed
            if valid_polyomino(cells):
                ring = trace(cells)  # unit steps: collinear vertices included on purpose
                return ring if rng.random() < 0.5 else remove_collinear(ring)
    verts = orthowatch.generate(slabs=rng.randint(1, 7), seed=rng.randrange(10**6))
    return [tuple(map(int, p)) for p in verts]


def mutate(rng, ring):
    """Moves one edge of a clean ring (both its vertices) perpendicular to itself, to a random
    position on the doubled rank grid: existing lines (touching vertices, overlapping collinear
    edges, touching at single points) or between them (crossings). Adjacent edges stay
    axis-parallel, so the result is orthogonal (possibly with repeated vertices) -- except when a
    second move picks an edge the first one shrank to zero length; the caller drops those."""
    ring, nx, ny = rank_ring(remove_collinear(ring))
    n = len(ring)
    for _ in range(rng.choice([1, 1, 1, 2])):
        i = rng.randrange(n)
        j = (i + 1) % n
        (x0, y0), (x1, y1) = ring[i], ring[j]
        if x0 == x1:  # vertical edge: new x
            x = rng.randint(-2, 2 * nx) if rng.random() < 0.5 else 2 * rng.randint(-1, nx)
            ring[i], ring[j] = (x, y0), (x, y1)
        else:
            y = rng.randint(-2, 2 * ny) if rng.random() < 0.5 else 2 * rng.randint(-1, ny)
            ring[i], ring[j] = (x0, y), (x1, y)
    return ring


def orthogonal(ring):
    return all(a[0] == b[0] or a[1] == b[1] for a, b in zip(ring, ring[1:] + ring[:1]))


def with_repeats(rng, ring):
    """The same ring with repeated consecutive vertices and maybe a closing vertex."""
    out = []
    for p in ring:
        out.append(p)
        if rng.random() < 0.1:
            out.append(p)
    if rng.random() < 0.3:
        out.append(out[0])
    return out


def test_validation_matches_cgal():
    rng = random.Random(77031)
    stats = {"simple": 0, "not_simple": 0, "x_monotone": 0, "not_x_monotone": 0,
             "collinear_vertices": 0, "repeated_vertices": 0, "spike": 0,
             "self_intersection": 0, "degenerate": 0}  # fmt: skip
    while stats["simple"] < 3000 or stats["not_simple"] < 3000:
        base = base_polygon(rng)
        mutated = stats["not_simple"] < 3000 and rng.random() < 0.75
        ring = mutate(rng, base) if mutated else rank_ring(base)[0]
        if not orthogonal(ring):
            continue  # a second move of a zero-length edge made a diagonal: keep only orthogonal
        if rng.random() < 0.5:
            ring = ring[::-1]
        s = rng.randrange(len(ring))
        ring = ring[s:] + ring[:s]
        xs, ys = [x for x, _ in ring], [y for _, y in ring]
        fx = coordinate_map(rng, min(xs), max(xs))
        fy = coordinate_map(rng, min(ys), max(ys))
        ring = [(fx[x], fy[y]) for x, y in ring]
        raw = with_repeats(rng, ring) if rng.random() < 0.3 else ring
        clean = dedupe(raw)
        if len(clean) < 4:
            # Fewer than 4 distinct consecutive vertices: not a polygon at all (an orthogonal
            # ring of 3 is degenerate), and nothing CGAL should be asked about.
            exc = validate_outcome(raw, False)
            assert exc is not None and exc.defect in ("too_few_vertices", "spike"), exc
            stats["degenerate"] += 1
            continue
        if len(clean) != len(raw):
            stats["repeated_vertices"] += 1
        if len(remove_collinear(clean)) != len(clean):
            stats["collinear_vertices"] += 1

        cgal_simple = _verify.cgal_is_simple(arr(clean))
        kinds = contacts(clean)
        assert cgal_simple == (not kinds), (clean, kinds)  # CGAL itself against the brute force
        for kind in kinds:
            stats["contact_" + kind] = stats.get("contact_" + kind, 0) + 1
        exc = validate_outcome(raw, False)
        assert (exc is None) == cgal_simple, (raw, clean, cgal_simple, exc)
        exc_mono = validate_outcome(raw, True)
        if cgal_simple:
            stats["simple"] += 1
            area = shoelace(clean)
            assert area != 0
            assert _verify.cgal_orientation(arr(clean)) == (1 if area > 0 else -1), clean
            if x_monotone(clean):
                stats["x_monotone"] += 1
                assert exc_mono is None, (raw, exc_mono)
            else:
                stats["not_x_monotone"] += 1
                assert isinstance(exc_mono, NotMonotoneError), (raw, exc_mono)
                assert exc_mono.defect == "not_monotone"
                assert exc_mono.vertex is not None and 0 <= exc_mono.vertex < len(raw)
        else:
            stats["not_simple"] += 1
            assert exc.defect in ("self_intersection", "spike"), (raw, exc.defect, str(exc))
            stats[exc.defect] += 1
            assert exc_mono is not None and not isinstance(exc_mono, NotMonotoneError), (raw, exc_mono)
            assert exc_mono.defect in ("self_intersection", "spike"), (raw, exc_mono.defect)
            for e in (exc, exc_mono):
                assert e.vertex is None or 0 <= e.vertex < len(raw), (raw, e.vertex)
    print("validate vs CGAL:", stats)
    assert stats["simple"] >= 2000 and stats["not_simple"] >= 2000, stats
    assert stats["not_x_monotone"] >= 300 and stats["x_monotone"] >= 300, stats
    assert stats["spike"] >= 100 and stats["self_intersection"] >= 1000, stats
    assert stats["collinear_vertices"] >= 100 and stats["repeated_vertices"] >= 100, stats
    for kind in ("spike", "overlap", "collinear_touch", "crossing", "vertex_on_edge",
                 "vertex_vertex"):  # fmt: skip
        assert stats.get("contact_" + kind, 0) >= 50, (kind, stats)


def test_hand_cases_match_cgal():
    # (ring, simple?, orthowatch's defect). In an orthogonal ring a vertex inside another edge
    # always brings a collinear overlap (its edge on that line starts inside the other edge), so
    # the single-point contacts are vertex-vertex pinches and crossings.
    cases = [
        ([(0, 0), (3, 0), (3, 1), (0, 1)], True, None),
        ([(0, 0), (1, 0), (2, 0), (2, 1), (0, 1)], True, None),  # collinear middle vertex
        ([(0, 0), (3, 0), (3, 1), (4, 1), (3, 1), (0, 1)], False, "spike"),  # spike to the right
        ([(0, 0), (2, 0), (1, 0), (1, 1), (0, 1)], False, "spike"),  # turns back on the bottom
        # two squares touching at the vertex (1, 1) only
        ([(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (1, 2), (1, 1), (0, 1)], False,
         "self_intersection"),
        ([(0, 0), (2, 0), (2, 2), (1, 2), (1, -1), (0, -1)], False, "self_intersection"),  # cross
        # the notch of a C reaching the far wall: its edge (3,2)-(3,1) overlaps (3,0)-(3,3)
        ([(0, 0), (3, 0), (3, 3), (0, 3), (0, 2), (3, 2), (3, 1), (0, 1)], False,
         "self_intersection"),
        # a notch (1, 2) x (-inf, 1) cut from below, its walls ending at different heights
        ([(-1, 0), (1, 0), (1, 1), (2, 1), (2, -1), (3, -1), (3, 2), (-1, 2)], True, None),
        # the same notch raised until its floor y = 2 lies on the top edge: overlap
        ([(-1, 0), (1, 0), (1, 2), (2, 2), (2, -1), (3, -1), (3, 2), (-1, 2)], False,
         "self_intersection"),
    ]
    for ring, simple, defect in cases:
        for r in (ring, ring[::-1]):
            assert _verify.cgal_is_simple(arr(r)) == simple, r
            exc = validate_outcome(r, False)
            assert (exc is None) == simple, (r, exc)
            if not simple:
                assert exc.defect == defect, (r, exc.defect)
            else:
                assert _verify.cgal_orientation(arr(r)) == (1 if shoelace(r) > 0 else -1)
    assert _verify.cgal_orientation(arr([(0, 0), (0, 1), (3, 1), (3, 0)])) == -1
