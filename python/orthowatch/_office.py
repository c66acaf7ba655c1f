"""``generate(n, kind="office")``: seeded office floor plans, vectorised.

A plan is a main corridor (width ``_CORRIDOR``) along x, with branch corridors going up and
down from it (``layout``: "straight" has none, "L" one at the right end, "U" one at each end,
"tree" several at random slots, up or down), and rooms off both sides of every corridor wall,
each behind a door opening of one of ``door_widths``.

Every wall is traversed counter-clockwise (the floor on the left), and its rooms hang to the
right of it. A room in bay k of a wall (bays of ``_BAY`` units, in the wall's own frame with the
wall from (0, 0) to (L, 0) and the outside at y < 0) is a neck of one unit (the wall's
thickness) under the door [a, b] and a room box [c, d] x [-1 - depth, -1] with c < a and b < d:
8 vertices. Rooms stay ``_MARGIN`` units clear of the ends of their wall, and branches are
``_SLOT`` units apart, so no two rooms meet and no room meets a corridor: the ring is simple
by construction (the tests check it).

With ``holes=k >= 1`` (``office_plan_with_holes``; ``holes=0`` is the plan above, untouched)
the left end of the main corridor opens into a west wing: c = ceil(k / 50) cloisters in a row,
each a box whose ring of width ``_LOOP`` is floor, joined by connector corridors of width
``_CORRIDOR``. The box's inside is a courtyard: a hole, traversed clockwise (the floor on the
left) by the same wall machinery, so rooms also hang into it from the cloister. The other holes
are islands and pillars (a third islands), each placed inside a host: a box of floor whose open
inside is in the polygon's interior, hosts with pairwise disjoint insides:

* pillars: 1 x 1 squares on the middle line of a corridor strip (main corridor, branches,
  connectors: the box [0, L] x [0, 3] of a corridor, in cells of pitch 2), or 1 x 1 and 2 x 2
  squares in a room of depth >= 3;
* islands: rectangles and L, U and T blocks of up to 8 x 6 in the four arms of a cloister
  (arms of width 8, in cells of ``_CELL`` units along them, one island at most per cell);
* courtyards: the boxes inside the cloisters, 2 M + 1..3 bays wide (more if their arms need
  room for islands) and 2 M + 1..2 bays high.

Why nothing touches: a pillar or island keeps one unit from every side of its host box (its
room box, the strip, the arm), and one unit from the next cell in the host, so it is at least
one unit from the polygon's boundary (which lies outside the host's open inside) and at least
two from any hole in another host. The courtyards' own walls bound the cloister arms, and their
rooms hang inside the courtyard, away from the arms. The west wing's rooms lie west of
x = -10 and the main layout's east of x = -8 (the U's left branch has rooms down to x = -7);
connectors (at least ``_CONNECT`` long) keep the rooms of neighbouring cloisters apart, and at
every corner rooms keep ``_MARGIN`` from the corner as in the hole-free plans, so the rings are
simple and disjoint. All coordinates are integers, so disjoint rings are >= 1 apart.

The vertex count is exact with holes: the skeleton's corners (8 per cloister plus 0, 2, 6 or 4
for the layouts "straight", "L", "U", "tree", 4 more per extra tree branch), 4 per pillar and
courtyard, 4, 6 or 8 per island, 8 per room (the rooms go into bays drawn without replacement
from all walls, outer and courtyard), and the rest, 0, 2, 4 or 6, as a staircase of unit steps
at the south-west corner of the first courtyard.
"""

from __future__ import annotations

from typing import Dict, List, Literal, Sequence, Tuple, Union

import numpy as np

Layout = Literal["straight", "L", "U", "tree"]

_CORRIDOR = 3  # corridor width
_MAX_DEPTH = 6  # room depth 2.._MAX_DEPTH
_MARGIN = _MAX_DEPTH + 3  # rooms keep this far from the ends of their wall
_ROOM_EXTRA = 5  # room width = door + 2 + (0.._ROOM_EXTRA)


def _bay(door_widths: Sequence[int]) -> int:
    return max(door_widths) + 2 + _ROOM_EXTRA + 2


def _rooms(length: int, rng: np.random.Generator, door_widths: np.ndarray,
           bay: int) -> np.ndarray:
    """The 8 vertices of each room along a wall of this length, in the wall's frame."""
    bays = max(0, (length - 2 * _MARGIN) // bay)
    if bays == 0:
        return np.empty((0, 2), dtype=np.int64)
    used = np.flatnonzero(rng.random(bays) < 0.8)
    k = len(used)
    door = door_widths[rng.integers(0, len(door_widths), size=k)]
    width = door + 2 + rng.integers(0, _ROOM_EXTRA + 1, size=k)
    depth = rng.integers(2, _MAX_DEPTH + 1, size=k)
    c = _MARGIN + used * bay + 1
    d = c + width
    a = c + 1 + (rng.random(k) * (width - door - 1)).astype(np.int64)  # c < a, a + door < d
    b = a + door
    far = -1 - depth
    ones = np.full(k, -1)
    zeros = np.zeros(k, dtype=np.int64)
    xs = np.stack([a, a, c, c, d, d, b, b], axis=1)
    ys = np.stack([zeros, ones, ones, far, far, ones, ones, zeros], axis=1)
    return np.stack([xs, ys], axis=2).reshape(-1, 2).astype(np.int64)


# Unit direction of travel and the inward normal (on the left) for each heading.
_HEADINGS = {"+x": ((1, 0), (0, 1)), "-x": ((-1, 0), (0, -1)),
             "+y": ((0, 1), (-1, 0)), "-y": ((0, -1), (1, 0))}


def _wall(start: Tuple[int, int], heading: str, length: int, rng: np.random.Generator,
          door_widths: np.ndarray, bay: int) -> np.ndarray:
    """The wall's start point and its rooms, in plan coordinates."""
    (ux, uy), (vx, vy) = _HEADINGS[heading]
    local = _rooms(length, rng, door_widths, bay)
    x = start[0] + local[:, 0] * ux + local[:, 1] * vx
    y = start[1] + local[:, 0] * uy + local[:, 1] * vy
    return np.concatenate([[start], np.stack([x, y], axis=1)]).astype(np.int64)


def _branch_walls(x0: int, y0: int, up: bool, length: int) -> List["Wall"]:
    """The three walls of a branch of this length leaving the main corridor at x0 (its left
    side for a branch down, its right side for one up), y0 the main wall's height."""
    w = _CORRIDOR
    if up:
        return [((x0, y0), "+y", length), ((x0, y0 + length), "-x", w),
                ((x0 - w, y0 + length), "-y", length)]
    return [((x0, y0), "-y", length), ((x0, y0 - length), "+x", w),
            ((x0 + w, y0 - length), "+y", length)]


Wall = Tuple[Tuple[int, int], str, int]  # start, heading, length


def _main_walls(span: int, ups: List[Tuple[int, int]],
                downs: List[Tuple[int, int]]) -> List[Wall]:
    """Walls counter-clockwise: the bottom side left to right with the branches down, the
    right end, the top side right to left with the branches up, the left end."""
    w = _CORRIDOR
    walls: List[Wall] = []
    x = 0
    for at, length in sorted(downs):
        walls.append(((x, 0), "+x", at - x))
        walls += _branch_walls(at, 0, False, length)
        x = at + w
    walls.append(((x, 0), "+x", span - x))
    walls.append(((span, 0), "+y", w))
    x = span
    for at, length in sorted(ups, reverse=True):  # `at` is the branch's left side
        walls.append(((x, w), "-x", x - (at + w)))
        walls += _branch_walls(at + w, w, True, length)
        x = at
    walls.append(((x, w), "-x", x))
    walls.append(((0, w), "-y", w))
    return [wall for wall in walls if wall[2] > 0]


def _without_collinear(ring: np.ndarray) -> np.ndarray:
    """Drops repeated points and middle points of straight runs (flush branches make them)."""
    keep = np.any(ring != np.roll(ring, 1, axis=0), axis=1)
    ring = ring[keep]
    before, after = np.roll(ring, 1, axis=0), np.roll(ring, -1, axis=0)
    straight = ((before[:, 0] == ring[:, 0]) & (ring[:, 0] == after[:, 0])) | (
        (before[:, 1] == ring[:, 1]) & (ring[:, 1] == after[:, 1]))
    return np.ascontiguousarray(ring[~straight])


def _corridors(bays_needed: int, rng: np.random.Generator, layout: Layout,
               bay: int) -> Tuple[int, List[Tuple[int, int]], List[Tuple[int, int]]]:
    """The main corridor's length and the branches (left side, length) going up and down."""
    slot = _CORRIDOR + 2 * _MARGIN + 2 * bay  # main-corridor length per branch slot
    branches = {"straight": 0, "L": 1, "U": 2}.get(layout, max(1, int(np.sqrt(bays_needed / 4))))
    ups: List[Tuple[int, int]] = []
    downs: List[Tuple[int, int]] = []
    if layout == "tree":
        # The main corridor has two bays a side between branches; the branches share the rest.
        per_wall = max(0, bays_needed - 4 * (branches + 1)) // (2 * branches)
        span = (branches + 1) * slot
        lengths = 2 * _MARGIN + bay * (per_wall + rng.integers(-(per_wall // 2),
                                                               per_wall // 2 + 1, size=branches))
        up = rng.random(branches) < 0.5
        at = slot * (1 + np.arange(branches))
        ups = [(int(a), int(ln)) for a, ln, u in zip(at, lengths, up) if u]
        downs = [(int(a), int(ln)) for a, ln, u in zip(at, lengths, up) if not u]
    else:
        # Two walls of the main corridor and two of each branch, with as many bays each.
        per_wall = max(1, bays_needed // (2 + 2 * branches))
        span = 2 * _MARGIN + per_wall * bay + 2 * _CORRIDOR
        length = 2 * _MARGIN + per_wall * bay
        if branches >= 1:
            ups.append((span - _CORRIDOR, length))
        if branches == 2:
            ups.append((0, length))
    return span, ups, downs


def office_plan(n_vertices: int, rng: np.random.Generator, layout: Layout,
                door_widths: Sequence[int]) -> np.ndarray:
    """A plan of about n_vertices vertices (8 per room, 0.8 rooms per bay), without holes."""
    doors = np.asarray(door_widths, dtype=np.int64)
    bay = _bay(door_widths)
    rooms = max(1, n_vertices // 8)
    bays_needed = int(rooms / 0.8) + 1
    span, ups, downs = _corridors(bays_needed, rng, layout, bay)
    walls = _main_walls(span, ups, downs)
    ring = np.concatenate([_wall(s, h, ln, rng, doors, bay) for s, h, ln in walls])
    return _without_collinear(ring)


# --------------------------------------------------------------------------------------------
# Plans with holes: pillars, islands and courtyards
# --------------------------------------------------------------------------------------------

_LOOP = 8  # width of a cloister, the corridor around a courtyard
_CELL = 9  # cloister arms are cut into cells of this length, at most one island in each
_ISLAND_LONG = (3, _CELL - 1)  # island extent along its arm
_ISLAND_SHORT = (2, _LOOP - 2)  # and across it: at least one unit from both sides of the arm
_CONNECT = 2 * _MARGIN  # connector corridor between two cloisters (long enough: rooms clear)
_HOLES_PER_COURTYARD = 50
_LAYOUT_EXTRA = {"straight": 0, "L": 2, "U": 6, "tree": 4}  # outer corners beyond 8 a cloister
_SHAPE_VERTICES = np.array([4, 6, 8, 8], dtype=np.int64)  # rectangle, L, U, T

# Unit direction and inward normal (the floor's side) per heading index, as in _HEADINGS.
_HEADING_INDEX = {"+x": 0, "+y": 1, "-x": 2, "-y": 3}
_U = np.array([_HEADINGS[h][0] for h in ("+x", "+y", "-x", "-y")], dtype=np.int64)
_V = np.array([_HEADINGS[h][1] for h in ("+x", "+y", "-x", "-y")], dtype=np.int64)

Box = Tuple[int, int, int, int]  # x0, y0, x1, y1


def hole_counts(holes: int) -> Tuple[int, int, int]:
    """(courtyards, islands, pillars) for this many holes: one courtyard per 50 holes (at least
    one), a third of the rest islands (rounded up), the others pillars."""
    courtyards = -(-holes // _HOLES_PER_COURTYARD)
    rest = holes - courtyards
    islands = (rest + 2) // 3
    return courtyards, islands, rest - islands


def min_vertices(holes: int, layout: Layout) -> int:
    """The smallest total vertex count of a plan with holes: no rooms, rectangular islands."""
    return 4 * holes + 8 * hole_counts(holes)[0] + _LAYOUT_EXTRA[layout]


def _west_wing(g0: int, boxes: List[Box]) -> List[Wall]:
    """Walls (counter-clockwise) of the cloisters west of the main corridor, replacing its left
    end: from (0, w) the connectors' and cloisters' upper walls westwards, the last cloister's
    west wall, then the lower walls eastwards back to (0, 0). Cloister j is the box
    boxes[j] = [X0, X1] x [Y0, Y1] with Y0 < 0 and w < Y1; connector j runs from X1_j east to
    the previous cloister's X0 (to x = 0 for j = 0), along y in [0, w]."""
    w = _CORRIDOR
    east = [0] + [b[0] for b in boxes[:-1]]
    top: List[Wall] = []
    bottom: List[Wall] = []
    last = len(boxes) - 1
    for j, (x0, y0, x1, y1) in enumerate(boxes):
        top += [((east[j], w), "-x", east[j] - x1), ((x1, w), "+y", y1 - w),
                ((x1, y1), "-x", x1 - x0), ((x0, y1), "-y", (y1 - w) if j < last else (y1 - y0))]
        low: List[Wall] = [] if j == last else [((x0, 0), "-y", -y0)]
        low += [((x0, y0), "+x", x1 - x0), ((x1, y0), "+y", -y0), ((x1, 0), "+x", east[j] - x1)]
        bottom = low + bottom
    return top + bottom


def _courtyard_walls(box: Box) -> List[Wall]:
    """The courtyard inside a cloister box, clockwise (the floor on the left): up its west side,
    east along the top, down, west along the bottom."""
    x0, y0, x1, y1 = box[0] + _LOOP, box[1] + _LOOP, box[2] - _LOOP, box[3] - _LOOP
    return [((x0, y0), "+y", y1 - y0), ((x0, y1), "+x", x1 - x0),
            ((x1, y1), "-y", y1 - y0), ((x1, y0), "-x", x1 - x0)]


def _corners(walls: List[Wall]) -> int:
    """Vertices of a ring of these walls without rooms: a wall start is a corner unless the wall
    goes on straight from the previous one."""
    headings = [h for _, h, _ in walls]
    return sum(h != p for h, p in zip(headings, headings[-1:] + headings[:-1]))


def _rings(walls: List[Wall], starts: List[int], rng: np.random.Generator, doors: np.ndarray,
           bay: int, n_rooms: int) -> Tuple[List[np.ndarray], np.ndarray]:
    """The rings of these walls (ring r is walls[starts[r]:starts[r + 1]]), with n_rooms rooms
    in bays drawn uniformly without replacement from all walls' bays (vectorised, one room per
    bay as in _rooms). Also each room's inner box shrunk by one unit, (x0, y0, x1, y1)."""
    start = np.array([s for s, _, _ in walls], dtype=np.int64).reshape(-1, 2)
    heading = np.array([_HEADING_INDEX[h] for _, h, _ in walls], dtype=np.int64)
    length = np.array([ln for _, _, ln in walls], dtype=np.int64)
    bays = np.maximum(0, (length - 2 * _MARGIN) // bay)
    first_bay = np.concatenate(([0], np.cumsum(bays)))
    used = np.sort(rng.choice(int(first_bay[-1]), size=n_rooms, replace=False))
    wall = np.searchsorted(first_bay, used, side="right") - 1
    k = n_rooms
    door = doors[rng.integers(0, len(doors), size=k)]
    width = door + 2 + rng.integers(0, _ROOM_EXTRA + 1, size=k)
    depth = rng.integers(2, _MAX_DEPTH + 1, size=k)
    c = _MARGIN + (used - first_bay[wall]) * bay + 1
    d = c + width
    a = c + 1 + (rng.random(k) * (width - door - 1)).astype(np.int64)  # c < a, a + door < d
    b = a + door
    far = -1 - depth
    ones = np.full(k, -1, dtype=np.int64)
    zeros = np.zeros(k, dtype=np.int64)
    lx = np.stack([a, a, c, c, d, d, b, b], axis=1)
    ly = np.stack([zeros, ones, ones, far, far, ones, ones, zeros], axis=1)
    u, v, s = _U[heading[wall]], _V[heading[wall]], start[wall]
    rooms = s[:, None, :] + lx[:, :, None] * u[:, None, :] + ly[:, :, None] * v[:, None, :]
    inner_a = s + (c + 1)[:, None] * u - depth[:, None] * v
    inner_b = s + (d - 1)[:, None] * u - 2 * v
    inner = np.concatenate([np.minimum(inner_a, inner_b), np.maximum(inner_a, inner_b)], axis=1)
    # Wall w's start, then its rooms in bay order: room r (sorted) is 8 rows from row w + 1 + 8 r.
    per_wall = np.bincount(wall, minlength=len(walls))
    row = np.concatenate(([0], np.cumsum(1 + 8 * per_wall)))
    out = np.empty((int(row[-1]), 2), dtype=np.int64)
    out[row[:-1]] = start
    out[(wall + 1 + 8 * np.arange(k))[:, None] + np.arange(8)] = rooms
    bounds = row[list(starts) + [len(walls)]]
    return [out[bounds[r]:bounds[r + 1]] for r in range(len(starts))], inner


def _staircase(x: int, y: int, steps: int) -> np.ndarray:
    """2 steps + 1 points replacing the corner (x, y) of a courtyard (its south-west corner,
    reached going west and left going north): unit steps from (x + steps, y) to (x, y + steps)."""
    t = np.arange(1, steps + 1)
    pts = np.empty((2 * steps + 1, 2), dtype=np.int64)
    pts[0] = (x + steps, y)
    pts[1::2, 0], pts[1::2, 1] = x + steps - t + 1, y + t
    pts[2::2, 0], pts[2::2, 1] = x + steps - t, y + t
    return pts


def _strip_cells(strips: np.ndarray, pitch: int) -> Tuple[np.ndarray, np.ndarray]:
    """Strips (x0, y0, x1, y1, axis) are boxes of floor, axis 0 along x, 1 along y. Each is cut,
    one unit in from its ends, into cells of `pitch` units along its axis; returns each cell's
    strip and position (the cell starts at strip start + 1 + position * pitch)."""
    along = np.where(strips[:, 4] == 0, strips[:, 2] - strips[:, 0], strips[:, 3] - strips[:, 1])
    cells = np.maximum(0, (along - 1) // pitch)  # (along - 2 + 1) // pitch
    first = np.concatenate(([0], np.cumsum(cells)))
    strip = np.repeat(np.arange(len(strips)), cells)
    return strip, np.arange(int(first[-1])) - first[strip]


def _squares(x: np.ndarray, y: np.ndarray, size: np.ndarray) -> np.ndarray:
    """Clockwise squares [x, x + size] x [y, y + size]: (m, 4, 2)."""
    xs = np.stack([x, x, x + size, x + size], axis=1)
    ys = np.stack([y, y + size, y + size, y], axis=1)
    return np.stack([xs, ys], axis=2)


def _island_shapes(shape: np.ndarray, long: np.ndarray, short: np.ndarray,
                   rng: np.random.Generator) -> List[np.ndarray]:
    """Clockwise islands in the box [0, long] x [0, short], by shape: 0 the box, 1 an L (one
    corner cut), 2 a U (a notch in the top side), 3 a T (both top corners cut); then flipped at
    random (a flip reverses the order, keeping them clockwise). One (m, v, 2) array per shape."""
    k = len(shape)
    cut_x = 1 + (rng.random(k) * (long - 1)).astype(np.int64)  # 1 .. long - 1
    cut_y = 1 + (rng.random(k) * (short - 1)).astype(np.int64)  # 1 .. short - 1
    left = 1 + (rng.random(k) * (long - 2)).astype(np.int64)  # 1 .. long - 2
    right = left + 1 + (rng.random(k) * (long - 1 - left)).astype(np.int64)  # left + 1 .. long - 1
    flip_x, flip_y = rng.random(k) < 0.5, rng.random(k) < 0.5
    a, b, ya = long, short, short - cut_y
    z = np.zeros(k, dtype=np.int64)
    points = [
        [(z, z), (z, b), (a, b), (a, z)],
        [(z, z), (z, b), (a - cut_x, b), (a - cut_x, ya), (a, ya), (a, z)],
        [(z, z), (z, b), (left, b), (left, ya), (right, ya), (right, b), (a, b), (a, z)],
        [(z, z), (z, ya), (left, ya), (left, b), (right, b), (right, ya), (a, ya), (a, z)],
    ]
    out = []
    for kind, pts in enumerate(points):
        m = shape == kind
        ring = np.stack([np.stack([px[m], py[m]], axis=1) for px, py in pts], axis=1)
        fx, fy = flip_x[m], flip_y[m]
        ring[..., 0] = np.where(fx[:, None], long[m][:, None] - ring[..., 0], ring[..., 0])
        ring[..., 1] = np.where(fy[:, None], short[m][:, None] - ring[..., 1], ring[..., 1])
        out.append(np.where((fx != fy)[:, None, None], ring[:, ::-1], ring))
    return out


def office_plan_with_holes(n_vertices: int, holes: int, rng: np.random.Generator,
                           layout: Layout, door_widths: Sequence[int]
                           ) -> Dict[str, Union[np.ndarray, List[np.ndarray]]]:
    """A plan with exactly `holes` holes and exactly n_vertices vertices over all rings.

    n_vertices is even and >= min_vertices(holes, layout) (checked by the caller). The fixed
    part is the skeleton's corners, 4 per pillar and courtyard and 4, 6 or 8 per island; the
    rest is 8 per room, and the remainder mod 8 (0, 2, 4 or 6) is a staircase of unit steps at
    one corner of the first courtyard.
    """
    doors = np.asarray(door_widths, dtype=np.int64)
    bay = _bay(door_widths)
    n_court, n_island, n_pillar = hole_counts(holes)
    shape = rng.integers(0, 4, size=n_island)
    spare = n_vertices - min_vertices(holes, layout)
    bays_needed = int(spare // 8 / 0.8) + 1
    span, ups, downs = _corridors(bays_needed, rng, layout, bay)
    main = _main_walls(span, ups, downs)
    assert main[-1] == ((0, _CORRIDOR), "-y", _CORRIDOR)
    main = main[:-1]  # the left end: the west wing goes on from there

    # Cloister sizes: courtyards of 2 M + 1..2 bays high and wide enough that the four arms hold
    # 1.25 times their share of the islands, one in a cell.
    high = 2 * _MARGIN + bay * rng.integers(1, 3, size=n_court)
    wide_bays = rng.integers(1, 4, size=n_court)
    side_cells = (high - 1) // _CELL
    share = -(-5 * n_island // (4 * n_court)) + 1
    top_cells = np.maximum(0, -(-(share - 2 * side_cells) // 2))
    need = _CELL * top_cells + 1 - 2 * _LOOP - 2 * _MARGIN  # arm: (wide + 2 L - 1) // CELL cells
    wide = 2 * _MARGIN + bay * np.maximum(wide_bays, -(-need // bay))
    box_w, box_h = wide + 2 * _LOOP, high + 2 * _LOOP
    south = -((box_h - _CORRIDOR) // 2) + rng.integers(-3, 4, size=n_court)

    def boxes_for(g0: int) -> List[Box]:
        boxes: List[Box] = []
        x1 = -g0
        for j in range(n_court):
            x0 = x1 - int(box_w[j])
            boxes.append((x0, int(south[j]), x1, int(south[j] + box_h[j])))
            x1 = x0 - _CONNECT
        return boxes

    def layout_for(g0: int) -> Tuple[List[Wall], List[int], List[Box]]:
        boxes = boxes_for(g0)
        outer = [wl for wl in main + _west_wing(g0, boxes) if wl[2] > 0]
        walls = outer + [wl for box in boxes for wl in _courtyard_walls(box)]
        return walls, [0] + [len(outer) + 4 * j for j in range(n_court)], boxes

    def corridor_strips(boxes: List[Box]) -> np.ndarray:
        w = _CORRIDOR
        strips = [(0, 0, span, w, 0)]
        strips += [(at, -ln, at + w, 0, 1) for at, ln in downs]
        strips += [(at, w, at + w, w + ln, 1) for at, ln in ups]
        east = [0] + [b[0] for b in boxes[:-1]]
        strips += [(b[2], 0, e, w, 0) for b, e in zip(boxes, east)]
        return np.array(strips, dtype=np.int64)

    walls, starts, boxes = layout_for(_CONNECT)
    corners = _corners(walls[:starts[1]])
    fixed = corners + 4 * n_court + 4 * n_pillar
    if n_vertices - fixed - int(_SHAPE_VERTICES[shape].sum()) < 0:
        shape[:] = 0  # short of vertices: rectangular islands
    extra = n_vertices - fixed - int(_SHAPE_VERTICES[shape].sum())
    assert extra >= 0 and extra % 2 == 0, extra
    n_rooms, steps = extra // 8, extra % 8 // 2

    # The connector next to the main corridor grows (its walls get bays, its strip cells) until
    # the rooms fill at most 0.8 of the bays and the pillars at most half the corridor cells.
    length = np.array([ln for _, _, ln in walls])
    bays = int(np.maximum(0, (length - 2 * _MARGIN) // bay).sum())
    cells = len(_strip_cells(corridor_strips(boxes), 2)[0])
    more_bays = -(-max(0, -(-n_rooms * 5 // 4) - bays) // 2)
    more_cells = max(0, 2 * n_pillar - cells)
    g0 = max(_CONNECT, 2 * _MARGIN + bay * more_bays, _CONNECT + 2 * more_cells)
    walls, starts, boxes = layout_for(g0)

    rings, inner = _rings(walls, starts, rng, doors, bay, n_rooms)
    outer = _without_collinear(rings[0])
    courtyards = rings[1:]
    sw = courtyards[0][0]
    courtyards[0] = np.concatenate([_staircase(int(sw[0]), int(sw[1]), steps), courtyards[0][1:]])

    # Pillars: 1 x 1 in a cell of a corridor (pitch 2 along its middle line), or in a room of
    # depth >= 3 (2 x 2 if it fits, at random), anywhere in the room's box shrunk by one unit.
    strips = corridor_strips(boxes)
    strip, pos = _strip_cells(strips, 2)
    roomy = np.flatnonzero((inner[:, 2] > inner[:, 0]) & (inner[:, 3] > inner[:, 1]))
    pick = np.sort(rng.choice(len(strip) + len(roomy), size=n_pillar, replace=False))
    in_corridor = pick[pick < len(strip)]
    s, offset = strips[strip[in_corridor]], 2 * pos[in_corridor]
    px = s[:, 0] + 1 + np.where(s[:, 4] == 0, offset, 0)
    py = s[:, 1] + 1 + np.where(s[:, 4] == 0, 0, offset)
    box = inner[roomy[pick[pick >= len(strip)] - len(strip)]]
    fits2 = (box[:, 2] - box[:, 0] >= 2) & (box[:, 3] - box[:, 1] >= 2)
    size = np.where(fits2 & (rng.random(len(box)) < 0.5), 2, 1)
    rx = box[:, 0] + (rng.random(len(box)) * (box[:, 2] - box[:, 0] - size + 1)).astype(np.int64)
    ry = box[:, 1] + (rng.random(len(box)) * (box[:, 3] - box[:, 1] - size + 1)).astype(np.int64)
    pillars = np.concatenate([_squares(px, py, np.ones_like(px)), _squares(rx, ry, size)])

    # Islands: one per chosen cell of a cloister arm (the four sides of the ring between the
    # cloister box and the courtyard), at a random offset inside the cell.
    arms = []
    for x0, y0, x1, y1 in boxes:
        arms += [(x0, y0, x1, y0 + _LOOP, 0), (x0, y1 - _LOOP, x1, y1, 0),
                 (x0, y0 + _LOOP, x0 + _LOOP, y1 - _LOOP, 1),
                 (x1 - _LOOP, y0 + _LOOP, x1, y1 - _LOOP, 1)]
    arms_a = np.array(arms, dtype=np.int64)
    arm, cell = _strip_cells(arms_a, _CELL)
    chosen = rng.choice(len(arm), size=n_island, replace=False)
    arm, cell = arm[chosen], cell[chosen]
    long = rng.integers(_ISLAND_LONG[0], _ISLAND_LONG[1] + 1, size=n_island)
    short = rng.integers(_ISLAND_SHORT[0], _ISLAND_SHORT[1] + 1, size=n_island)
    off_long = 1 + cell * _CELL + (rng.random(n_island) * (_CELL - long)).astype(np.int64)
    off_short = 1 + (rng.random(n_island) * (_LOOP - 1 - short)).astype(np.int64)
    islands: List[np.ndarray] = []
    for kind, ring in enumerate(_island_shapes(shape, long, short, rng)):
        m = shape == kind
        a = arms_a[arm[m]]
        along_x = a[:, 4] == 0
        ox = a[:, 0] + np.where(along_x, off_long[m], off_short[m])
        oy = a[:, 1] + np.where(along_x, off_short[m], off_long[m])
        # Along y the local frame is transposed: a reflection, so the order is reversed.
        ring = np.where(along_x[:, None, None], ring, ring[:, ::-1, ::-1])
        ring = ring + np.stack([ox, oy], axis=1)[:, None, :]
        islands += list(np.ascontiguousarray(ring))

    hole_list = [np.ascontiguousarray(r) for r in courtyards] + islands + list(pillars)
    total = len(outer) + sum(len(h) for h in hole_list)
    assert total == n_vertices and len(hole_list) == holes, (total, len(hole_list))
    return {"vertices": outer, "holes": hole_list}
