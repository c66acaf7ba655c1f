"""Self-tests of the clearance brute force on cases worked by hand."""

from fractions import Fraction

from tests.oracles.brute_clearance import fine_erosion, has_corner_contact, square_fits

ROOM = {(i, j) for i in range(4) for j in range(3)}  # the 4 x 3 rectangle


def test_a_square_fits_in_the_room_only_r_away_from_the_walls():
    r = Fraction(1, 2)
    assert square_fits(ROOM, Fraction(9, 16), Fraction(9, 16), r)
    assert not square_fits(ROOM, Fraction(7, 16), Fraction(3, 2), r)
    assert not square_fits(ROOM, Fraction(2), Fraction(41, 16), r)


def test_the_room_erodes_to_the_rectangle_shrunk_by_r():
    fine = fine_erosion(ROOM, Fraction(1, 2))
    assert len(fine) == (3 * 8) * (2 * 8)  # [0.5, 3.5] x [0.5, 2.5] in eighths
    assert not has_corner_contact(fine)


def test_a_diagonal_pinch_is_a_corner_contact():
    assert has_corner_contact({(0, 0), (1, 1)})
    assert not has_corner_contact({(0, 0), (1, 1), (1, 0)})
