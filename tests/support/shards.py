"""Splitting the suite between processes (scripts/test.sh runs one pytest per core).

``ORTHOWATCH_SHARD=k/n`` keeps the k-th of n shards (k from 0). Tests are dealt out in
collection order like cards, so every shard gets about 1/n of every file, whatever each file
costs. A module whose tests share a fixture wider than a function (a CMake build, say) goes
whole to one shard, so that the fixture runs once; such modules are dealt out in turn too.
Without the variable nothing is deselected. Loaded as a plugin by tests/conftest.py.
"""

from __future__ import annotations

import os

import pytest

WIDE_SCOPES = {"module", "package", "session", "class"}


def shard_from_environment() -> tuple[int, int] | None:
    spec = os.environ.get("ORTHOWATCH_SHARD")
    if not spec:
        return None
    k, _, n = spec.partition("/")
    if not (k.isdigit() and n.isdigit() and 0 <= int(k) < int(n)):
        raise pytest.UsageError(f"ORTHOWATCH_SHARD={spec!r}: expected k/n with 0 <= k < n")
    return int(k), int(n)


def _uses_a_wide_fixture(item: pytest.Item) -> bool:
    info = getattr(item, "_fixtureinfo", None)  # pytest's own record of the item's fixtures
    if info is None:
        return False
    return any(defs and defs[-1].scope in WIDE_SCOPES
               for name, defs in info.name2fixturedefs.items() if name != "request")


def _module_of(item: pytest.Item) -> str:
    return str(item.path)  # every kind of item has one; a doctest item has no .module


def split(items: list[pytest.Item], k: int, n: int) -> tuple[list[pytest.Item], list[pytest.Item]]:
    """The items of shard k of n, and the others."""
    whole = sorted({_module_of(item) for item in items if _uses_a_wide_fixture(item)})
    keep, drop = [], []
    dealt = 0
    for item in items:
        module = _module_of(item)
        if module in whole:
            shard = whole.index(module) % n
        else:
            shard, dealt = dealt % n, dealt + 1
        (keep if shard == k else drop).append(item)
    return keep, drop


@pytest.hookimpl(trylast=True)  # after -m and -k: a shard of what was selected
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    shard = shard_from_environment()
    if shard is not None:
        items[:], deselected = split(items, *shard)
        config.hook.pytest_deselected(items=deselected)
