"""The paper's method through ``orthowatch.solve``, for the tests that are about that method.

The default, ``algorithm="auto"``, picks ``"optimal"`` for monotone polygons; these tests check
the paper's routes (frames, path polygons, hand-worked cases), so they ask for it by name.
``orthowatch.solve`` is looked up at each call, so the conftest's verifying wrapper applies.
"""

from __future__ import annotations

from typing import Any

import orthowatch


def paper_solve(polygon: Any, **options: Any) -> orthowatch.Route:
    return orthowatch.solve(polygon, algorithm="paper", **options)
