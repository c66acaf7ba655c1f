"""Random simple orthogonal polygons for the tests: polyominoes (unions of unit grid cells) that
are connected, hole-free and pinch-free, traced into one counter-clockwise boundary loop.

Shared by the brute-force checker's self-tests, the verifier tests and the decomposition tests.
"""

from __future__ import annotations

def random_polyomino(rng):
    W, H = rng.randint(2, 5), rng.randint(2, 5)
    kind = rng.random()
    cells = set()
    if kind < 0.4:  # random growth
        cells.add((rng.randrange(W), rng.randrange(H)))
        for _ in range(rng.randint(1, W * H)):
            i, j = rng.choice(sorted(cells))
            di, dj = rng.choice([(1, 0), (-1, 0), (0, 1), (0, -1)])
            if 0 <= i + di < W and 0 <= j + dj < H:
                cells.add((i + di, j + dj))
    elif kind < 0.7:  # union of rectangles
        for _ in range(rng.randint(1, 3)):
            i0, i1 = sorted(rng.sample(range(W + 1), 2))
            j0, j1 = sorted(rng.sample(range(H + 1), 2))
            cells |= {(i, j) for i in range(i0, i1) for j in range(j0, j1)}
    else:  # column-wise intervals: staircases and x-monotone polygons
        for i in range(W):
            j0, j1 = sorted(rng.sample(range(H + 1), 2))
            cells |= {(i, j) for j in range(j0, j1)}
    return cells


def valid_polyomino(cells):
    if not cells:
        return False
    # connected
    todo, seen = [next(iter(cells))], set()
    while todo:
        c = todo.pop()
        if c in seen:
            continue
        seen.add(c)
        i, j = c
        todo += [n for n in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)) if n in cells]
    if seen != cells:
        return False
    # no holes: every empty cell in the padded box reaches the outside
    xs = [c[0] for c in cells]
    ys = [c[1] for c in cells]
    lo_i, hi_i, lo_j, hi_j = min(xs) - 1, max(xs) + 1, min(ys) - 1, max(ys) + 1
    todo, out = [(lo_i, lo_j)], set()
    while todo:
        c = todo.pop()
        if c in out or c in cells or not (lo_i <= c[0] <= hi_i and lo_j <= c[1] <= hi_j):
            continue
        out.add(c)
        i, j = c
        todo += [(i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)]
    if len(out) + len(cells) != (hi_i - lo_i + 1) * (hi_j - lo_j + 1):
        return False
    # no pinch vertex (two cells meeting only at a corner, the other two empty)
    for i in range(lo_i, hi_i + 1):
        for j in range(lo_j, hi_j + 1):
            a, b = (i, j) in cells, (i + 1, j + 1) in cells
            c, d = (i + 1, j) in cells, (i, j + 1) in cells
            if (a and b and not c and not d) or (c and d and not a and not b):
                return False
    return True


def trace(cells):
    nxt = {}
    for i, j in cells:
        if (i, j - 1) not in cells:
            nxt[(i, j)] = (i + 1, j)
        if (i + 1, j) not in cells:
            nxt[(i + 1, j)] = (i + 1, j + 1)
        if (i, j + 1) not in cells:
            nxt[(i + 1, j + 1)] = (i, j + 1)
        if (i - 1, j) not in cells:
            nxt[(i, j + 1)] = (i, j)
    start = min(nxt)
    ring, v = [start], nxt[start]
    while v != start:
        ring.append(v)
        v = nxt[v]
    assert len(ring) == len(nxt)  # one boundary loop
    return ring


def point_in_polygon(pt, ring):
    """Exact, boundary included.  pt and ring in the same (integer or Fraction) coordinates."""
    x, y = pt
    inside = False
    n = len(ring)
    for k in range(n):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
        if min(x0, x1) <= x <= max(x0, x1) and min(y0, y1) <= y <= max(y0, y1):
            return True  # on an (axis-parallel) edge
        if x0 == x1 and x0 > x and min(y0, y1) <= y < max(y0, y1):
            inside = not inside
    return inside


def snake(rng, max_steps=20):
    """A random corridor of unit cells, each new cell touching only the previous one: mostly not
    x-monotone (spirals, combs, zigzags), unlike most random polyominoes. It may still pinch at a
    corner: check it with valid_polyomino."""
    cur = (0, 0)
    cells = [cur]
    for _ in range(rng.randint(3, max_steps)):
        options = []
        for d in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            n = (cur[0] + d[0], cur[1] + d[1])
            if n in cells:
                continue
            touching = [m for m in ((n[0] + 1, n[1]), (n[0] - 1, n[1]), (n[0], n[1] + 1),
                                    (n[0], n[1] - 1)) if m in cells]  # fmt: skip
            if touching == [cur]:
                options.append(n)
        if not options:
            break
        cur = rng.choice(options)
        cells.append(cur)
    return set(cells)


def cells_of_ring(ring):
    """Rank-compress an orthogonal ring onto the unit grid: (cells, ring in ranks, X, Y)."""
    X = sorted({x for x, _ in ring})
    Y = sorted({y for _, y in ring})
    rx = {x: i for i, x in enumerate(X)}
    ry = {y: j for j, y in enumerate(Y)}
    rr = [(rx[x], ry[y]) for x, y in ring]
    twice = [(2 * a, 2 * b) for a, b in rr]
    cells = {(i, j) for i in range(len(X) - 1) for j in range(len(Y) - 1)
             if point_in_polygon((2 * i + 1, 2 * j + 1), twice)}  # fmt: skip
    return cells, rr, X, Y
