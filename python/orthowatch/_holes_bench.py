"""``python -m orthowatch.bench --holes``: what holes cost, against hole-free plans of the same size.

For each total vertex count n and hole count k it generates office plans with k holes
(``generate(n, kind="office", holes=k)``) and without (``holes=0``, the same n), and prints, per
visibility model, the median over the seeds of: ``algorithm="auto"``'s solve time, the route's
points, ``Route.bends_lower_bound``'s time, ``verify``'s time (up to 2 * 10^4 vertices: CGAL's
time grows faster than linearly, issue 23), and the ratios holes / no holes of the solve time, of
the verify time, and of the verify time per polygon vertex and route point (routes in plans
with holes are longer). Targets (issue 21): at most 2 s at 1,600 vertices with 159 holes; verify
within 2x of its hole-free time at the same vertex count.
"""

from __future__ import annotations

import time
from statistics import median
from typing import Any, Dict, List, Sequence, Tuple

from ._api import solve
from ._generate import generate
from ._verify_api import verify

HOLES_CASES: Sequence[Tuple[int, int]] = ((1600, 159), (4000, 100), (10000, 100), (10000, 1000),
                                          (100000, 1000))
VERIFY_MAX = 20000
SEEDS = 3

HEADER = (f"{'n':>7} {'holes':>5} {'model':>5} {'solve ms':>9} {'points':>7} {'bound ms':>9} "
          f"{'verify ms':>10} {'solve x':>8} {'verify x':>9} {'per pt x':>9}")


def _measure(plan: Any, visibility: str, with_verify: bool) -> Dict[str, float]:
    t0 = time.perf_counter()
    route = solve(plan, visibility=visibility)  # type: ignore[arg-type]
    t1 = time.perf_counter()
    route.bends_lower_bound  # noqa: B018 (timed: computed on first access)
    t2 = time.perf_counter()
    covers = verify(plan, route, visibility=visibility).covers if with_verify else True
    t3 = time.perf_counter()
    if not covers:
        raise AssertionError("the route does not cover")
    return {"solve": t1 - t0, "points": len(route.points), "bound": t2 - t1,
            "verify": t3 - t2 if with_verify else float("nan")}


def _medians(runs: List[Dict[str, float]]) -> Dict[str, float]:
    return {key: median(r[key] for r in runs) for key in runs[0]}


def holes_table(cases: Sequence[Tuple[int, int]] = HOLES_CASES, seeds: int = SEEDS) -> int:
    print(f"orthowatch.bench: office plans with and without holes, algorithm=auto, median of "
          f"{seeds} seeds; 'x' columns: with holes / without")
    print(HEADER)
    for n, k in cases:
        with_verify = n <= VERIFY_MAX
        for visibility in ("rect", "axis"):
            holed = _medians([_measure(generate(n, kind="office", holes=k, seed=s), visibility,
                                       with_verify) for s in range(seeds)])
            plain = _medians([_measure(generate(n, kind="office", seed=s), visibility,
                                       with_verify) for s in range(seeds)])
            per_point = (holed["verify"] / (n + holed["points"])) / \
                (plain["verify"] / (n + plain["points"]))
            verify_ms = f"{1000 * holed['verify']:>10.1f}" if with_verify else f"{'-':>10}"
            ratio = f"{holed['verify'] / plain['verify']:>9.2f}" if with_verify else f"{'-':>9}"
            per = f"{per_point:>9.2f}" if with_verify else f"{'-':>9}"
            print(f"{n:>7} {k:>5} {visibility:>5} {1000 * holed['solve']:>9.1f} "
                  f"{int(holed['points']):>7} {1000 * holed['bound']:>9.1f} {verify_ms} "
                  f"{holed['solve'] / plain['solve']:>8.2f} {ratio} {per}", flush=True)
    return 0
