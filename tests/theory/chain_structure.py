"""Measures the shape of the chain programme's cost functions (docs/theory/, "What the lemmas
reduce the problem to"): ``python -m tests.theory.chain_structure [chains] [seed]``, from the
repository root.

For random chains of intervals (neighbours overlapping, as columns of a polygon do) it runs the
plain programme on Fractions (the one optimal.hpp used before Theorem 2: every interval end as a
height), and counts, per column and per bend level d (0, 1, 2 above the column's lowest):
whether the heights of level <= d form an interval, into how many runs of consecutive heights
level d falls, and how many linear pieces the length has on each run (and with which slopes).
These shapes pointed to Theorem 2, which proves them O(1) (tests/theory/test_chain_entries.py).
"""

from __future__ import annotations

import random
import sys
from collections import Counter
from fractions import Fraction

UNREACHED = (10**9, Fraction(0))


def step_costs(J, W):
    """Yield (heights, cost per height) column by column; cost = (bends, length)."""
    Y = sorted({v for iv in J for v in iv})
    cost = [(0, Fraction(0)) if J[0][0] <= y <= J[0][1] else UNREACHED for y in Y]
    for c in range(1, len(J)):
        lowest = min(b for b, _ in cost)
        sources = [(length, y) for (b, length), y in zip(cost, Y) if b == lowest]
        new = []
        for i, y in enumerate(Y):
            if not J[c][0] <= y <= J[c][1]:
                new.append(UNREACHED)
                continue
            moved = (lowest + W[c - 1], min(length + abs(y - y2) for length, y2 in sources))
            new.append(min(cost[i], moved) if cost[i] != UNREACHED else moved)
        cost = new
        yield Y, cost


def random_chain(rng, k, span, width):
    J = []
    while len(J) < k:
        lo = rng.randint(0, span)
        hi = lo + rng.randint(1, width)
        if not J or (lo < J[-1][1] and hi > J[-1][0]):
            J.append((Fraction(lo), Fraction(hi)))
    return J


def measure(chains, seed):
    rng = random.Random(seed)
    stats = {key: Counter() for key in ("levels<=d interval", "runs per level", "pieces per run",
                                        "unit slopes")}
    for _ in range(chains):
        k = rng.randint(3, 80)
        J = random_chain(rng, k, 200, 120)
        W = [1] + [2] * (k - 3) + [1]
        for Y, cost in step_costs(J, W):
            lowest = min(b for b, _ in cost)
            for d in range(3):
                upto = [i for i, (b, _) in enumerate(cost) if b <= lowest + d]
                stats["levels<=d interval"][upto == list(range(upto[0], upto[-1] + 1))] += 1
                idx = [i for i, (b, _) in enumerate(cost) if b == lowest + d]
                if len(idx) < 2:
                    continue
                runs, current = [], [idx[0]]
                for i in idx[1:]:
                    if i == current[-1] + 1:
                        current.append(i)
                    else:
                        runs.append(current)
                        current = [i]
                runs.append(current)
                stats["runs per level"][len(runs)] += 1
                for run in runs:
                    slopes = [(cost[j][1] - cost[i][1]) / (Y[j] - Y[i]) for i, j in zip(run, run[1:])]
                    stats["pieces per run"][1 + sum(s != t for s, t in zip(slopes, slopes[1:]))] += 1
                    stats["unit slopes"][set(slopes) <= {-1, 0, 1}] += 1
    return stats


if __name__ == "__main__":
    chains = int(sys.argv[1]) if len(sys.argv) > 1 else 300
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 11
    for key, counter in measure(chains, seed).items():
        print(f"{key}: {dict(sorted(counter.items()))}")
