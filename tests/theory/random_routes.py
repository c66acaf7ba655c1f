"""Random connected routes inside x-monotone polygons, for the lemma checks and the coverage tests.

Both walk on the polygon's coordinates and the midpoints between them (the doubled grid), with
the column arithmetic of tests/theory/end_constraints.py; long horizontal moves are favoured so
that covering and non-covering routes both occur often. Standard library only.

``random_route`` (up to ``segments`` segments, U-turns and extensions included, optionally from a
given start) came from test_normal_form.py and is shared by the Theorem 1 and Lemma 8-12 checks;
``random_short_route`` (0..6 alternating segments) came from test_end_constraints.py and is also
used by the covers.hpp test (tests/solvers/test_covers.py), which imports it as ``random_route``.
"""

from __future__ import annotations

from tests.theory.end_constraints import inside


def _grid(values):
    vals = sorted(set(values))
    return sorted(set(vals) | {(a + b) / 2 for a, b in zip(vals, vals[1:])})


def random_short_route(rng, ring, cols):
    """A random connected axis-parallel route inside P with 0..6 segments."""
    GX = _grid(p[0] for p in ring)
    GY = _grid(p[1] for p in ring)
    for _ in range(200):
        p = (rng.choice(GX), rng.choice(GY))
        if inside(cols, [p]):
            break
    else:  # pragma: no cover - P always has a grid point
        raise AssertionError("no start point")
    route = [p]
    horizontal = rng.random() < 0.5
    for _ in range(rng.randint(0, 6)):
        if horizontal:
            # favour long horizontal moves: they make covering routes common
            options = [x for x in GX if x != route[-1][0]
                       and inside(cols, [route[-1], (x, route[-1][1])])]
            if options and rng.random() < 0.6:
                options = [min(options), max(options)]
            nxt = (rng.choice(options), route[-1][1]) if options else None
        else:
            options = [y for y in GY if y != route[-1][1]
                       and inside(cols, [route[-1], (route[-1][0], y)])]
            nxt = (route[-1][0], rng.choice(options)) if options else None
        if nxt is not None:
            route.append(nxt)
        horizontal = not horizontal
    return route


def random_route(rng, ring, cols, segments, start=None):
    """A random connected route inside P on the doubled coordinate grid (from ``start`` if
    given, a point of that grid); consecutive moves along the same axis (U-turns and
    extensions) occur with probability 0.15."""
    GX = _grid(p[0] for p in ring)
    GY = _grid(p[1] for p in ring)
    p = start
    while p is None:
        p = (rng.choice(GX), rng.choice(GY))
        if not inside(cols, [p]):
            p = None
    route = [p]
    horizontal = rng.random() < 0.5
    for _ in range(segments):
        x, y = route[-1]
        if horizontal:
            options = [u for u in GX if u != x and inside(cols, [route[-1], (u, y)])]
            if options and rng.random() < 0.6:  # long moves make covering routes common
                options = [min(options), max(options)]
            nxt = (rng.choice(options), y) if options else None
        else:
            options = [v for v in GY if v != y and inside(cols, [route[-1], (x, v)])]
            nxt = (x, rng.choice(options)) if options else None
        if nxt is not None:
            route.append(nxt)
        if rng.random() < 0.85:
            horizontal = not horizontal
    return route
