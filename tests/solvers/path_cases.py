"""Small path polygons that are not x-monotone, shared by the tests of the paper's path method
(test_path_solve.py) and of the heuristic (test_heuristic.py). ``POLYGONS`` (500 of them, seed 11)
is built once, at import; it came from test_path_solve.py.
"""

from __future__ import annotations

import random

import orthowatch

from tests.oracles.polyominoes import random_polyomino, snake, trace, valid_polyomino


def path_polygons(count, seed):
    """Small path polygons that are not x-monotone, from snakes and polyominoes."""
    rng = random.Random(seed)
    found = []
    while len(found) < count:
        cells = snake(rng, 10) if rng.random() < 0.7 else random_polyomino(rng)
        if not valid_polyomino(cells):
            continue
        ring = trace(cells)
        try:
            orthowatch._core.validate(orthowatch.as_vertex_array(ring), True)
            continue  # x-monotone: covered by the other sweeps
        except orthowatch.NotMonotoneError:
            pass
        if orthowatch.decompose(ring).is_path:
            found.append(ring)
    return found


POLYGONS = path_polygons(500, seed=11)
