"""Hand polygons shared by the tests (integer vertices, counter-clockwise)."""

RECT = [(0, 0), (3, 0), (3, 1), (0, 1)]
U_POLY = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
Z_POLY = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
PLUS = [(1, 0), (2, 0), (2, 1), (3, 1), (3, 2), (2, 2), (2, 3), (1, 3),
        (1, 2), (0, 2), (0, 1), (1, 1)]  # fmt: skip
# slabs [i, i+1] x [0, i+1], i = 0..4
STAIR = [(0, 0), (5, 0), (5, 5), (4, 5), (4, 4), (3, 4), (3, 3), (2, 3), (2, 2), (1, 2),
         (1, 1), (0, 1)]  # fmt: skip
# the comb of ../shared/notes/route-facts.md, fact 1
COMB = [(0, 0), (7, 0), (7, 3), (6, 3), (6, 1), (5, 1), (5, 3), (4, 3), (4, 1), (3, 1),
        (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]  # fmt: skip
# Neither decomposition is a path (found by a search over random polyominoes): the vertical and
# the horizontal decomposition both have a rectangle with three neighbours, so no orientation
# applies.
NEITHER = [(0, 0), (4, 0), (4, 1), (3, 1), (3, 2), (4, 2), (4, 3), (2, 3), (2, 2), (1, 2), (1, 3),
           (0, 3)]  # fmt: skip
