"""Writes tests/data/routes-snapshot.json.gz: every solver's route on a few thousand generated
polygons, stored before the layout of issue 19 moved the code, so that a test can prove that
every route is unchanged (tests/solvers/test_routes_unchanged.py).

Each record holds its input (vertices, visibility, algorithm, start) and what came out: the
route's points, bends, length, the algorithm that ran and the orientation, or the error's class
name. Run with the package installed: ``python scripts/snapshot_routes.py``.
"""

from __future__ import annotations

import gzip
import json
import pathlib

import orthowatch

OUT = pathlib.Path(__file__).resolve().parent.parent / "tests" / "data" / "routes-snapshot.json.gz"


def polygons():
    for slabs in range(1, 9):
        for seed in range(200):
            yield orthowatch.generate(slabs=slabs, seed=seed)
    for kind in ("snake", "spiral", "comb"):
        sizes = range(8, 41, 4) if kind != "spiral" else range(8, 41, 2)
        for n in sizes:
            for seed in range(12):
                yield orthowatch.generate(n, seed=seed, kind=kind)
    for seed in range(20):
        yield orthowatch.generate(200, seed=seed)


def starts(vertices):
    n = len(vertices)
    a, b = vertices[n // 3], vertices[(n // 3 + 1) % n]
    midpoint = [(int(a[0]) + int(b[0])) / 2, (int(a[1]) + int(b[1])) / 2]
    return [None, vertices[0].tolist(), vertices[n // 2].tolist(), midpoint]


def outcome(vertices, visibility, algorithm, start):
    try:
        r = orthowatch.solve(vertices, visibility=visibility, algorithm=algorithm, start=start)
    except orthowatch.OrthowatchError as e:
        return {"error": type(e).__name__}
    return {"points": r.points.tolist(), "bends": r.bends, "length": r.length,
            "ran": r.algorithm, "orientation": r.orientation}


def main():
    records = []
    for vertices in polygons():
        cases = []
        for visibility in orthowatch.VISIBILITY_MODELS:
            for start in starts(vertices):
                for algorithm in ("auto", "paper", "heuristic", "optimal"):
                    cases.append({"visibility": visibility, "algorithm": algorithm,
                                  "start": start,
                                  **outcome(vertices, visibility, algorithm, start)})
        records.append({"vertices": vertices.tolist(), "cases": cases})
    OUT.parent.mkdir(parents=True, exist_ok=True)
    with gzip.open(OUT, "wt") as f:
        json.dump({"version": orthowatch.__version__, "records": records}, f)
    print(f"{len(records)} records -> {OUT}")


if __name__ == "__main__":
    main()
