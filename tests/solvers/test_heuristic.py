"""algorithm="heuristic" (cpp/include/orthowatch/heuristic.hpp, docs/theory/heuristic.md).

Best effort, measured: on 500 small path polygons that are not x-monotone and on 400 x-monotone
polygons per model, the heuristic route must cover (brute force here, CGAL in the conftest
fixture), must be no worse than the paper's route (bends, then length), and is compared with the
exact brute-force optimum; the histogram of extra bends is logged and the improvement over the
paper is asserted. Fixed variant: the start is kept and the route covers.
"""

from __future__ import annotations

import logging
import random
from collections import Counter
from fractions import Fraction

import pytest

import orthowatch

from tests.oracles import brute_coverage
from tests.oracles.brute_optimal import optimum
from tests.solvers.path_cases import POLYGONS as PATH_POLYGONS
from tests.support.shapes import Z_POLY

log = logging.getLogger(__name__)
MODELS = ("rect", "axis")
MONOTONE = [orthowatch.generate(slabs=1 + i % 8, seed=9000 + i).tolist() for i in range(400)]


def exact_length(points):
    return sum((abs(Fraction(a[0]) - Fraction(b[0])) + abs(Fraction(a[1]) - Fraction(b[1]))
                for a, b in zip(points, points[1:])), Fraction(0))


def key(route):
    return route.bends, exact_length(route.points.tolist())


def compare_with_optimum(polygons, visibility, label):
    paper_extra, heuristic_extra = Counter(), Counter()
    equal_bends_longer = 0
    for P in polygons:
        paper = orthowatch.solve(P, visibility=visibility, algorithm="paper")
        heur = orthowatch.solve(P, visibility=visibility, algorithm="heuristic")
        assert heur.algorithm == "heuristic"
        assert brute_coverage.covers(P, heur.points.tolist(), visibility)
        assert key(heur) <= key(paper)
        bends, length, _ = optimum(P, visibility)
        assert heur.bends >= bends
        paper_extra[paper.bends - bends] += 1
        heuristic_extra[heur.bends - bends] += 1
        if heur.bends == bends:
            assert exact_length(heur.points.tolist()) >= length
            equal_bends_longer += exact_length(heur.points.tolist()) > length
    mean = lambda c: sum(k * v for k, v in c.items()) / sum(c.values())  # noqa: E731
    log.info("%s, %s: %d polygons; extra bends over the optimum: paper %s (mean %.2f), "
             "heuristic %s (mean %.2f); heuristic with optimal bends but longer: %d",
             label, visibility, len(polygons), dict(sorted(paper_extra.items())),
             mean(paper_extra), dict(sorted(heuristic_extra.items())), mean(heuristic_extra),
             equal_bends_longer)
    return paper_extra, heuristic_extra


@pytest.mark.parametrize("visibility", MODELS)
def test_path_polygons_against_the_optimum(visibility):
    paper, heur = compare_with_optimum(PATH_POLYGONS, visibility, "path polygons")
    # measured: the heuristic removes most of the paper's excess (docs/theory/heuristic.md)
    total = lambda c: sum(k * v for k, v in c.items())  # noqa: E731
    assert total(heur) * 2 < total(paper)


@pytest.mark.parametrize("visibility", MODELS)
def test_monotone_polygons_against_the_optimum(visibility):
    paper, heur = compare_with_optimum(MONOTONE, visibility, "x-monotone polygons")
    assert heur[0] > paper[0]


@pytest.mark.parametrize("visibility", MODELS)
def test_fixed_variant_keeps_the_start_and_covers(visibility):
    rng = random.Random(4)
    for P in PATH_POLYGONS[:100] + MONOTONE[:100]:
        n = len(P)
        i = rng.randrange(n)
        a, b = P[i], P[(i + 1) % n]
        for start in (a, ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)):
            paper = orthowatch.solve(P, visibility=visibility, start=start, algorithm="paper")
            heur = orthowatch.solve(P, visibility=visibility, start=start, algorithm="heuristic")
            points = heur.points.tolist()
            assert points[0] == [float(start[0]), float(start[1])]
            assert brute_coverage.covers(P, points, visibility)
            assert key(heur) <= key(paper)


def test_z_under_rect_reaches_the_optimum_from_the_x_frame():
    # The paper's x-frame route (1,1),(2,1),(2,2): dropping (1,1) leaves {2} x [1,2], which sees
    # the bottom bar's column through (2,1) and the top bar through (2,2) (docs/theory/,
    # Lemma 1): 0 bends, length 1, the optimum.
    r = orthowatch.solve(Z_POLY, algorithm="heuristic", orientation="x")
    assert r.points.tolist() == [[2, 1], [2, 2]]
    assert (r.bends, r.length) == (0, 1) and optimum(Z_POLY, "rect")[:2] == (0, 1)


def test_size_limit_is_a_clear_error():
    big = orthowatch.generate(2002, seed=1)
    with pytest.raises(orthowatch.InvalidArgumentError, match="limited to 2000 vertices"):
        orthowatch.solve(big, algorithm="heuristic")
    assert orthowatch.solve(orthowatch.generate(2000, seed=1), algorithm="heuristic").bends >= 0
