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
"""

from __future__ import annotations

from typing import List, Literal, Sequence, Tuple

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


def office_plan(n_vertices: int, rng: np.random.Generator, layout: Layout,
                door_widths: Sequence[int]) -> np.ndarray:
    """A plan of about n_vertices vertices (8 per room, 0.8 rooms per bay)."""
    doors = np.asarray(door_widths, dtype=np.int64)
    bay = _bay(door_widths)
    rooms = max(1, n_vertices // 8)
    bays_needed = int(rooms / 0.8) + 1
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
    walls = _main_walls(span, ups, downs)
    ring = np.concatenate([_wall(s, h, ln, rng, doors, bay) for s, h, ln in walls])
    return _without_collinear(ring)
