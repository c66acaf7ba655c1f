"""Every route is unchanged by the move to the layout of issue 19: the routes (or errors) of all
four algorithms, both models, without a start and from three boundary starts, on 2,040
generated polygons (x-monotone, snakes, spirals, combs), compared exactly with the ones stored
before the move by scripts/snapshot_routes.py.

Two changes are on purpose (issue 20), both for polygons monotone in neither direction:
- "optimal" raised NotMonotoneError; it now runs the search over every route (Theorem 11),
  which returns a proven optimum or raises StepLimitError.
- "auto" returned the paper's route; it now returns the heuristic's route (the stored
  "heuristic" case of the same model and start), or the search's optimum where the search
  finishes within auto's steps.
A route of the search is never worse than the stored heuristic's (fewer bends, or as many and
no longer), and conftest.py verifies it."""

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


# The search's steps on the 3,056 cases that now run it: at its defaults (2^21 for "optimal",
# 2^17 under auto) the larger spirals and combs take 50 ms to a second each to reach the limit,
# minutes in all; the default limits are tested in test_general_polygons.py.
SEARCH_STEPS = 1 << 14


def _searched(case):
    """Does this case now run the search over every route (see the module's text)?"""
    return (case["algorithm"] == "optimal" and case.get("error") == "NotMonotoneError") or \
        (case["algorithm"] == "auto" and case.get("ran") == "paper")


def _outcome(vertices, case):
    try:
        r = orthowatch.solve(vertices, visibility=case["visibility"],
                             algorithm=case["algorithm"], start=case["start"],
                             max_steps=SEARCH_STEPS if _searched(case) else None)
    except orthowatch.OrthowatchError as e:
        return {"error": type(e).__name__}
    return {"points": r.points.tolist(), "bends": r.bends, "length": r.length,
            "ran": r.algorithm, "orientation": r.orientation}


def test_snapshot_covers_every_algorithm_and_outcome():
    cases = [c for r in RECORDS for c in r["cases"]]
    assert len(RECORDS) == 2040 and len(cases) == 65280
    assert {c.get("ran") for c in cases} == {"paper", "heuristic", "optimal", None}
    assert {c["error"] for c in cases if "error" in c} == {"NotMonotoneError"}


def _stored_heuristic(record, case):
    return next(c for c in record["cases"] if c["algorithm"] == "heuristic"
                and c["visibility"] == case["visibility"] and c["start"] == case["start"])


def _outcome_only(case):
    return {k: v for k, v in case.items() if k not in ("visibility", "algorithm", "start")}


def _assert_as_stored(record, case, got):
    """The stored outcome, but for the two changes of issue 20 (see the module's text)."""
    if not _searched(case):
        assert got == _outcome_only(case)
        return
    heuristic = _outcome_only(_stored_heuristic(record, case))
    if got.get("ran") == "optimal":
        assert (got["bends"], got["length"]) <= (heuristic["bends"], heuristic["length"])
    elif case["algorithm"] == "auto":
        assert got == heuristic
    else:
        assert got == {"error": "StepLimitError"}


@pytest.mark.parametrize("chunk", range(8))
def test_routes_equal_the_stored_ones(chunk):
    for record in RECORDS[chunk::8]:
        vertices = np.asarray(record["vertices"], dtype=np.float64)
        for case in record["cases"]:
            got = _outcome(vertices, case)
            try:
                _assert_as_stored(record, case, got)
            except AssertionError as failure:
                raise AssertionError((record["vertices"], case, got)) from failure
