// Regions of grid cells (region/cell_region.hpp) and occupancy grids (maps/occupancy_grid.hpp):
// corner contacts separated, pieces as rings worked out by hand, and on random grids every piece
// passes check_polygon and rasterises back onto exactly the cells it holds.
#include <doctest/doctest.h>

#include <orthowatch/orthowatch.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

using orthowatch::cell_region;
using orthowatch::cell_run;
using orthowatch::region_piece;

namespace {

// A mask drawn as text, the top line the highest row ('#' free), for the cell_region of the unit
// grid at the origin.
struct picture {
  std::vector<std::uint8_t> mask;
  std::size_t height = 0, width = 0;
};

picture draw(const std::vector<std::string>& lines) {
  picture p;
  p.height = lines.size();
  p.width = lines[0].size();
  p.mask.resize(p.height * p.width);
  for (std::size_t line = 0; line < p.height; ++line)
    for (std::size_t j = 0; j < p.width; ++j)
      p.mask[(p.height - 1 - line) * p.width + j] = lines[line][j] == '#' ? 1 : 0;
  return p;
}

cell_region unit_region(const picture& p) {
  return orthowatch::occupancy_grid_region(p.mask.data(), p.height, p.width, 1.0, 0.0, 0.0);
}

cell_region unit_region(const std::vector<std::string>& lines) { return unit_region(draw(lines)); }

std::vector<double> xy(std::initializer_list<double> v) { return v; }

orthowatch::polygon piece_polygon(const region_piece& piece) {
  orthowatch::polygon_view v(piece.outer.data(), piece.outer.size() / 2);
  for (const auto& h : piece.holes) v.holes.push_back({h.data(), h.size() / 2});
  return orthowatch::polygon::from_view(v);
}

// Green's theorem, summed in doubles: exact for the small dyadic grids used here.
double signed_area(const std::vector<double>& ring) {
  double a = 0;
  const std::size_t n = ring.size() / 2;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t q = (i + 1) % n;
    a += ring[2 * i] * (ring[2 * q + 1] - ring[2 * i + 1]);
  }
  return a;
}

bool holds(const cell_region& r, std::size_t k, std::size_t j) {
  for (const cell_run& run : r.columns[k])
    if (run.lo <= j && j < run.hi) return true;
  return false;
}

std::uint64_t cell_count(const cell_region& r) {
  std::uint64_t n = 0;
  for (const auto& column : r.columns)
    for (const cell_run& run : column) n += run.hi - run.lo;
  return n;
}

bool has_corner_contact(const cell_region& r) {
  const std::size_t rows = r.ys.size() - 1;
  for (std::size_t k = 0; k + 1 < r.columns.size(); ++k)
    for (std::size_t j = 0; j + 1 < rows; ++j) {
      const bool a = holds(r, k, j), b = holds(r, k + 1, j), c = holds(r, k, j + 1),
                 d = holds(r, k + 1, j + 1);
      if ((a && d && !b && !c) || (b && c && !a && !d)) return true;
    }
  return false;
}

// Even-odd over every ring of every piece at the centre of cell (k, j): how many pieces hold it.
int pieces_holding_centre(const cell_region& r, const std::vector<region_piece>& pieces,
                          std::size_t k, std::size_t j) {
  const orthowatch::point c{(r.xs[k] + r.xs[k + 1]) / 2, (r.ys[j] + r.ys[j + 1]) / 2};
  int count = 0;
  for (const region_piece& piece : pieces) {
    bool inside = false;
    auto cross = [&](const std::vector<double>& ring) {
      const std::size_t n = ring.size() / 2;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t q = (i + 1) % n;
        const double x = ring[2 * i], y0 = ring[2 * i + 1], y1 = ring[2 * q + 1];
        if (x == ring[2 * q] && x > c.x && std::min(y0, y1) <= c.y && c.y < std::max(y0, y1))
          inside = !inside;
      }
    };
    cross(piece.outer);
    for (const auto& h : piece.holes) cross(h);
    count += inside;
  }
  return count;
}

// Everything region_pieces promises, checked on r (already separated).
void check_pieces(const cell_region& r, const std::vector<region_piece>& pieces) {
  std::uint64_t cells = 0;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const region_piece& piece = pieces[p];
    CHECK_NOTHROW(orthowatch::check_polygon(piece_polygon(piece)));
    CHECK(signed_area(piece.outer) > 0);  // counter-clockwise
    double area = signed_area(piece.outer);
    for (const auto& h : piece.holes) {
      CHECK(signed_area(h) < 0);  // clockwise
      area += signed_area(h);
    }
    // No repeated or collinear vertices: consecutive edges alternate between the axes.
    auto check_turns = [](const std::vector<double>& ring) {
      const std::size_t n = ring.size() / 2;
      CHECK(n % 2 == 0);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t q = (i + 1) % n, s = (i + 2) % n;
        CHECK((ring[2 * i] == ring[2 * q]) != (ring[2 * q] == ring[2 * s]));
        CHECK((ring[2 * i] == ring[2 * q]) != (ring[2 * i + 1] == ring[2 * q + 1]));
      }
    };
    check_turns(piece.outer);
    for (const auto& h : piece.holes) check_turns(h);
    CHECK(area == static_cast<double>(piece.cells));  // the unit-cell grids of these tests
    if (p > 0) CHECK(pieces[p - 1].cells >= piece.cells);
    cells += piece.cells;
  }
  CHECK(cells == cell_count(r));
  for (std::size_t k = 0; k < r.columns.size(); ++k)
    for (std::size_t j = 0; j + 1 < r.ys.size(); ++j)
      CHECK(pieces_holding_centre(r, pieces, k, j) == (holds(r, k, j) ? 1 : 0));
}

}  // namespace

TEST_CASE("one cell is one counter-clockwise square") {
  const cell_region r = unit_region({"#"});
  const auto pieces = orthowatch::region_pieces(r);
  REQUIRE(pieces.size() == 1);
  CHECK(pieces[0].outer == xy({0, 0, 1, 0, 1, 1, 0, 1}));
  CHECK(pieces[0].holes.empty());
  CHECK(pieces[0].cells == 1);
}

TEST_CASE("an L starts at its lowest-leftmost corner and turns counter-clockwise") {
  const cell_region r = unit_region({"#.",
                                     "##"});
  const auto pieces = orthowatch::region_pieces(r);
  REQUIRE(pieces.size() == 1);
  CHECK(pieces[0].outer == xy({0, 0, 2, 0, 2, 1, 1, 1, 1, 2, 0, 2}));
  CHECK(pieces[0].cells == 3);
  check_pieces(r, pieces);
}

TEST_CASE("a ring of cells is a square with a clockwise hole") {
  const cell_region r = unit_region({"###",
                                     "#.#",
                                     "###"});
  const auto pieces = orthowatch::region_pieces(r);
  REQUIRE(pieces.size() == 1);
  CHECK(pieces[0].outer == xy({0, 0, 3, 0, 3, 3, 0, 3}));
  REQUIRE(pieces[0].holes.size() == 1);
  CHECK(pieces[0].holes[0] == xy({1, 1, 1, 2, 2, 2, 2, 1}));
  CHECK(pieces[0].cells == 8);
  CHECK(orthowatch::enclosed_cells(r, pieces[0].holes[0]) == 1);
  CHECK(orthowatch::enclosed_cells(r, pieces[0].outer) == 9);
  check_pieces(r, pieces);
}

TEST_CASE("two pieces, largest first; equal ones by lowest column, then row") {
  const cell_region r = unit_region({"#..#",
                                     "#...",
                                     "..##"});
  const auto pieces = orthowatch::region_pieces(r);
  REQUIRE(pieces.size() == 3);
  CHECK(pieces[0].outer == xy({0, 1, 1, 1, 1, 3, 0, 3}));
  CHECK(pieces[1].outer == xy({2, 0, 4, 0, 4, 1, 2, 1}));
  CHECK(pieces[2].outer == xy({3, 2, 4, 2, 4, 3, 3, 3}));
  CHECK(pieces[2].cells == 1);
  check_pieces(r, pieces);
}

TEST_CASE("a checkerboard loses the right cell of every contact, column by column") {
  cell_region r = unit_region({"#.#",
                               ".#.",
                               "#.#"});
  CHECK_THROWS_AS(orthowatch::region_pieces(r), orthowatch::invalid_argument_error);
  CHECK(orthowatch::separate_corner_contacts(r) == 1);  // the middle cell, right of column 0
  CHECK_FALSE(holds(r, 1, 1));
  CHECK_FALSE(has_corner_contact(r));
  const auto pieces = orthowatch::region_pieces(r);
  REQUIRE(pieces.size() == 4);
  CHECK(pieces[0].outer == xy({0, 0, 1, 0, 1, 1, 0, 1}));
  CHECK(pieces[1].outer == xy({0, 2, 1, 2, 1, 3, 0, 3}));
  CHECK(pieces[2].outer == xy({2, 0, 3, 0, 3, 1, 2, 1}));
  CHECK(pieces[3].outer == xy({2, 2, 3, 2, 3, 3, 2, 3}));
  check_pieces(r, pieces);
  CHECK(orthowatch::separate_corner_contacts(r) == 0);  // nothing left to separate
}

TEST_CASE("both contact kinds, and a one-cell run with two contacts goes once") {
  // Column 1's single cell meets column 0's two runs at both of its left corners.
  cell_region r = unit_region({"#.",
                               ".#",
                               "#."});
  CHECK(orthowatch::separate_corner_contacts(r) == 1);
  CHECK(r.columns[1].empty());
  // Column 1's two cells meet column 0 at the bottom (a run ending) and the top (one starting).
  cell_region two = unit_region({"#.",
                                 ".#",
                                 ".#",
                                 "#."});
  CHECK(orthowatch::separate_corner_contacts(two) == 2);
  CHECK(two.columns[1].empty());
  // A contact in the mirror direction: the run of column 1 ends where column 0's starts.
  cell_region mirror = unit_region({"#.",
                                    ".#",
                                    ".#"});
  CHECK(orthowatch::separate_corner_contacts(mirror) == 1);
  REQUIRE(mirror.columns[1].size() == 1);
  CHECK(mirror.columns[1][0].lo == 0);
  CHECK(mirror.columns[1][0].hi == 1);
  CHECK_FALSE(has_corner_contact(mirror));
}

TEST_CASE("a removal that makes a new contact further right is settled too") {
  // Removing (1, 1), the right cell of the contact with (0, 0), leaves (1, 2) meeting (2, 1) at
  // a corner; the next pair of columns removes (2, 1).
  cell_region r = unit_region({".#.",
                               ".##",
                               "#.."});
  CHECK(orthowatch::separate_corner_contacts(r) == 2);
  CHECK(cell_count(r) == 2);
  CHECK(holds(r, 0, 0));
  CHECK(holds(r, 1, 2));
  CHECK_FALSE(has_corner_contact(r));
  check_pieces(r, orthowatch::region_pieces(r));
}

TEST_CASE("a piece that touches itself diagonally around an obstacle") {
  // The free cells go round the obstacle at (1, 1) and meet themselves at the corner (2, 2):
  // as one ring that would touch itself, or a hole touching the outer ring at a point.
  cell_region r = unit_region({"##.",
                               "#.#",
                               "###"});
  CHECK_THROWS_AS(orthowatch::region_pieces(r), orthowatch::invalid_argument_error);
  CHECK(orthowatch::separate_corner_contacts(r) == 1);
  CHECK_FALSE(holds(r, 2, 1));  // the right cell of the contact went
  const auto pieces = orthowatch::region_pieces(r);
  REQUIRE(pieces.size() == 1);
  CHECK(pieces[0].holes.empty());  // the obstacle now opens to the outside
  CHECK(pieces[0].outer == xy({0, 0, 3, 0, 3, 1, 1, 1, 1, 2, 2, 2, 2, 3, 0, 3}));
  check_pieces(r, pieces);
}

TEST_CASE("a hole holding an island whose hole holds nothing") {
  const cell_region r = unit_region({"#######",
                                     "#.....#",
                                     "#.###.#",
                                     "#.#.#.#",
                                     "#.###.#",
                                     "#.....#",
                                     "#######"});
  const auto pieces = orthowatch::region_pieces(r);
  REQUIRE(pieces.size() == 2);
  CHECK(pieces[0].cells == 24);
  CHECK(pieces[0].outer == xy({0, 0, 7, 0, 7, 7, 0, 7}));
  REQUIRE(pieces[0].holes.size() == 1);
  CHECK(pieces[0].holes[0] == xy({1, 1, 1, 6, 6, 6, 6, 1}));
  CHECK(orthowatch::enclosed_cells(r, pieces[0].holes[0]) == 25);
  CHECK(pieces[1].cells == 8);
  CHECK(pieces[1].outer == xy({2, 2, 5, 2, 5, 5, 2, 5}));
  REQUIRE(pieces[1].holes.size() == 1);
  CHECK(pieces[1].holes[0] == xy({3, 3, 3, 4, 4, 4, 4, 3}));
  CHECK(orthowatch::enclosed_cells(r, pieces[1].holes[0]) == 1);
  check_pieces(r, pieces);
}

TEST_CASE("the piece at a point: closed cells, exact on boundaries, none outside") {
  cell_region r = unit_region({"##..",
                               "#..#",
                               "...#"});
  const orthowatch::region_partition p = orthowatch::partition_region(r);
  REQUIRE(p.pieces.size() == 2);  // the left L (3 cells, lowest column) and the right bar (2)
  CHECK(p.pieces[0].cells == 3);
  REQUIRE(p.run_piece.size() == 3);  // column 0's run, column 1's run, column 3's run
  CHECK(p.run_piece == std::vector<std::size_t>{0, 0, 1});
  auto at = [&](double x, double y) { return orthowatch::piece_at(r, p, x, y); };
  CHECK(at(0.5, 1.5) == std::optional<std::size_t>(0));
  CHECK(at(2.0, 3.0) == std::optional<std::size_t>(0));  // the top right corner of (1, 2)
  CHECK(at(3.0, 0.0) == std::optional<std::size_t>(1));  // the bottom left corner of (3, 0)
  CHECK(at(4.0, 2.0) == std::optional<std::size_t>(1));  // the grid's right edge
  CHECK(at(2.5, 0.5) == std::nullopt);
  CHECK(at(1.5, 1.0) == std::nullopt);  // between two free cells
  CHECK(at(1.0, 1.0) == std::optional<std::size_t>(0));  // a corner of (0, 1)
  CHECK(at(-0.5, 1.0) == std::nullopt);
  CHECK(at(0.5, 3.5) == std::nullopt);
  CHECK(at(NAN, 1.0) == std::nullopt);
}

TEST_CASE("an empty region has no pieces") {
  const cell_region r = unit_region({"...", "..."});
  CHECK(orthowatch::region_pieces(r).empty());
}

TEST_CASE("vertices are the grid's own boundaries, on any rectilinear grid") {
  cell_region r;
  r.xs = {-3.0, -1.5, 0.1, 0.3, 7.0};
  r.ys = {-2.0, 1e-3, 5.0, 5.5};
  r.columns = {{{0, 2}}, {{1, 3}}, {}, {{0, 1}, {2, 3}}};
  const auto pieces = orthowatch::region_pieces(r);
  REQUIRE(pieces.size() == 3);
  CHECK(pieces[0].outer == xy({-3.0, -2.0, -1.5, -2.0, -1.5, 1e-3, 0.1, 1e-3, 0.1, 5.5, -1.5,
                               5.5, -1.5, 5.0, -3.0, 5.0}));
  CHECK(pieces[0].cells == 4);
  for (const region_piece& piece : pieces)
    CHECK_NOTHROW(orthowatch::check_polygon(piece_polygon(piece)));
}

TEST_CASE("a malformed region is refused") {
  cell_region r;
  r.xs = {0, 1};
  r.ys = {0, 1, 2};
  r.columns = {{{0, 1}, {1, 2}}};  // touching runs are not maximal
  CHECK_THROWS_AS(orthowatch::region_pieces(r), orthowatch::invalid_argument_error);
  r.columns = {{{0, 3}}};  // beyond the rows
  CHECK_THROWS_AS(orthowatch::region_pieces(r), orthowatch::invalid_argument_error);
  r.columns = {};  // one column needed
  CHECK_THROWS_AS(orthowatch::region_pieces(r), orthowatch::invalid_argument_error);
  r.columns = {{{0, 2}}};
  r.ys = {0, 1, 1};  // not strictly increasing
  CHECK_THROWS_AS(orthowatch::separate_corner_contacts(r), orthowatch::invalid_argument_error);
}

TEST_CASE("random grids: separated, every piece valid, rasterised back exactly") {
  std::mt19937 rng(22);
  int with_holes = 0, separated = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t height = 1 + rng() % 24, width = 1 + rng() % 24;
    const unsigned density = 30 + rng() % 60;  // percent free
    picture p;
    p.height = height;
    p.width = width;
    for (std::size_t i = 0; i < height * width; ++i)
      p.mask.push_back(rng() % 100 < density ? static_cast<std::uint8_t>(1 + rng() % 255) : 0);
    cell_region r = unit_region(p);
    const cell_region input = r;
    const std::uint64_t before = cell_count(r);
    const std::size_t removed = orthowatch::separate_corner_contacts(r);
    separated += removed > 0;
    CHECK(cell_count(r) == before - removed);
    CHECK_FALSE(has_corner_contact(r));
    for (std::size_t k = 0; k < width; ++k)  // a subset of the input
      for (std::size_t j = 0; j < height; ++j)
        if (holds(r, k, j)) CHECK(holds(input, k, j));
    const auto pieces = orthowatch::region_pieces(r);
    for (const region_piece& piece : pieces) with_holes += !piece.holes.empty();
    check_pieces(r, pieces);
  }
  CHECK(with_holes > 20);  // the sample is not vacuous
  CHECK(separated > 100);
}

TEST_CASE("occupancy grid: row 0 at the origin, boundaries origin + k * resolution") {
  const std::uint8_t mask[] = {1, 0, 0,   // row 0: y in [y0, y0 + res]
                               0, 0, 7};  // row 1; any nonzero byte is free
  const double res = 0.05, x0 = -10.3, y0 = 4.1;
  const cell_region r = orthowatch::occupancy_grid_region(mask, 2, 3, res, x0, y0);
  REQUIRE(r.xs.size() == 4);
  REQUIRE(r.ys.size() == 3);
  for (std::size_t k = 0; k < 4; ++k) CHECK(r.xs[k] == x0 + static_cast<double>(k) * res);
  for (std::size_t j = 0; j < 3; ++j) CHECK(r.ys[j] == y0 + static_cast<double>(j) * res);
  REQUIRE(r.columns[0].size() == 1);
  CHECK(r.columns[0][0].lo == 0);
  CHECK(r.columns[0][0].hi == 1);
  CHECK(r.columns[1].empty());
  REQUIRE(r.columns[2].size() == 1);
  CHECK(r.columns[2][0].lo == 1);
  CHECK(r.columns[2][0].hi == 2);
  const orthowatch::grid_pieces g = orthowatch::occupancy_grid_pieces(mask, 2, 3, res, x0, y0);
  REQUIRE(g.pieces.size() == 2);
  CHECK(g.dropped_cells == 0);
  CHECK(g.pieces[0].outer == xy({r.xs[0], r.ys[0], r.xs[1], r.ys[0], r.xs[1], r.ys[1], r.xs[0],
                                 r.ys[1]}));
}

TEST_CASE("occupancy grid: wide rows take the eight-byte path and its tail") {
  // 21 columns: two words and five bytes; a free column in each part, rows that repeat.
  const std::size_t height = 6, width = 21;
  std::vector<std::uint8_t> mask(height * width, 0);
  for (std::size_t i = 1; i < height; ++i)
    for (std::size_t j : {3u, 12u, 19u}) mask[i * width + j] = 1;
  const cell_region r = orthowatch::occupancy_grid_region(mask.data(), height, width, 1, 0, 0);
  for (std::size_t j = 0; j < width; ++j) {
    const bool free = j == 3 || j == 12 || j == 19;
    REQUIRE(r.columns[j].size() == (free ? 1u : 0u));
    if (free) {
      CHECK(r.columns[j][0].lo == 1);
      CHECK(r.columns[j][0].hi == height);
    }
  }
}

TEST_CASE("occupancy grid: bad arguments name the defect") {
  const std::uint8_t mask[] = {1};
  auto message = [&](double res, double x0, double y0, std::size_t h = 1, std::size_t w = 1) {
    try {
      orthowatch::occupancy_grid_region(mask, h, w, res, x0, y0);
    } catch (const orthowatch::invalid_argument_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(message(0, 0, 0).find("resolution must be finite and positive") != std::string::npos);
  CHECK(message(-1, 0, 0).find("resolution") != std::string::npos);
  CHECK(message(NAN, 0, 0).find("resolution") != std::string::npos);
  CHECK(message(INFINITY, 0, 0).find("resolution") != std::string::npos);
  CHECK(message(1, NAN, 0).find("origin must be finite") != std::string::npos);
  CHECK(message(1, 0, -INFINITY).find("origin must be finite") != std::string::npos);
  CHECK(message(1, 0, 0, 0, 1).find("empty") != std::string::npos);
  CHECK(message(1, 1e20, 0).find("not strictly increasing") != std::string::npos);
  CHECK(message(1e308, 1e308, 0).find("not finite") != std::string::npos);
}
