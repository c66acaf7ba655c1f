"""``python -m orthowatch.bench --plans FILE_OR_DIR``: orthowatch over a collection of floor plans.

FILE_OR_DIR is a JSON file (optionally gzipped) holding a list of plans ``{"name": ...,
"vertices": [[x, y], ...], "holes": [...]}`` (the shared office plans' format; "name" and
"group" are the plan's labels, the rest its polygon), or one polygon in any form the CLI reads,
or a folder of such ``.json`` / ``.geojson`` files. Per plan it prints the vertices (all rings),
the holes, the route's bends, ``Route.bends_lower_bound``, whether the route is proven optimal,
the solve time, the bound's time, the verification's time, and whether ``orthowatch.verify``
accepts the route; then a summary for the plans without holes, one for those with holes, and
one for all: the count, median and maximum solve time, total bends against total lower bound,
the share proven optimal and the share verified. On a terminal a progress line runs on stderr.
"""

from __future__ import annotations

import gzip
import json
import sys
import time
from pathlib import Path
from typing import Any, Dict, Iterator, List, Tuple

import numpy as np

from ._api import solve
from ._rings import as_rings
from ._verify_api import verify

HEADER = (f"{'plan':<24} {'n':>6} {'holes':>5} {'bends':>6} {'lower':>6} {'optimal':>7} "
          f"{'solve ms':>9} {'bound ms':>9} {'verify ms':>9} {'verifies':>8}")

# The labels a plan of the shared collection carries beside its polygon.
_LABELS = ("name", "group")


def _load(path: Path) -> Any:
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt", encoding="utf-8") as f:
        return json.load(f)


def plans(source: str) -> Iterator[Tuple[str, Any]]:
    """(name, polygon) for every plan in a file or a folder of files."""
    root = Path(source)
    files = sorted(p for p in root.iterdir() if p.suffix in (".json", ".geojson", ".gz")) \
        if root.is_dir() else [root]
    for path in files:
        data = _load(path)
        if isinstance(data, list):
            for i, item in enumerate(data):
                yield str(item.get("name", f"{path.stem}[{i}]")), item
        else:
            yield path.stem, data


def _polygon(plan: Any) -> Any:
    """The plan's polygon: the plan itself, without the collection's labels."""
    if isinstance(plan, dict) and "vertices" in plan:
        return {k: v for k, v in plan.items() if k not in _LABELS}
    return plan


def _row(name: str, m: Dict[str, Any]) -> str:
    return (f"{name[:24]:<24} {m['n']:>6} {m['holes']:>5} {m['bends']:>6} {m['lower']:>6} "
            f"{'yes' if m['optimal'] else 'no':>7} {m['solve_ms']:>9.2f} {m['bound_ms']:>9.2f} "
            f"{m['verify_ms']:>9.2f} {'yes' if m['verifies'] else 'NO':>8}")


def measure(polygon: Any, visibility: str) -> Dict[str, Any]:
    t0 = time.perf_counter()
    route = solve(polygon, visibility=visibility)  # type: ignore[arg-type]
    t1 = time.perf_counter()
    lower = route.bends_lower_bound
    t2 = time.perf_counter()
    covers = verify(polygon, route.points, visibility=visibility).covers
    t3 = time.perf_counter()
    rings = as_rings(polygon)
    return {"n": sum(len(r) for r in rings), "holes": len(rings) - 1, "bends": route.bends,
            "lower": lower, "optimal": route.proven_optimal, "solve_ms": 1000 * (t1 - t0),
            "bound_ms": 1000 * (t2 - t1), "verify_ms": 1000 * (t3 - t2), "verifies": covers}


def plans_table(source: str, visibility: str) -> int:
    if not Path(source).exists():
        print(f"orthowatch.bench: {source} not found (the shared office plans live in "
              "../shared/data/office-plans.json.gz beside a clone)")
        return 1
    everything = list(plans(source))
    print(f"orthowatch.bench: {len(everything)} plans from {source}, visibility={visibility}, "
          "algorithm=auto")
    print(HEADER)
    rows: List[Dict[str, Any]] = []
    progress = sys.stderr.isatty()
    for k, (name, plan) in enumerate(everything, 1):
        if progress:
            print(f"\r[{k}/{len(everything)}] {name[:40]:<40}", end="", file=sys.stderr, flush=True)
        m = measure(_polygon(plan), visibility)
        rows.append(m)
        print(("\r" + " " * 60 + "\r" if progress else "") + _row(name, m), flush=True)
    if progress:
        print("\r" + " " * 60 + "\r", end="", file=sys.stderr)
    for label, part in (("without holes", [m for m in rows if not m["holes"]]),
                        ("with holes", [m for m in rows if m["holes"]]), ("in all", rows)):
        _summary(part, label)
    return 0 if all(m["verifies"] for m in rows) else 1


def _summary(rows: List[Dict[str, Any]], label: str) -> None:
    if not rows:
        print(f"no plans {label}")
        return
    times = [m["solve_ms"] for m in rows]
    verify_times = [m["verify_ms"] for m in rows]
    bends = sum(m["bends"] for m in rows)
    lower = sum(m["lower"] for m in rows)
    gap = f"{100 * (bends - lower) / lower:.1f}%" if lower else "n/a"
    print(f"{len(rows)} plans {label}: solve median {np.median(times):.2f} ms, max "
          f"{max(times):.2f} ms; verify median {np.median(verify_times):.2f} ms; bends {bends} "
          f"against lower bound {lower} (gap {gap}); proven optimal "
          f"{sum(m['optimal'] for m in rows)}/{len(rows)}; verified "
          f"{sum(m['verifies'] for m in rows)}/{len(rows)}")
