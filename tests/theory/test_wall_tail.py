"""Theorem 4 of docs/theory/ ("axis", a start on the leftmost wall), checked on its own.

tests/theory/wall_tail.py prices Theorem 4's candidates (a chain route with tail (i) or (ii), over every
end) with a plain programme over every polygon height. It must equal the (x, z, lo, hi)
programme of Lemma 7 (tests/theory/wall_staircase.py, the best covering staircase, found by a
different state) and the exact brute force; without tail (ii) it must not. CI: 160 polygons x 5
wall starts; the full sweep: 640.
"""

from __future__ import annotations

from fractions import Fraction

import orthowatch  # only the polygon generator

from tests.oracles.brute_optimal import optimum
from tests.support.sweep import FULL
from tests.theory import wall_tail
from tests.theory.end_constraints import as_fraction_ring
from tests.theory.wall_staircase import best_staircase_from_wall

N_POLYGONS = 640 if FULL else 160


def wall_starts(P):
    x = P[:, 0]
    ys = sorted(set(P[x == x.min(), 1].tolist()))
    lo, hi = ys[0], ys[-1]
    return [(float(x.min()), y) for y in (lo, hi, (lo + hi) / 2, lo + (hi - lo) / 4,
                                          lo + 3 * (hi - lo) / 4)]


def test_theorem_4_equals_the_staircase_programme_and_the_brute_force():
    bends_seen = set()
    for i in range(N_POLYGONS):
        P0 = orthowatch.generate(slabs=1 + i % 12, seed=920000 + i)
        P = P0 if i % 2 else P0 * [-1, 1]  # half of them mirrored: ends on both sides
        ring = as_fraction_ring(P.tolist())
        for s in wall_starts(P):
            got = wall_tail.best_from_wall_by_tails(ring, s)
            assert got == best_staircase_from_wall(ring, s)[:2], (P.tolist(), s)
            if i % 12 < 8:  # the brute force on up to 8 slabs
                assert got == optimum(P.tolist(), "axis", start=s)[:2], (P.tolist(), s)
            bends_seen.add(got[0])
    assert len(bends_seen) >= 5, bends_seen


def test_without_tail_ii_theorem_4_is_wrong(monkeypatch):
    """The full sweep before the end is needed: without it the optimum changes (by hand: at 24
    of 2,000 starts)."""
    monkeypatch.setattr(wall_tail, "_full_sweep_tail", lambda *args: wall_tail.INF)
    differ = 0
    for i in range(200):
        P = orthowatch.generate(slabs=1 + i % 8, seed=660000 + i)
        ring = as_fraction_ring(P.tolist())
        for s in wall_starts(P):
            differ += wall_tail.best_from_wall_by_tails(ring, s) != best_staircase_from_wall(ring, s)[:2]
    assert differ >= 5, differ


def test_the_z_polygon_by_hand():
    """From (0, 0.5) on Z's left wall: tail (i) at b = 2 (R = [2, 3]) after a run along
    y = 0.5, 1 bend and length 2 + 2.5."""
    Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
    ring = as_fraction_ring(Z)
    assert wall_tail.best_from_wall_by_tails(ring, (0, 0.5)) == (1, Fraction(9, 2))
