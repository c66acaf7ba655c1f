"""Every route is unchanged by the move to the layout of issue 19: the routes (or errors) of all
four algorithms, both models, without a start and from three boundary starts, on 2,040
generated polygons (x-monotone, snakes, spirals, combs), compared exactly with the ones stored
before the move by scripts/snapshot_routes.py.

One change is on purpose (issue 20): where "auto" returned the paper's route (a path polygon
monotone in neither direction) it now returns the best route orthowatch finds, the heuristic's,
so it must equal the stored "heuristic" case of the same model and start."""

from __future__ import annotations

import gzip
import json
import pathlib

import numpy as np
import pytest

import orthowatch

SNAPSHOT = pathlib.Path(__file__).resolve().parent.parent / "data" / "routes-snapshot.json.gz"


def _records():
    with gzip.open(SNAPSHOT, "rt") as f:
        return json.load(f)["records"]


RECORDS = _records()


def _outcome(vertices, case):
    try:
        r = orthowatch.solve(vertices, visibility=case["visibility"],
                             algorithm=case["algorithm"], start=case["start"])
    except orthowatch.OrthowatchError as e:
        return {"error": type(e).__name__}
    return {"points": r.points.tolist(), "bends": r.bends, "length": r.length,
            "ran": r.algorithm, "orientation": r.orientation}


def test_snapshot_covers_every_algorithm_and_outcome():
    cases = [c for r in RECORDS for c in r["cases"]]
    assert len(RECORDS) == 2040 and len(cases) == 65280
    assert {c.get("ran") for c in cases} == {"paper", "heuristic", "optimal", None}
    assert {c["error"] for c in cases if "error" in c} == {"NotMonotoneError"}


def _expected(record, case):
    """The stored outcome, or for "auto" where the paper's route ran, the stored heuristic's."""
    if case["algorithm"] == "auto" and case.get("ran") == "paper":
        case = next(c for c in record["cases"] if c["algorithm"] == "heuristic"
                    and c["visibility"] == case["visibility"] and c["start"] == case["start"])
    return {k: v for k, v in case.items() if k not in ("visibility", "algorithm", "start")}


@pytest.mark.parametrize("chunk", range(8))
def test_routes_equal_the_stored_ones(chunk):
    for record in RECORDS[chunk::8]:
        vertices = np.asarray(record["vertices"], dtype=np.float64)
        for case in record["cases"]:
            assert _outcome(vertices, case) == _expected(record, case), (record["vertices"], case)
