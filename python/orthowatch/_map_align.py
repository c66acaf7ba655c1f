"""read_map(align="auto"): the dominant wall direction of a map's free cells, and a conservative
resampling of them into that frame (a cell is free only if every map cell it overlaps is)."""

from __future__ import annotations

import math
from typing import Sequence, Tuple

import numpy as np


# ---------------------------------------------------------------------------------------------
# align="auto": the dominant wall direction, and a conservative resampling into its frame.
# ---------------------------------------------------------------------------------------------

# The wall direction is the angle at which the cell edges between free and not-free cells,
# projected onto the two normals of the direction, pile up most sharply (the projection-profile
# method): a straight wall at that angle projects onto a narrow peak, a curved wall or speckles
# onto a spread that hardly changes with the angle. The profile is binned at half a cell with
# linear weights and smoothed by a Gaussian of one bin, so that its sharpness (the sum of squared
# bins) varies smoothly with the angle and does not depend on where a peak falls in its bin.
_COARSE_STEP, _FINE_STEP = 0.5, 0.05  # degrees
_COARSE_POINTS, _FINE_POINTS = 20_000, 100_000  # edges sampled (every k-th) per search
_BIN = 0.5  # cells
# A direction stands out when its score rises above the median score of all directions by this
# many times the median's own rise above the lowest: straight-walled maps measure 19 to 180,
# a round hall with a small annex 1 to 9 (and is off by up to 28 degrees below 4).
_CONFIDENCE = 4.0
_SMOOTH = np.exp(-0.5 * np.arange(-3, 4, dtype=np.float64) ** 2)
_SMOOTH /= _SMOOTH.sum()
_SAT_SLACK = 1e-9  # cell units: a near-touch counts as an overlap (the safe side)


def _boundary_edges(free: np.ndarray) -> np.ndarray:
    """The midpoints (x, y), in cells, of the cell edges between free and not-free cells."""
    p = np.pad(free, 1)
    rows, cols = np.nonzero(p[1:, 1:-1] != p[:-1, 1:-1])  # below row r, in column c
    horizontal = np.column_stack([cols + 0.5, rows.astype(np.float64)])
    rows, cols = np.nonzero(p[1:-1, 1:] != p[1:-1, :-1])  # left of column c, in row r
    vertical = np.column_stack([cols.astype(np.float64), rows + 0.5])
    points = np.vstack([horizontal, vertical])
    centred: np.ndarray = points - points.mean(axis=0)
    return centred


def _sharpness(offsets: np.ndarray) -> float:
    t = offsets / _BIN
    low = np.floor(t)
    weight = t - low
    index = (low - low.min()).astype(np.int64)
    size = int(index.max()) + 2
    profile = (np.bincount(index, weights=1.0 - weight, minlength=size)
               + np.bincount(index + 1, weights=weight, minlength=size))
    profile = np.convolve(profile, _SMOOTH)
    return float(np.dot(profile, profile))


def _score(points: np.ndarray, degrees: float) -> float:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return (_sharpness(-s * points[:, 0] + c * points[:, 1])
            + _sharpness(c * points[:, 0] + s * points[:, 1]))


def _best_angle(points: np.ndarray, angles: np.ndarray, limit: int) -> Tuple[float, np.ndarray]:
    sample = points[::max(1, len(points) // limit)]
    scores = np.array([_score(sample, float(a)) for a in angles])
    return float(angles[int(np.argmax(scores))]), scores


def dominant_angle(free: np.ndarray) -> float:
    """The dominant direction of the walls modulo 90 degrees, in [-45, 45), counter-clockwise
    in the grid convention (rows upwards): the free cells' boundary edges projected onto the
    direction's normals pile up most sharply (see above). A coarse search every 0.5 degrees,
    then a fine one every 0.05 degrees around the best, refined by a parabola through the best
    three scores. 0 when no direction stands out (``_CONFIDENCE``)."""
    points = _boundary_edges(free)
    if len(points) == 0:
        return 0.0
    coarse, scores = _best_angle(points, np.arange(-45.0, 45.0, _COARSE_STEP), _COARSE_POINTS)
    median = float(np.median(scores))
    if scores.max() - median < _CONFIDENCE * (median - scores.min()):
        return 0.0  # no direction stands out: curved walls only, or too few walls
    fine = coarse + np.arange(-1.5 * _COARSE_STEP, 1.5 * _COARSE_STEP + 1e-9, _FINE_STEP)
    best, scores = _best_angle(points, fine, _FINE_POINTS)
    k = int(np.argmax(scores))
    if 0 < k < len(scores) - 1:
        before, top, after = scores[k - 1], scores[k], scores[k + 1]
        curvature = before - 2 * top + after
        if curvature < 0:
            best += 0.5 * (before - after) / curvature * _FINE_STEP
    return (best + 45.0) % 90.0 - 45.0


def _snapped(angle: float, free: np.ndarray) -> float:
    """0 when the walls, turned by the angle, move by less than one cell across the whole free
    space: they are then axis-parallel at the grid's own precision (at most one step per
    wall), and turning would cost the band of a cell that the conservative resampling loses
    along every wall."""
    rows = np.flatnonzero(free.any(axis=1))
    cols = np.flatnonzero(free.any(axis=0))
    extent = math.hypot(rows[-1] - rows[0] + 1, cols[-1] - cols[0] + 1) if rows.size else 0.0
    return 0.0 if extent * math.sin(math.radians(abs(angle))) < 1.0 else angle


def _aligned_cells(free: np.ndarray, angle: float) -> Tuple[np.ndarray, int, int]:
    """The grid turned by ``angle`` degrees about its origin, resampled conservatively.

    Cell (I, J) of the turned grid is the unit square [J, J + 1] x [I, I + 1] of the turned
    frame; in the grid's frame it is that square turned by ``angle``. It is free iff every cell
    of ``free`` whose square meets it (separating-axis test on both squares' axes, touching
    counted as meeting) is free, and cells off the grid are not free: the free region of the
    turned grid lies inside the free region of the map. Returns the cells and the turned
    grid's (row, column) offsets (I0, J0) of its row and column 0.
    """
    c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    rows, cols = np.flatnonzero(free.any(axis=1)), np.flatnonzero(free.any(axis=0))
    corners = np.array([(cols[0], rows[0]), (cols[-1] + 1, rows[0]),
                        (cols[0], rows[-1] + 1), (cols[-1] + 1, rows[-1] + 1)], float)
    turned = corners @ np.array([[c, -s], [s, c]])  # R(-angle) applied to each (u, v)
    j0, j1 = int(math.floor(turned[:, 0].min())), int(math.ceil(turned[:, 0].max()))
    i0, i1 = int(math.floor(turned[:, 1].min())), int(math.ceil(turned[:, 1].max()))
    padded = np.pad(free, 1)  # off the grid = not free
    blocked = np.pad(np.cumsum(np.cumsum(~padded, axis=0, dtype=np.int64), axis=1),
                     ((1, 0), (1, 0)))  # prefix sums of the cells that are not free
    out = np.zeros((i1 - i0) * (j1 - j0), dtype=bool)
    chunk = 1_000_000
    for start in range(0, len(out), chunk):
        flat = np.arange(start, min(start + chunk, len(out)))
        I = (i0 + flat // (j1 - j0)).astype(np.float64)
        J = (j0 + flat % (j1 - j0)).astype(np.float64)
        out[flat] = _turned_cells_free(padded, blocked, I, J, c, s)
    return out.reshape(i1 - i0, j1 - j0), i0, j0


def _interval(base: np.ndarray, offsets: Sequence[float]) -> Tuple[np.ndarray, np.ndarray]:
    return base + min(offsets), base + max(offsets)


def _box_blocked(blocked: np.ndarray, a0: np.ndarray, a1: np.ndarray, b0: np.ndarray,
                 b1: np.ndarray) -> np.ndarray:
    """How many cells in columns a0..a1 and rows b0..b1 (inclusive, grid indices; off the grid
    clipped to the padding) are not free."""
    h, w = blocked.shape[0] - 1, blocked.shape[1] - 1  # the padded grid's size
    lo_a, hi_a = np.clip(a0 + 1, 0, w), np.clip(a1 + 2, 0, w)
    lo_b, hi_b = np.clip(b0 + 1, 0, h), np.clip(b1 + 2, 0, h)
    count: np.ndarray = (blocked[hi_b, hi_a] - blocked[lo_b, hi_a] - blocked[hi_b, lo_a]
                         + blocked[lo_b, lo_a])
    return count


def _turned_cells_free(padded: np.ndarray, blocked: np.ndarray, I: np.ndarray, J: np.ndarray,
                       c: float, s: float) -> np.ndarray:
    """_aligned_cells for the turned cells (I, J) (flat arrays)."""
    # The turned cell's image in pixel units: corner (u, v) = R(angle) (J, I); its bounding
    # box, widened by the slack, spans at most 3 pixels each way (it is at most sqrt 2 wide).
    u_lo, u_hi = _interval(c * J - s * I, (0.0, c, -s, c - s))
    v_lo, v_hi = _interval(s * J + c * I, (0.0, s, c, s + c))
    a0 = np.floor(u_lo - _SAT_SLACK).astype(np.int64)
    b0 = np.floor(v_lo - _SAT_SLACK).astype(np.int64)
    a1 = np.floor(u_hi + _SAT_SLACK).astype(np.int64)
    b1 = np.floor(v_hi + _SAT_SLACK).astype(np.int64)
    # Most cells are decided by their box alone: free if every pixel in it is free, not free
    # if none is; only cells near a wall need the exact test.
    count = _box_blocked(blocked, a0, a1, b0, b1)
    ok: np.ndarray = count == 0
    near = np.flatnonzero(~ok & (count < (a1 - a0 + 1) * (b1 - b0 + 1)))
    if len(near):
        ok[near] = _meets_only_free(padded, I[near], J[near], c, s, u_lo[near], u_hi[near],
                                    v_lo[near], v_hi[near], a0[near], b0[near])
    return ok


def _meets_only_free(padded: np.ndarray, I: np.ndarray, J: np.ndarray, c: float, s: float,
                     u_lo: np.ndarray, u_hi: np.ndarray, v_lo: np.ndarray, v_hi: np.ndarray,
                     a0: np.ndarray, b0: np.ndarray) -> np.ndarray:
    """Does every pixel the turned cell meets hold a free cell? (Separating axes: the
    pixel's and the cell's; touching counts as meeting.)"""
    ok = np.ones(len(I), dtype=bool)
    height, width = padded.shape[0] - 2, padded.shape[1] - 2
    for da in range(3):
        for db in range(3):
            a, b = a0 + da, b0 + db
            meets = (a < u_hi + _SAT_SLACK) & (a + 1 > u_lo - _SAT_SLACK)
            meets &= (b < v_hi + _SAT_SLACK) & (b + 1 > v_lo - _SAT_SLACK)
            # The pixel's square in the turned frame: corner (J', I') = R(-angle) (a, b).
            j_lo, j_hi = _interval(c * a + s * b, (0.0, c, s, c + s))
            i_lo, i_hi = _interval(-s * a + c * b, (0.0, -s, c, c - s))
            meets &= (j_lo < J + 1 + _SAT_SLACK) & (j_hi > J - _SAT_SLACK)
            meets &= (i_lo < I + 1 + _SAT_SLACK) & (i_hi > I - _SAT_SLACK)
            pixel_free = padded[np.clip(b, -1, height) + 1, np.clip(a, -1, width) + 1]
            ok &= ~meets | pixel_free
    return ok
