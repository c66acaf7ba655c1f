"""The C++ paper route against the independent reference and the exact checker, on generated
x-monotone polygons, for both visibility models and both variants."""

from __future__ import annotations

import numpy as np
import pytest

import orthowatch

from tests.support.sweep import (
    MODELS, assert_covers, assert_same_as_reference, boundary_starts, seeds, small_polygon)

# Each seed below is one polygon; with 2 models and 1 + 4 starts each, a seed is 10 routes.
SMALL = seeds(sample=2000, full=20000)
MEDIUM = seeds(sample=200, full=2000)


@pytest.mark.parametrize("seed", SMALL)
def test_small_polygons_match_reference_and_cover(seed):
    vertices = small_polygon(seed)
    for model in MODELS:
        assert_covers(vertices, assert_same_as_reference(vertices, model))
        for start in boundary_starts(vertices, seed):
            route = assert_same_as_reference(vertices, model, start)
            assert route.points[0].tolist() == list(start)
            assert_covers(vertices, route)


@pytest.mark.parametrize("seed", MEDIUM)
def test_medium_polygons_match_reference_and_cover(seed):
    # 10..40 slabs: still small enough for the exact checker.
    vertices = orthowatch.generate(slabs=10 + seed % 31, seed=10_000 + seed)
    for model in MODELS:
        assert_covers(vertices, assert_same_as_reference(vertices, model))
        start = boundary_starts(vertices, seed, count=1)[0]
        assert_covers(vertices, assert_same_as_reference(vertices, model, start))


@pytest.mark.parametrize("n", [6, 100, 10_000, 100_000])
def test_large_polygons_match_reference(n):
    # Too big for the brute force; equality with the reference is the check here.
    vertices = orthowatch.generate(n, seed=n).astype(np.float64)
    for model in MODELS:
        assert_same_as_reference(vertices, model)
        assert_same_as_reference(vertices, model, start=tuple(vertices[n // 3]))


@pytest.mark.slow
@pytest.mark.parametrize("block", seeds(sample=4, full=400))
def test_sweep_block(block):
    """The slow suite: blocks of 50 more small polygons each (sampled in CI, 100 blocks in the
    full run: 20000 more polygons)."""
    for seed in range(100_000 + 50 * block, 100_000 + 50 * (block + 1)):
        vertices = small_polygon(seed)
        for model in MODELS:
            assert_covers(vertices, assert_same_as_reference(vertices, model))
            for start in boundary_starts(vertices, seed, count=2):
                assert_covers(vertices, assert_same_as_reference(vertices, model, start))
