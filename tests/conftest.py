"""Every route the test suite produces is verified exactly.

An autouse fixture wraps ``orthowatch.solve``: each route it returns during a test is checked with
``orthowatch.verify`` (CGAL, exact) before the test sees it (with a clearance, its footprint too,
and a route that reports unseen parts must leave exactly those unseen), for polygons up to
VERIFY_LIMIT vertices (larger ones, used only by the reference comparisons, would make the suite
slow; their routes equal the reference's, which is checked on the small ones). A route that does
not cover fails the test that produced it.

Every test is also marked with its folder's layer (``api``, ``solvers``, ``oracles``, ``theory``,
``fuzz``; registered in pyproject.toml), so that ``pytest -m theory`` runs one layer; see
README.md.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import orthowatch
import orthowatch._api

# ORTHOWATCH_SHARD=k/n: one shard of the suite (scripts/test.sh runs one per core).
pytest_plugins = ["tests.support.shards"]

VERIFY_LIMIT = 20_000
LAYERS = ("api", "solvers", "oracles", "theory", "fuzz")
TESTS = Path(__file__).resolve().parent


@pytest.hookimpl(tryfirst=True)  # before -m deselects
def pytest_collection_modifyitems(items):
    for item in items:
        path = Path(item.path).resolve()
        if TESTS in path.parents and path.relative_to(TESTS).parts[0] in LAYERS:
            item.add_marker(path.relative_to(TESTS).parts[0])


@pytest.fixture(autouse=True)
def verify_every_route(monkeypatch):
    solve = orthowatch._api.solve

    def solve_and_verify(polygon, **options):
        route = solve(polygon, **options)
        rings = orthowatch.as_rings(polygon)
        if sum(map(len, rings)) <= VERIFY_LIMIT:
            coverage = orthowatch.verify({"vertices": rings[0], "holes": rings[1:]}, route,
                                         visibility=route.visibility,
                                         clearance=route.clearance)
            # a clearance route may leave P partly unseen only when it says so (Route.unseen)
            assert coverage.covers != bool(route.unseen), (
                f"solve returned a route that does not cover (or says it does not and does): "
                f"witness {coverage.witness}, options {options}"
            )
            assert coverage.keeps_clearance is not False, (
                f"solve returned a route whose footprint leaves P at point "
                f"{coverage.clearance_violation}, options {options}")
        return route

    monkeypatch.setattr(orthowatch, "solve", solve_and_verify)
