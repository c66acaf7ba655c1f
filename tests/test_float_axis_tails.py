"""Conjecture 4 of docs/optimal.md (the float variant under "axis" has Theorem 4's shape on both
ends), checked: tests/float_axis_tails.py against the exact brute force (which searches every
route, not only staircases) and against the staircase programme of tests/staircase_dp.py on
larger polygons. Without its overlap forms the candidate set misses the optimum, so the check
can fail. CI: 500 polygons of 1-8 slabs; the full sweep: 3,000.
"""

from __future__ import annotations

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import orthowatch  # noqa: E402  (only the polygon generator)
from brute_optimal import optimum  # noqa: E402
from end_constraints import as_fraction_ring  # noqa: E402
from float_axis_tails import best_float_axis_by_tails  # noqa: E402
from staircase_dp import best_staircase_axis  # noqa: E402
from sweep import FULL  # noqa: E402

N_POLYGONS = 3000 if FULL else 500


def test_the_candidates_reach_the_brute_force_optimum():
    bends_seen, without_overlaps = set(), 0
    for i in range(N_POLYGONS):
        P = orthowatch.generate(slabs=1 + i % 8, seed=150000 + i)
        ring = as_fraction_ring(P.tolist())
        got = best_float_axis_by_tails(ring)
        assert got == optimum(P.tolist(), "axis")[:2], P.tolist()
        without_overlaps += best_float_axis_by_tails(ring, overlaps=False) != got
        bends_seen.add(got[0])
    assert len(bends_seen) >= 4, bends_seen
    assert without_overlaps >= 3, without_overlaps  # by hand: 4 of the first 300


def test_the_candidates_equal_the_staircase_programme_on_larger_polygons():
    for i in range(40):
        P0 = orthowatch.generate(slabs=9 + i % 6, seed=160000 + i)
        for P in (P0, P0 * [-1, 1]):
            ring = as_fraction_ring(P.tolist())
            assert best_float_axis_by_tails(ring) == best_staircase_axis(ring)[:2], P.tolist()
