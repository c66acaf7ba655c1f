"""Benchmark: ``python -m orthowatch.bench [--sizes 1000 10000 ...] [--repeat R]``.

For each size n it prints, measured in one fresh process per size (so that peak memory is that
size's own):

- ``cpp ms``: the C++ core alone (a timer around the core call inside the extension),
- ``python ms``: ``orthowatch.solve`` on a C-contiguous float64 array,
- ``ref ms``: the pure-Python reference sweep (n <= 10^5 only),
- ``sum ms``: one numpy pass (``np.sum``) over the same coordinate array,
- ``copy ms``: one copy of that array (``ndarray.copy``, 16 bytes a vertex): the work the
  bindings add by copying every input before they release the GIL (issue 23: another thread may
  write to the caller's array during the call), and ``copy %``, its share of ``python ms``,
- ``ratio``: python / sum, ``py/cpp``: python / cpp, ``ns/vertex``: cpp time per vertex,
- ``peak MB``: the process's peak resident memory.

Times are the minimum over repeats. Targets (issue 2): ratio <= 10 and py/cpp <= 1.3 for
n >= 10^5; ns/vertex flat within 2x from 10^4 to 10^7.

``python -m orthowatch.bench --path`` prints the solve time on snakes (path polygons that are not
x-monotone, ``generate(kind="snake")``) for n = 10^3 ... 10^6.

``python -m orthowatch.bench --optimal [--count C]`` prints, for n = 10^2 ... 10^7 and C generated
polygons each (C / 5 from 10^5; "rect", no start), how often the paper's route has more bends
than ``algorithm="optimal"`` (and how many more), how often it has as many bends but is longer
(and the mean relative excess), and both C++ times with the optimum's time per vertex; and the
time of ``algorithm="optimal"`` from the lowest vertex of the leftmost wall (a start that sees
all of P on one side of it: docs/theory/rect-start-in-box.md, Theorem 3). A second table does
the same under "axis" from that start (docs/theory/axis-start-on-wall.md, Theorem 4), the
paper's route also from it. A third does the same under "axis" without a start (Theorem 7, an exact polynomial programme, with a
step limit of 64 steps per vertex, raised from the default 2^25 so that 10^7 vertices are
measured; a size whose polygons all exceed it prints that they were refused). The last two do
the same from a start in neither of Theorem 3's boxes (an edge midpoint whose height is outside
both end walls' ranges), under "rect" (Theorem 9) and "axis" (Theorem 8): exact searches with
the default step limit, up to 10^5 vertices, the paper's route from the same start.

``python -m orthowatch.bench --plans FILE_OR_DIR [--visibility V]`` runs ``algorithm="auto"`` over
a collection of floor plans (the shared office plans, or a folder of GeoJSON / JSON files) and
prints per plan its vertices, bends, lower bound, whether it is proven optimal, the times and
whether ``verify`` accepts the route, then a summary (orthowatch/_plans_bench.py).

``python -m orthowatch.bench --holes`` compares office plans with holes against hole-free ones
of the same size: solve, bound and verify times (orthowatch/_holes_bench.py).

``python -m orthowatch.bench --grid [--sizes 1000 2000 4000]`` turns an n x n occupancy grid of a
generated building (rooms of 56 cells behind doors, walls 4 cells thick, pillars, laser noise,
unknown all round) into a polygon with ``orthowatch.from_occupancy_grid`` and prints its time
(target, issue 22: <= 1 s at 4000 x 4000), the core's share (``_core.occupancy_grid_pieces`` on
the mask), one ``np.sum`` pass over the same grid and the ratio of the two, the polygon's vertices
(all rings) and holes, the free pieces and the cells dropped at corner contacts.

``python -m orthowatch.bench --clearance [--count C]`` solves C generated 1,600-vertex office
plans (with 0 and 50 holes) for a robot of half-width 0.25 and 0.45 under both models and
verifies each route with its clearance (target, issue 22: solve + verify <= 2 s), printing the
bends, the unseen rectangles reported, both times and the solve's ratio to one np.sum pass.

``python -m orthowatch.bench --verify`` prints instead, for n = 10^2 ... 10^5, the time of
``orthowatch.verify`` (exact, CGAL) on the paper's route under both models (target: <= 2 s at
10^4 vertices, near-linear growth), with the route's size and time per vertex, and the same for
a route of one point, which leaves almost all of P unseen (issue 23: the exact uncovered region
and its area at 10^5 vertices), with the process's peak memory.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from fractions import Fraction
from typing import Callable, Dict, Iterator, List, Optional, Tuple

import numpy as np

from ._api import Visibility
from ._generate import Kind
from ._holes_bench import holes_table
from ._plans_bench import plans_table

DEFAULT_SIZES = [10**3, 10**4, 10**5, 10**6, 10**7]
REFERENCE_LIMIT = 10**5


def _best_of(repeat: int, fn: Callable[[], object]) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def _even_vertex_count(n: int) -> int:
    return max(6, n - (n % 2))


def measure_one(n: int, repeat: int, visibility: Visibility = "rect") -> Dict[str, float]:
    """Measures one size in this process."""
    from . import _core, reference, solve
    from ._generate import generate

    vertices = np.ascontiguousarray(generate(_even_vertex_count(n), seed=n), dtype=np.float64)
    reps = repeat if n < 10**6 else max(2, repeat // 3)
    cpp = min(_core.solve(vertices, visibility, "paper")[5] for _ in range(reps))
    python = _best_of(reps, lambda: solve(vertices, visibility=visibility, algorithm="paper"))
    numpy_sum = _best_of(reps * 3, lambda: np.sum(vertices))
    copy = _best_of(reps * 3, vertices.copy)
    ref = float("nan")
    if n <= REFERENCE_LIMIT:
        ref = _best_of(1, lambda: reference.solve(vertices, visibility=visibility))
    peak_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return {
        "n": float(len(vertices)),
        "cpp": cpp,
        "python": python,
        "ref": ref,
        "sum": numpy_sum,
        "copy": copy,
        "peak_mb": peak_kb / 1024.0,
    }


def _row(m: Dict[str, float]) -> str:
    ref = "-" if m["ref"] != m["ref"] else f"{m['ref'] * 1e3:10.2f}"
    return (
        f"{int(m['n']):>10d} {m['cpp'] * 1e3:9.3f} {m['python'] * 1e3:10.3f} {ref:>10} "
        f"{m['sum'] * 1e3:8.3f} {m['python'] / m['sum']:7.2f} {m['python'] / m['cpp']:7.2f} "
        f"{m['cpp'] / m['n'] * 1e9:10.2f} {m['peak_mb']:8.1f} {m['copy'] * 1e3:8.3f} "
        f"{m['copy'] / m['python'] * 100:6.1f}"
    )


HEADER = (
    f"{'n':>10} {'cpp ms':>9} {'python ms':>10} {'ref ms':>10} {'sum ms':>8} {'ratio':>7} "
    f"{'py/cpp':>7} {'ns/vertex':>10} {'peak MB':>8} {'copy ms':>8} {'copy %':>6}"
)


GRID_SIZES = [1000, 2000, 4000]
_ROOM_CELLS, _WALL_CELLS, _DOOR_CELLS = 56, 4, 18


def building_grid(n: int, seed: int = 0) -> np.ndarray:
    """An n x n int8 occupancy grid (nav_msgs values) of a building: a square of rooms, each with
    a door east and north, a pillar in every other room, random specks of laser noise, and
    unknown cells all round."""
    rng = np.random.default_rng(seed)
    step = _ROOM_CELLS + _WALL_CELLS
    margin = n // 100 + 2
    rooms = max(1, (n - 2 * margin - _WALL_CELLS) // step)
    size = rooms * step + _WALL_CELLS
    grid = np.full((n, n), -1, dtype=np.int8)
    inside = grid[margin:margin + size, margin:margin + size]
    inside[...] = 0
    wall = np.arange(size) % step < _WALL_CELLS
    inside[wall, :] = 100
    inside[:, wall] = 100
    for ry in range(rooms):
        for rx in range(rooms):
            y0, x0 = _WALL_CELLS + ry * step, _WALL_CELLS + rx * step
            dy, dx, py, px = rng.integers(2, _ROOM_CELLS - _DOOR_CELLS - 2, size=4)
            if rx + 1 < rooms:
                inside[y0 + dy:y0 + dy + _DOOR_CELLS, x0 + _ROOM_CELLS:x0 + step] = 0
            if ry + 1 < rooms:
                inside[y0 + _ROOM_CELLS:y0 + step, x0 + dx:x0 + dx + _DOOR_CELLS] = 0
            if (rx + ry) % 2:
                inside[y0 + py + 4:y0 + py + 10, x0 + px + 4:x0 + px + 10] = 100
    specks = rng.integers(0, size, size=(size * size // 5000, 2))
    values = inside[specks[:, 0], specks[:, 1]]
    inside[specks[:, 0], specks[:, 1]] = np.where(values == 0, 100, 0)
    return grid


def grid_table(sizes: List[int], repeat: int) -> None:
    """from_occupancy_grid on generated buildings of n x n cells, against one np.sum pass."""
    from . import _core
    from ._grid import _free_mask, from_occupancy_grid

    print("orthowatch.bench --grid: from_occupancy_grid on an n x n building grid (0.05 m "
          "cells; rooms, doors, pillars, noise); ms and core ms (the C++ on the mask) min of "
          "repeats; ratio = ms / one np.sum pass over the grid")
    print(f"{'n':>6} {'ms':>9} {'core ms':>9} {'sum ms':>8} {'ratio':>7} {'vertices':>9} "
          f"{'holes':>6} {'pieces':>7} {'dropped':>8}")
    for n in sizes:
        grid = building_grid(n, seed=n)
        result = from_occupancy_grid(grid, 0.05, (-100.0, -100.0))
        seconds = _best_of(repeat, lambda: from_occupancy_grid(grid, 0.05, (-100.0, -100.0)))
        mask = _free_mask(grid, 25)
        core = _best_of(repeat, lambda: _core.occupancy_grid_pieces(mask, 0.05, -100.0, -100.0))
        numpy_sum = _best_of(3 * repeat, lambda: np.sum(grid))
        vertices = len(result.vertices) + sum(len(h) for h in result.holes)
        print(f"{n:>6d} {seconds * 1e3:>9.3f} {core * 1e3:>9.3f} {numpy_sum * 1e3:>8.3f} "
              f"{seconds / numpy_sum:>7.1f} {vertices:>9d} {len(result.holes):>6d} "
              f"{result.pieces:>7d} {result.dropped_cells:>8d}", flush=True)


def clearance_table(seeds: int) -> None:
    """solve(..., clearance=r) and verify(..., clearance=r) on generated 1,600-vertex office
    plans (issue 22's target: both together within 2 s), against one np.sum pass."""
    from . import solve, verify
    from ._generate import generate

    print("orthowatch.bench --clearance: 1,600-vertex office plans (generate(kind='office')), "
          "unseen='report'; one run each; ratio = solve / one np.sum pass over the vertices")
    print(f"{'seed':>4} {'holes':>5} {'r':>5} {'model':>5} {'bends':>6} {'unseen':>6} "
          f"{'solve ms':>9} {'verify ms':>10} {'ratio':>8} {'covers':>6} {'clear':>6}")
    for seed in range(seeds):
        for holes in (0, 50):
            plan = generate(1600, kind="office", seed=seed, holes=holes)
            rings = [plan] if holes == 0 else [plan["vertices"], *plan["holes"]]
            flat = np.concatenate([np.asarray(r, dtype=np.float64) for r in rings])
            numpy_sum = _best_of(21, lambda: np.sum(flat))
            for r in (0.25, 0.45):
                for model in ("rect", "axis"):
                    t0 = time.perf_counter()
                    route = solve(plan, visibility=model, clearance=r, unseen="report")
                    t1 = time.perf_counter()
                    c = verify(plan, route, visibility=model, clearance=r)
                    t2 = time.perf_counter()
                    print(f"{seed:>4d} {holes:>5d} {r:>5} {model:>5} {route.bends:>6d} "
                          f"{len(route.unseen):>6d} {(t1 - t0) * 1e3:>9.1f} "
                          f"{(t2 - t1) * 1e3:>10.1f} {(t1 - t0) / numpy_sum:>8.0f} "
                          f"{str(c.covers):>6} {str(c.keeps_clearance):>6}", flush=True)


VERIFY_SIZES = [10**2, 10**3, 10**4, 10**5]


def verify_table(sizes: List[int]) -> None:
    from . import solve, verify
    from ._generate import generate

    print("orthowatch.bench --verify: orthowatch.verify on the paper's route, and on the first "
          "vertex alone (almost all of P unseen), one run each; peak MB of the process so far")
    print(f"{'n':>8} {'model':>6} {'route pts':>10} {'verify s':>10} {'us/vertex':>10} "
          f"{'covers':>7} {'peak MB':>8}")
    for n in sizes:
        vertices = np.ascontiguousarray(generate(_even_vertex_count(n), seed=n), dtype=np.float64)
        for model in ("rect", "axis"):
            routes = [solve(vertices, visibility=model, algorithm="paper").points, vertices[:1]]
            for route in routes:
                t0 = time.perf_counter()
                coverage = verify(vertices, route, visibility=model)
                seconds = time.perf_counter() - t0
                peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
                print(f"{len(vertices):>8d} {model:>6} {len(route):>10d} {seconds:>10.3f} "
                      f"{seconds / len(vertices) * 1e6:>10.2f} {str(coverage.covers):>7} "
                      f"{peak_mb:>8.0f}", flush=True)


PATH_SIZES = [10**3, 10**4, 10**5, 10**6]


def path_table(sizes: List[int], repeat: int) -> None:
    """Decomposition + solve on snakes and spirals (path polygons that are not x-monotone)."""
    from . import _core
    from ._generate import generate

    print("orthowatch.bench --path: solve on generate(kind='snake' / 'spiral'); frame x: the path "
          "method alone (decomposition, dual path, route); auto: both frames, the better route "
          "(snakes are y-monotone, spirals are path polygons both ways); C++ core time, min of "
          "repeats")
    print(f"{'kind':>7} {'n':>9} {'model':>6} {'route pts':>10} {'x ms':>9} {'ns/vertex':>10} "
          f"{'auto ms':>9} {'auto frame':>10}")
    kinds: Tuple[Tuple[Kind, int], ...] = (("snake", 4), ("spiral", 2))
    for kind, step in kinds:
        for n in sizes:
            vertices = np.ascontiguousarray(generate(n - n % step, kind=kind, seed=n), np.float64)
            for model in ("rect", "axis"):
                x_runs = [_core.solve(vertices, model, "paper", None, "x")
                          for _ in range(repeat)]
                auto_runs = [_core.solve(vertices, model, "paper", None, "auto")
                             for _ in range(repeat)]
                x_s = min(r[5] for r in x_runs)
                auto_s = min(r[5] for r in auto_runs)
                print(f"{kind:>7} {len(vertices):>9d} {model:>6} {len(x_runs[0][0]):>10d} "
                      f"{x_s * 1e3:>9.3f} {x_s / len(vertices) * 1e9:>10.1f} "
                      f"{auto_s * 1e3:>9.3f} {auto_runs[0][3]:>10}", flush=True)


OPTIMAL_SIZES = [100, 1000, 10000, 100000, 1000000, 10000000]


def _exact_length(points: np.ndarray) -> Fraction:
    pts = [(Fraction(float(x)), Fraction(float(y))) for x, y in points]
    return sum((abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in zip(pts, pts[1:])), Fraction(0))


def _wall_vertex(vertices: np.ndarray) -> Tuple[float, float]:
    """The lowest vertex of the leftmost wall: a start in U_L (docs/theory/rect-start-in-box.md,
    Theorem 3) and on the wall (Theorem 4)."""
    x_min = vertices[:, 0].min()
    return float(x_min), float(vertices[vertices[:, 0] == x_min, 1].min())


# What _core.solve returns: points, bends, length, frame, algorithm, seconds, solver, proven
# optimal.
_Timed = Tuple[np.ndarray, int, float, str, str, float, str, bool]


def _numpy_pass(vertices: np.ndarray) -> float:
    """Seconds of one np.sum over the vertex array (best of three), timed next to the solve so
    that the ratio of the two is measured in one run on this (noisy) machine."""
    return _best_of(3, lambda: np.sum(vertices))


class _PaperAgainstOptimum:
    """How often, and by how much, the paper's route is worse than the optimum on one size."""

    def __init__(self) -> None:
        self.more = self.longer = 0
        self.extra = [0, 0, 0]  # paper has 1 / 2 / 3+ more bends
        self.excess: List[float] = []  # relative excess length at equal bends
        self.t_opt = self.t_paper = self.t_numpy = 0.0

    def add(self, optimal: _Timed, paper: _Timed, numpy_s: float) -> None:
        o_pts, o_bends, _, _, _, o_s = optimal[:6]
        p_pts, p_bends, _, _, _, p_s = paper[:6]
        self.t_opt += o_s
        self.t_paper += p_s
        self.t_numpy += numpy_s
        if p_bends > o_bends:
            self.more += 1
            self.extra[min(p_bends - o_bends, 3) - 1] += 1
            return
        lo, lp = _exact_length(o_pts), _exact_length(p_pts)
        if lp > lo:
            self.longer += 1
            self.excess.append(float((lp - lo) / lo))

    def row(self, n: int, count: int) -> str:
        mean_excess = f"{100 * sum(self.excess) / len(self.excess):.3g} %" if self.excess else "-"
        return (f"{n:>8d} {self.more:>10d} of {count:<4d} {'/'.join(map(str, self.extra)):>20} "
                f"{self.longer:>12d} of {count:<4d} {mean_excess:>19} "
                f"{self.t_opt / count * 1e3:>11.3f} {self.t_opt / count / n * 1e9:>10.1f} "
                f"{self.t_paper / count * 1e3:>9.3f}")

    def ratio(self) -> str:
        """The optimum's time over one np.sum pass (both summed over the size's polygons)."""
        return f"{self.t_opt / self.t_numpy:>15.1f}"


_TABLE_HEAD = (f"{'n':>8} {'paper more bends':>17} {'extra bends: 1/2/3+':>20} "
               f"{'same bends, longer':>19} {'mean excess length':>19} {'optimal ms':>11} "
               f"{'ns/vertex':>10} {'paper ms':>9}")
_RATIO_HEAD = f"{'optimal/np.sum':>15}"


def _polygons_per_size(full_count: int, n: int) -> int:
    return full_count if n < 10**5 else max(3, full_count // 5)


def _generated(n: int, polygons: int) -> Iterator[np.ndarray]:
    """The generated polygons of one size (seeds 0, 1, ...), as float64 arrays for the core."""
    from ._generate import generate

    for seed in range(polygons):
        yield np.ascontiguousarray(generate(n - n % 2, seed=seed), np.float64)


def optimal_table(sizes: List[int], count: int) -> None:
    """The paper's route against the optimum ("rect", float variant) on generated polygons."""
    from . import _core

    print(f"orthowatch.bench --optimal: visibility=rect, no start; {count} generate(n) polygons "
          "per size (a fifth of that from 10^5 vertices); extra = paper - optimum; C++ core "
          "time (mean); from wall: algorithm='optimal' from the lowest vertex of the leftmost "
          "wall (Theorem 3); optimal/np.sum: the optimum's time over one np.sum pass over the "
          "same array")
    print(f"{_TABLE_HEAD} {'from wall ms':>13} {_RATIO_HEAD}")
    for n in sizes:
        polygons = _polygons_per_size(count, n)
        tally = _PaperAgainstOptimum()
        t_wall = 0.0
        for vertices in _generated(n, polygons):
            tally.add(_core.solve(vertices, "rect", "optimal", None, "x"),
                      _core.solve(vertices, "rect", "paper", None, "x"),
                      _numpy_pass(vertices))
            t_wall += _core.solve(vertices, "rect", "optimal", _wall_vertex(vertices), "x")[5]
        print(f"{tally.row(n, polygons)} {t_wall / polygons * 1e3:>13.3f} {tally.ratio()}",
              flush=True)


def optimal_axis_table(sizes: List[int], count: int) -> None:
    """The paper's route against the optimum under "axis" from the lowest vertex of the leftmost
    wall (docs/theory/axis-start-on-wall.md, Theorem 4), both from that start, on generated
    polygons."""
    from . import _core

    print(f"orthowatch.bench --optimal: visibility=axis, start = the lowest vertex of the "
          f"leftmost wall (Theorem 4); {count} generate(n) polygons per size (a fifth of that "
          "from 10^5 vertices); extra = paper - optimum; C++ core time (mean); optimal/np.sum "
          "as above")
    print(f"{_TABLE_HEAD} {_RATIO_HEAD}")
    for n in sizes:
        polygons = _polygons_per_size(count, n)
        tally = _PaperAgainstOptimum()
        for vertices in _generated(n, polygons):
            start = _wall_vertex(vertices)
            tally.add(_core.solve(vertices, "axis", "optimal", start, "x"),
                      _core.solve(vertices, "axis", "paper", start, "x"),
                      _numpy_pass(vertices))
        print(f"{tally.row(n, polygons)} {tally.ratio()}", flush=True)


# Theorem 7's programme took at most 32 steps per vertex on generated polygons of 10^4 and 10^5
# vertices (by hand); twice that leaves room.
_AXIS_FLOAT_STEPS_PER_VERTEX = 64


def optimal_axis_float_table(sizes: List[int], count: int) -> None:
    """The paper's route against the optimum under "axis" without a start (docs/theory/,
    Theorem 7: an exact programme, polynomial, which stops after a step limit), on generated
    polygons. A size whose every polygon is refused prints one line saying so."""
    from . import _core
    from ._errors import InvalidArgumentError

    print(f"orthowatch.bench --optimal: visibility=axis, no start (Theorem 7); {count} "
          "generate(n) polygons per size (a fifth of that from 10^5 vertices); extra = paper - "
          "optimum; C++ core time (mean over the polygons solved); optimal/np.sum as above; "
          f"step limit max(2^25, {_AXIS_FLOAT_STEPS_PER_VERTEX} n), so that the time per vertex "
          "is measured up to 10^7 (the default 2^25 refuses from about 10^6 vertices)")
    print(f"{_TABLE_HEAD} {_RATIO_HEAD}")
    for n in sizes:
        polygons = _polygons_per_size(count, n)
        tally = _PaperAgainstOptimum()
        refused = 0
        for vertices in _generated(n, polygons):
            try:
                optimal = _core.solve(vertices, "axis", "optimal", None, "x",
                                      max(2**25, _AXIS_FLOAT_STEPS_PER_VERTEX * n))
            except InvalidArgumentError:  # beyond the programme's step limit
                refused += 1
                continue
            tally.add(optimal, _core.solve(vertices, "axis", "paper", None, "x"),
                      _numpy_pass(vertices))
        if refused == polygons:
            print(f"{n:>8d} all {polygons} refused: more steps than the programme's limit",
                  flush=True)
            continue
        note = f" ({refused} refused)" if refused else ""
        print(f"{tally.row(n, polygons - refused)} {tally.ratio()}{note}", flush=True)


# The exact searches from a start in neither of Theorem 3's boxes are A* over every route
# (Theorems 8 and 9) with step limits; their tables stop at 10^5 vertices.
SEARCH_SIZE_LIMIT = 100_000


def _start_off_the_boxes(vertices: np.ndarray) -> Optional[Tuple[float, float]]:
    """The midpoint of the first edge from the middle vertex on whose height lies outside both
    end walls' ranges (so the start is off the walls and in neither of Theorem 3's boxes), or
    None."""
    x = vertices[:, 0]
    walls = [vertices[x == end, 1] for end in (x.min(), x.max())]
    n = len(vertices)
    for k in range(n):
        i = (n // 2 + k) % n
        p, q = vertices[i], vertices[(i + 1) % n]
        mid = (p + q) / 2
        if mid[0] in (x.min(), x.max()):
            continue
        if all(not ys.min() <= mid[1] <= ys.max() for ys in walls):
            return float(mid[0]), float(mid[1])
    return None


def optimal_search_table(sizes: List[int], count: int, visibility: str) -> None:
    """The paper's route against the optimum from a start in neither box (docs/theory/,
    Theorem 9 under "rect", Theorem 8 under "axis": exact searches, A* with Lemma 15's bounds,
    which stop after a step limit), both from that start, on generated polygons."""
    from . import _core
    from ._errors import InvalidArgumentError

    theorem = "Theorem 9" if visibility == "rect" else "Theorem 8"
    print(f"orthowatch.bench --optimal: visibility={visibility}, start = an edge midpoint whose "
          f"height is outside both end walls' ranges, in neither box ({theorem}, an exact search "
          f"with the default step limit); {count} generate(n) polygons per size (a fifth of that "
          f"from 10^5 vertices) up to {SEARCH_SIZE_LIMIT} vertices; the paper's route from the "
          "same start; C++ core time (mean over the polygons solved); optimal/np.sum as above")
    print(f"{_TABLE_HEAD} {_RATIO_HEAD}")
    for n in [n for n in sizes if n <= SEARCH_SIZE_LIMIT]:
        polygons = _polygons_per_size(count, n)
        tally = _PaperAgainstOptimum()
        refused = solved = 0
        for vertices in _generated(n, polygons):
            start = _start_off_the_boxes(vertices)
            if start is None:
                continue
            try:
                optimal = _core.solve(vertices, visibility, "optimal", start, "x")
            except InvalidArgumentError:  # beyond the search's step limit
                refused += 1
                continue
            solved += 1
            tally.add(optimal, _core.solve(vertices, visibility, "paper", start, "x"),
                      _numpy_pass(vertices))
        if solved == 0:
            print(f"{n:>8d} none of {polygons} solved: {refused} beyond the step limit",
                  flush=True)
            continue
        note = f" ({refused} refused)" if refused else ""
        print(f"{tally.row(n, solved)} {tally.ratio()}{note}", flush=True)


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m orthowatch.bench")
    parser.add_argument("--sizes", type=int, nargs="+", default=None)
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--visibility", choices=("rect", "axis"), default="rect")
    parser.add_argument("--verify", action="store_true", help="benchmark orthowatch.verify")
    parser.add_argument("--path", action="store_true", help="benchmark path polygons (snakes)")
    parser.add_argument("--optimal", action="store_true",
                        help="the paper's route against algorithm='optimal' (rect)")
    parser.add_argument("--count", type=int, default=100, help="polygons per size (--optimal)")
    parser.add_argument("--plans", metavar="FILE_OR_DIR",
                        help="run auto over the floor plans in a file or a folder")
    parser.add_argument("--holes", action="store_true",
                        help="office plans with holes against hole-free ones of the same size")
    parser.add_argument("--grid", action="store_true",
                        help="occupancy grids of a generated building to polygons")
    parser.add_argument("--clearance", action="store_true",
                        help="benchmark solve and verify with a clearance on office plans "
                        "(--count: plans, default 5)")
    parser.add_argument("--one", type=int, help=argparse.SUPPRESS)  # child process mode
    args = parser.parse_args(argv)
    if args.plans:
        return plans_table(args.plans, args.visibility)
    if args.holes:
        return holes_table()
    if args.optimal:
        optimal_table(args.sizes or OPTIMAL_SIZES, args.count)
        optimal_axis_table(args.sizes or OPTIMAL_SIZES, args.count)
        optimal_axis_float_table(args.sizes or OPTIMAL_SIZES, args.count)
        for visibility in ("rect", "axis"):
            optimal_search_table(args.sizes or OPTIMAL_SIZES, args.count, visibility)
        return 0
    if args.grid:
        grid_table(args.sizes or GRID_SIZES, args.repeat)
        return 0
    if args.clearance:
        clearance_table(args.count if args.count != 100 else 5)
        return 0
    if args.verify:
        verify_table(args.sizes or VERIFY_SIZES)
        return 0
    if args.path:
        path_table(args.sizes or PATH_SIZES, args.repeat)
        return 0
    if args.one is not None:
        print(json.dumps(measure_one(args.one, args.repeat, args.visibility)))
        return 0
    print(f"orthowatch.bench: algorithm=paper visibility={args.visibility}, min of repeats")
    print(HEADER)
    for n in args.sizes or DEFAULT_SIZES:
        cmd = [sys.executable, "-m", "orthowatch.bench", "--one", str(n), "--repeat",
               str(args.repeat), "--visibility", args.visibility]
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
        print(_row(json.loads(out.strip().splitlines()[-1])), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
