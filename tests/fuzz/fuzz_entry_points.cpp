// SPDX-License-Identifier: GPL-3.0-or-later
// The fuzz target of issue 23 (GPL: it links CGAL through orthowatch/verify.hpp). Arbitrary
// bytes become rings, options, a start, a clearance and a route, and every C++ entry point runs
// on them: validation, decomposition, every solver, the lower bound, the erosion, the clearance
// route, the occupancy-grid tracer and both coverage tests. The byte layout is in
// tests/fuzz/README.md. On every input, each call either throws one of orthowatch's typed errors
// or returns an answer that an independent check accepts:
//   - every route covers P by CGAL's exact verify (orthowatch/verify.hpp), starts at the start
//     it was given, and has at least bends_lower_bound(P) bends;
//   - a clearance route keeps its clearance (verify's swept-square test) and covers P exactly
//     when it reports nothing unseen;
//   - covers() and verify() agree on an arbitrary route;
//   - every piece of an erosion or of a grid passes validation, and a grid's pieces hold every
//     free cell that was not dropped at a corner contact.
// Anything else (another exception, a sanitizer report, a wrong answer) aborts.
#include <orthowatch/orthowatch.hpp>
#include <orthowatch/verify.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

using orthowatch::point;

[[noreturn]] void fail(const char* invariant) {
  std::fprintf(stderr, "orthowatch fuzz: invariant broken: %s\n", invariant);
  std::abort();
}

void require(bool holds, const char* invariant) {
  if (!holds) fail(invariant);
}

// Reads the input front to back; past its end every byte is 0, so every input is complete.
class byte_reader {
 public:
  byte_reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  bool exhausted() const { return at_ >= size_; }

  // A raw double (any bit pattern: NaN, infinities, subnormals, huge values).
  double raw_double() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= std::uint64_t{byte()} << (8 * i);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// The header: which options and which coordinate encoding (tests/fuzz/README.md).
struct header {
  orthowatch::solve_options options;
  bool with_start = false;
  bool with_clearance = false;
  bool raw_coordinates = false;  // 8-byte doubles instead of small integers
  bool free_vertices = false;    // vertices independent instead of alternating axis steps
  bool grid = false;             // the rest is an occupancy grid instead
  std::size_t holes = 0;
  double scale = 1;  // small integers are divided by it: 1, 2, 4 or 8 (exact)

  static header read(byte_reader& in) {
    header h;
    const std::uint8_t a = in.byte(), b = in.byte();
    h.options.model = (a & 1) ? orthowatch::visibility::axis : orthowatch::visibility::rect;
    static const orthowatch::algorithm methods[] = {
        orthowatch::algorithm::automatic, orthowatch::algorithm::paper,
        orthowatch::algorithm::heuristic, orthowatch::algorithm::optimal};
    h.options.method = methods[(a >> 1) & 3];
    h.with_start = (a >> 3) & 1;
    static const orthowatch::orientation frames[] = {
        orthowatch::orientation::automatic, orthowatch::orientation::x,
        orthowatch::orientation::y, orthowatch::orientation::automatic};
    h.options.frame = frames[(a >> 4) & 3];
    h.with_clearance = (a >> 6) & 1;
    h.raw_coordinates = (a >> 7) & 1;
    h.holes = b & 3;
    h.scale = static_cast<double>(1u << ((b >> 2) & 3));
    h.free_vertices = (b >> 4) & 1;
    h.grid = (b >> 5) & 1;
    // Bounded work per input: the exact programmes stop at a small step limit or after 50 ms.
    h.options.max_steps = 256;
    h.options.time_limit = 0.05;
    return h;
  }

  double coordinate(byte_reader& in) const {
    if (raw_coordinates) return in.raw_double();
    return static_cast<std::int8_t>(in.byte()) / scale;
  }
};

// A ring of 2m vertices (m from one byte). Alternating mode: m x values and m y values,
// vertex 2k = (x_k, y_k), vertex 2k+1 = (x_{k+1}, y_k), so every edge is axis-parallel and only
// simplicity and the other checks can fail. Free mode: 2m independent (x, y) pairs.
std::vector<double> read_ring(byte_reader& in, const header& h) {
  const std::size_t m = 1 + in.byte() % 24;
  std::vector<double> xy;
  if (h.free_vertices) {
    for (std::size_t i = 0; i < 4 * m; ++i) xy.push_back(h.coordinate(in));
    return xy;
  }
  std::vector<double> xs(m), ys(m);
  for (double& x : xs) x = h.coordinate(in);
  for (double& y : ys) y = h.coordinate(in);
  for (std::size_t k = 0; k < m; ++k) {
    xy.insert(xy.end(), {xs[k], ys[k], xs[(k + 1) % m], ys[k]});
  }
  return xy;
}

// A rectilinear route of up to 16 points: alternately a new x and a new y.
std::vector<point> read_route(byte_reader& in, const header& h) {
  const std::size_t k = in.byte() % 17;
  std::vector<point> route;
  if (k == 0) return route;
  route.push_back({h.coordinate(in), h.coordinate(in)});
  for (std::size_t i = 1; i < k; ++i) {
    point next = route.back();
    (i % 2 ? next.x : next.y) = h.coordinate(in);
    route.push_back(next);
  }
  return route;
}

bool covers_exactly(const orthowatch::polygon& p, const std::vector<point>& route,
                    orthowatch::visibility model) {
  return orthowatch::verify(p, route, model).covers;
}

void check_route(const orthowatch::polygon& p, const orthowatch::route& r, const header& h,
                 std::size_t lower_bound) {
  require(!r.points.empty(), "a route has a point");
  require(covers_exactly(p, r.points, h.options.model), "every route covers P (CGAL verify)");
  if (h.options.start) {
    require(r.points.front().x == h.options.start->x && r.points.front().y == h.options.start->y,
            "a route starts at its start");
  }
  require(r.bends() >= lower_bound, "no route has fewer bends than the lower bound");
}

void fuzz_solvers(const orthowatch::polygon_view& view, const orthowatch::polygon& p,
                  const header& h, byte_reader& in) {
  (void)orthowatch::decompose(view);
  std::size_t bound = 0;
  try {
    bound = orthowatch::bends_lower_bound(view, h.options.start);
  } catch (const orthowatch::invalid_start_error&) {
  }
  try {
    check_route(p, orthowatch::solve(view, h.options), h, bound);
  } catch (const orthowatch::error&) {
  }
  if (h.with_clearance) {
    const double r = in.byte() / 16.0;
    try {
      for (const auto& piece : orthowatch::eroded(view, r)) {
        std::vector<orthowatch::ring_view> holes;
        for (const auto& hole : piece.holes) holes.push_back({hole.data(), hole.size() / 2});
        (void)orthowatch::checked_polygon({{piece.outer.data(), piece.outer.size() / 2}, holes});
      }
      const auto c = orthowatch::solve_with_clearance(view, r, true, h.options);
      const auto& route = c.planned.found.points;
      require(!orthowatch::first_clearance_violation(p, route, r),
              "a clearance route keeps its clearance");
      require(covers_exactly(p, route, h.options.model) == c.unseen.empty(),
              "a clearance route covers P exactly when it reports nothing unseen");
    } catch (const orthowatch::error&) {
    }
  }
  const std::vector<point> route = read_route(in, h);
  try {
    const bool fast = orthowatch::covers(view, route.data(), route.size(), h.options.model);
    require(fast == covers_exactly(p, route, h.options.model), "covers() agrees with verify()");
  } catch (const orthowatch::invalid_route_error&) {
  }
}

void fuzz_polygon(byte_reader& in, header& h) {
  std::vector<std::vector<double>> rings;
  for (std::size_t k = 0; k <= h.holes; ++k) rings.push_back(read_ring(in, h));
  orthowatch::polygon_view view({rings[0].data(), rings[0].size() / 2}, {});
  for (std::size_t k = 1; k < rings.size(); ++k) {
    view.holes.push_back({rings[k].data(), rings[k].size() / 2});
  }
  if (h.with_start) h.options.start = point{h.coordinate(in), h.coordinate(in)};
  std::optional<orthowatch::polygon> p;
  try {
    p = orthowatch::checked_polygon(view);
  } catch (const orthowatch::invalid_polygon_error&) {
    return;  // the typed error: the validator's answer
  }
  fuzz_solvers(view, *p, h, in);
}

// An occupancy grid: height and width from two bytes, then one bit a cell.
void fuzz_grid(byte_reader& in) {
  const std::size_t height = 1 + in.byte() % 32, width = 1 + in.byte() % 32;
  std::vector<std::uint8_t> mask(height * width);
  std::uint8_t bits = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (i % 8 == 0) bits = in.byte();
    mask[i] = (bits >> (i % 8)) & 1;
  }
  const auto g = orthowatch::occupancy_grid_pieces(mask.data(), height, width, 0.05, -1.5, 2.25);
  std::uint64_t held = 0, free_cells = 0;
  for (std::uint8_t m : mask) free_cells += m;
  for (const auto& piece : g.pieces) {
    std::vector<orthowatch::ring_view> holes;
    for (const auto& hole : piece.holes) holes.push_back({hole.data(), hole.size() / 2});
    (void)orthowatch::checked_polygon({{piece.outer.data(), piece.outer.size() / 2}, holes});
    held += piece.cells;
  }
  require(held + g.dropped_cells == free_cells, "a grid's pieces hold every free cell kept");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  byte_reader in(data, size);
  header h = header::read(in);
  try {
    if (h.grid) {
      fuzz_grid(in);
    } else {
      fuzz_polygon(in, h);
    }
  } catch (const orthowatch::error&) {
    // A typed error outside the calls that expect one: still a clear error, not a crash.
  }
  return 0;
}
