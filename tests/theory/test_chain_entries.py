"""Theorem 2 of docs/theory/, claim by claim, on Fractions.

The chain programme of algorithm="optimal" (cpp/include/orthowatch/optimal.hpp) keeps, per
column, only the flat entry and the newest live entry of each bend count and side. Here every
entry is kept, with its heights recomputed from scratch, and the claims the C++ relies on are
asserted at every column of random chains:

(a) the best (bends, length) of every height equals the lexicographic minimum over the entries
    holding it (compared with the plain dynamic programme over all heights,
    chain_structure.step_costs, which knows nothing of entries);
(ii) the entries of the lowest bend count are alive on one side only, and hold nested sets;
(iii) the live entries of one bend count and one side share their source bound (q for up, p for
    down) and the end facing it, hold nested sets (older inside newer), and have the same length
    line, so the newest alone represents them.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from fractions import Fraction
from typing import Optional, Tuple

import pytest

from tests.support.sweep import FULL
from tests.theory.chain_structure import random_chain, step_costs


@dataclass
class Entry:
    bends: int
    side: str  # "flat", "up" (line kappa + z) or "down" (line kappa - z)
    column: int  # the column it changes height into (0 for the flat entry)
    kappa: Fraction
    bound: Optional[Fraction]  # q (up) or p (down) of the source's heights J = [p, q]


def holds(chain, e: Entry, t: int, bounded: bool = True) -> Tuple[Fraction, Fraction]:
    """[bottom, top] of the heights entry e holds at column t (empty if bottom > top)."""
    lo = max(chain[i][0] for i in range(e.column, t + 1))
    hi = min(chain[i][1] for i in range(e.column, t + 1))
    if not bounded:
        return lo, hi
    if e.side == "up":
        lo = max(lo, e.bound)
    if e.side == "down":
        hi = min(hi, e.bound)
    return lo, hi


def length(e: Entry, z: Fraction) -> Fraction:
    return {"flat": e.kappa, "up": e.kappa + z, "down": e.kappa - z}[e.side]


def check_chain(chain, bounded: bool = True) -> int:
    """Asserts the claims on one chain; returns the optimum's bend count."""
    k = len(chain) - 1
    steps = [1] + [2] * (k - 2) + [1]  # into columns 1..k
    expected = list(step_costs(chain, steps))
    entries = [Entry(0, "flat", 0, Fraction(0), None)]

    def span(e, t):
        return holds(chain, e, t, bounded)

    for t in range(1, k + 1):
        live = [e for e in entries if span(e, t - 1)[0] <= span(e, t - 1)[1]]
        lowest = min(e.bends for e in live)
        low = [e for e in live if e.bends == lowest]
        assert len({e.side for e in low}) == 1, "(ii): the lowest bend count on both sides"
        for bends in {e.bends for e in live}:
            for side in ("up", "down"):
                group = [e for e in live if e.bends == bends and e.side == side]
                spans = [span(e, t - 1) for e in group]
                facing = 0 if side == "up" else 1
                assert len({e.bound for e in group}) <= 1, "(iii): one source bound"
                assert len({s[facing] for s in spans}) <= 1, "(iii): one end facing J"
                assert len({e.kappa for e in group}) <= 1, "(iii): one length line"
                for older, newer in zip(spans, spans[1:]):
                    assert newer[0] <= older[0] and older[1] <= newer[1], "(iii): nested"
        spans = [span(e, t - 1) for e in low]
        p, q = spans[-1]  # J: the newest one's heights hold the others'
        assert all(p <= lo and hi <= q for lo, hi in spans)
        alpha = min(length(e, hi) - hi for e, (lo, hi) in zip(low, spans))
        beta = min(length(e, lo) + lo for e, (lo, hi) in zip(low, spans))
        entries.append(Entry(lowest + steps[t - 1], "up", t, alpha, q))
        entries.append(Entry(lowest + steps[t - 1], "down", t, beta, p))
        heights, costs = expected[t - 1]
        for z, want in zip(heights, costs):
            if chain[t][0] <= z <= chain[t][1]:
                got = min((e.bends, length(e, z)) for e in entries
                          if span(e, t)[0] <= z <= span(e, t)[1])
                assert got == want, ("(a)", t, z, got, want)
    return min(expected[-1][1])[0]


@pytest.mark.parametrize("span, width", [(4, 2), (12, 6), (200, 120)])
def test_theorem_2_claims_hold_on_random_chains(span, width):
    rng = random.Random(1000 + span)
    bends = set()
    for _ in range(200 if FULL else 40):
        chain = random_chain(rng, rng.randint(3, 40), span, width)
        bends.add(check_chain(chain))
    assert len(bends) >= 3, bends  # chains with several changes, not only flat ones


def test_a_broken_claim_is_detected():
    """Letting up and down entries hold their whole column (no bound at J) breaks a claim on
    some chains, so the checks can fail."""
    rng = random.Random(5)
    failures = 0
    for _ in range(40):
        chain = random_chain(rng, rng.randint(3, 20), 12, 6)
        try:
            check_chain(chain, bounded=False)
        except AssertionError:
            failures += 1
    assert failures > 0
