"""Every counterexample of docs/theory/paper-errata.md, checked with the exact brute-force checker: the
printed rule's route fails, orthowatch's covers (or is better, for the optimality claims)."""

from __future__ import annotations

import numpy as np

from tests.oracles import brute_coverage
from tests.support.paper_solve import paper_solve
from tests.support.sweep import assert_covers

U = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
STAIRS = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 2), (1, 2), (1, 1), (0, 1)]
Z = [(0, 0), (2, 0), (2, 2), (3, 2), (3, 3), (1, 3), (1, 1), (0, 1)]
PLUS = [(1, 0), (2, 0), (2, 1), (3, 1), (3, 2), (2, 2), (2, 3), (1, 3), (1, 2), (0, 2), (0, 1),
        (1, 1)]
# Note 4: slabs [0,1]x[0,2], [1,2]x[1,3], [2,3]x[0,10], [3,4]x[8,9].
RIGHT_FUNNEL = [(0, 0), (1, 0), (1, 1), (2, 1), (2, 0), (3, 0), (3, 8), (4, 8), (4, 9), (3, 9),
                (3, 10), (2, 10), (2, 3), (1, 3), (1, 2), (0, 2)]


def test_note3_printed_trim_fails_under_axis_and_ours_covers():
    # The printed rule keeps Pi ∩ R_2 = (1,1)-(2,1) (or (1,0)-(2,0)) on the U.
    for printed in ([(1, 1), (2, 1)], [(1, 0), (2, 0)]):
        witness = brute_coverage.uncovered_witness(U, printed, "axis")
        assert witness is not None
        assert witness[0] < 1 or witness[0] > 2  # in an arm, outside the route's x-range
    assert not brute_coverage.covers(STAIRS, [(1, 1), (2, 1)], "axis")
    for polygon in (U, STAIRS):
        assert_covers(np.array(polygon), paper_solve(polygon, visibility="axis"))


def test_note4_printed_right_cut_fails_under_rect_and_ours_covers():
    printed = [(1, 2), (2, 2)]
    assert not brute_coverage.covers(RIGHT_FUNNEL, printed, "rect")
    ours = paper_solve(RIGHT_FUNNEL, visibility="rect")
    assert ours.points.tolist() == [[1, 2], [3, 2], [3, 8]]
    assert_covers(np.array(RIGHT_FUNNEL), ours)


def test_note5_overlapping_funnels_give_one_point_not_nothing():
    route = paper_solve(PLUS, visibility="rect")
    assert route.points.shape == (1, 2)
    assert_covers(np.array(PLUS), route)


def test_note7_paper_route_is_not_minimum():
    # The paper's method in the frame as given (orientation="x"; the y frame happens to do
    # better on Z, see test_orientation.py).
    axis = paper_solve(Z, visibility="axis", orientation="x")
    rect = paper_solve(Z, visibility="rect", orientation="x")
    assert (axis.bends, rect.bends) == (2, 1)
    # 0-bend routes that cover: x = 1.5 from y = 0 to 3 (axis), {1.5} x [1, 2] (rect).
    assert brute_coverage.covers(Z, [(1.5, 0), (1.5, 3)], "axis")
    assert brute_coverage.covers(Z, [(1.5, 1), (1.5, 2)], "rect")


def test_note8_path_polygon_vertical_joins_leave_the_reflex_rectangle_unseen():
    snake = [(0, 0), (10, 0), (10, 3), (0, 3), (0, 2), (9, 2), (9, 1), (0, 1)]
    for printed in ([(0, 1), (9, 1), (9, 3), (0, 3)], [(0, 1), (9, 1), (9, 2), (0, 2)]):
        assert brute_coverage.uncovered_witness(snake, printed, "axis") is not None
    assert_covers(np.array(snake), paper_solve(snake, visibility="axis"))
